#include "sweep_index.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../view/replay_writer.h"
#include "../view/run_index.h"
#include "child_process.h"

namespace skate::tools {

void WriteSweepIndex(const std::string& dir_name, const SweepInfo& info,
                     const std::vector<std::string>& shard_dirs) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(dir_name);
  const std::vector<SweepRow> rows = ReadSweepCsv((dir / "sweep.csv").string(), info);
  view::RunIndex index;
  index.title = "skate sweep " + info.name + ": " + std::to_string(rows.size()) + " jobs";
  std::vector<fs::path> search = {dir};
  for (const std::string& s : shard_dirs) search.push_back(fs::absolute(s));
  for (const SweepRow& row : rows) {
    view::IndexRun entry;
    entry.name = "job " + std::to_string(row.job) + " (seed " + std::to_string(row.seed) + ")";
    for (std::size_t p = 0; p < info.parameters.size() && p < row.values.size(); ++p) {
      entry.conditions += (entry.conditions.empty() ? "" : ", ") + info.parameters[p].name + " " +
                          FormatValue(row.values[p]);
    }
    entry.pass = row.pass;
    entry.failed = row.failed;
    char name[32];
    std::snprintf(name, sizeof name, "job_%06zu", row.job);
    fs::path run;
    for (const fs::path& s : search) {
      if (fs::is_directory(s / "runs" / name)) {
        run = s / "runs" / name;
        break;
      }
    }
    if (run.empty()) {
      entry.replay_error = "no run folder (log level none keeps none)";
    } else if (!fs::exists(run / "ground_truth.csv")) {
      entry.replay_error =
          "log level " + info.log_level + ": no logs kept (log level full keeps them)";
    } else {
      view::LinkReplay(run.string(), view::DefaultAssetsDir(ExecutableDir()), dir.string(), &entry);
    }
    index.runs.push_back(entry);
  }
  std::ifstream summary(dir / "summary.md");
  std::ostringstream text;
  text << summary.rdbuf();
  index.text = text.str();
  for (const char* map : {"maps/success_rate.png", "maps/cot.png"}) {
    if (fs::exists(dir / map)) index.figures.push_back(map);
  }
  view::WriteRunIndex((dir / "index.html").string(), index);
}

}  // namespace skate::tools
