#include "regress_index.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../view/replay_writer.h"
#include "../view/run_index.h"
#include "child_process.h"

namespace skate::tools {

void WriteRegressIndex(const RegressOptions& o, const std::vector<RegressRun>& runs,
                       const std::vector<std::string>& figures) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(o.report);
  view::RunIndex index;
  index.title = "skate regress: " + std::to_string(runs.size()) + " runs";
  for (const RegressRun& r : runs) {
    view::IndexRun entry;
    entry.name =
        r.scenario + " trial " + std::to_string(r.trial) + " (seed " + std::to_string(r.seed) + ")";
    entry.conditions = DescribeConditions(r);
    entry.pass = r.have_summary && r.pass;
    entry.failed =
        r.have_summary ? r.failed : "no summary (exit " + std::to_string(r.exit_code) + ")";
    view::LinkReplay(r.report, view::DefaultAssetsDir(ExecutableDir()), dir.string(), &entry);
    index.runs.push_back(entry);
  }
  std::ifstream table(dir / "table1.md");
  std::ostringstream text;
  text << table.rdbuf();
  index.text = text.str();
  for (const std::string& f : figures) index.figures.push_back(fs::relative(f, dir).string());
  view::WriteRunIndex((dir / "index.html").string(), index);
}

}  // namespace skate::tools
