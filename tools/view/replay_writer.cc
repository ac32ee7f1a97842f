#include "replay_writer.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "replay_frames.h"
#include "replay_scene.h"
#include "skate/config/robot_config.h"
#include "skate/evaluation/json_file.h"
#include "skate/evaluation/provenance.h"
#include "skate/evaluation/run_logs.h"
#include "skate/evaluation/summaries.h"
#include "skate/plugin/plugin_loader.h"
#include "skate/robot_setup.h"
#include "skate/sim/world_description.h"

namespace skate::view {
namespace {

namespace fs = std::filesystem;
namespace ev = evaluation;

constexpr const char* kAssets[] = {"index.html", "app.js", "app.css"};

std::string InputOf(const ev::Provenance& provenance, const std::string& role,
                    const std::string& file) {
  for (const ev::InputFile& input : provenance.inputs) {
    if (input.role == role) return input.path;
  }
  throw std::runtime_error(file + ": expected an input with role \"" + role +
                           "\" (a report of skate run)");
}

}  // namespace

std::string DefaultAssetsDir(const std::string& exe_dir) {
  return (fs::path(exe_dir) / ".." / "share" / "skate" / "web").lexically_normal().string();
}

void CheckPageAssets(const std::string& assets_dir) {
  for (const char* asset : kAssets) {
    if (!fs::exists(fs::path(assets_dir) / asset)) {
      throw std::runtime_error(
          (fs::path(assets_dir) / asset).string() +
          ": the replay page is not built (the build bundles web/ with esbuild from "
          "web/node_modules: run scripts/install-deps.sh, then build)");
    }
  }
}

std::string WritePageFolder(const std::string& assets_dir, const std::string& out_dir,
                            const ev::Json& data, const std::string& comment) {
  const fs::path out(out_dir);
  fs::create_directories(out);
  for (const char* asset : kAssets) {
    fs::copy_file(fs::path(assets_dir) / asset, out / asset, fs::copy_options::overwrite_existing);
  }
  const fs::path data_file = out / "data.js";
  std::ofstream stream(data_file, std::ios::binary | std::ios::trunc);
  stream << "// " << comment << "\n"
         << "window.SKATE_DATA = " << data.dump() << ";\n";
  stream.close();
  if (!stream) throw std::runtime_error(data_file.string() + ": cannot be written");
  return (out / "index.html").string();
}

std::string WriteReplay(const ReplayOptions& o) {
  CheckPageAssets(o.assets_dir);
  const std::string provenance_file = (fs::path(o.report_dir) / ev::Provenance::kFile).string();
  const ev::Provenance provenance = ev::ReadProvenance(provenance_file);
  const ev::RunSummary summary =
      ev::ReadRunSummary((fs::path(o.report_dir) / ev::RunSummary::kFile).string());
  const RobotConfig config = LoadRobotConfig(InputOf(provenance, "robot_config", provenance_file));
  const sim::WorldDescription world = sim::LoadWorld(InputOf(provenance, "world", provenance_file));
  PluginLoader loader;
  const ConfiguredRobot robot = ConfigureRobot(config, loader, RobotParts::kSkateOnly);
  const ev::RunInfo info = ev::DescribeRobot(robot);
  const ev::RunLogs logs = ev::RunLogs::Load(o.report_dir, info);
  const ev::LogTable derived =
      ev::LogTable::Load((fs::path(o.report_dir) / ev::logs::derived::kLog.file).string(),
                         ev::logs::derived::kLog, info.joints, info.legs);

  SceneExport scene = ExportRobot(robot);
  for (const std::string& what : scene.skipped) {
    std::fprintf(stderr, "skate view: not drawn: %s\n", what.c_str());
  }
  FrameSources sources;
  sources.robot = &robot;
  sources.info = &info;
  sources.logs = &logs;
  sources.derived = &derived;
  sources.gravity = world.g_I.norm();
  sources.rate_hz = o.rate_hz;
  ev::Json data = {{"format", 1},
                   {"scenario", summary.scenario},
                   {"robot", config.name},
                   {"pass", summary.pass},
                   {"failed", summary.failed},
                   {"bodies", std::move(scene.bodies)},
                   {"shapes", std::move(scene.shapes)},
                   {"legs", std::move(scene.legs)},
                   {"skipped", scene.skipped},
                   {"world", ExportWorld(world)}};
  const ev::Json frames = ExportFrames(sources);
  for (auto it = frames.begin(); it != frames.end(); ++it) data[it.key()] = it.value();

  const fs::path out = o.out_dir.empty() ? fs::path(o.report_dir) / "view" : fs::path(o.out_dir);
  return WritePageFolder(o.assets_dir, out.string(), data,
                         "The replay's data (skate view): the scene and the frames of one run.");
}

}  // namespace skate::view
