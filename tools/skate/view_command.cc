// skate view REPORT_DIR: the replay page of a run (tools/view, docs/view.md); --serve serves it
// on localhost.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "../view/replay_server.h"
#include "../view/replay_writer.h"
#include "child_process.h"
#include "commands.h"
#include "skate/runtime/exit_codes.h"

namespace skate::tools {
namespace {

struct ViewOptions {
  view::ReplayOptions replay;
  bool serve{false};
  int port{8020};
};

int RunView(const ViewOptions& o) {
  view::ReplayOptions replay = o.replay;
  if (replay.assets_dir.empty()) replay.assets_dir = view::DefaultAssetsDir(ExecutableDir());
  std::string index;
  try {
    index = view::WriteReplay(replay);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate view: %s\n", e.what());
    return runtime::kExitBadInput;
  }
  std::printf("%s\n", index.c_str());
  std::fflush(stdout);
  if (!o.serve) return runtime::kExitOk;
  return view::ServeFolder(std::filesystem::path(index).parent_path().string(), o.port);
}

}  // namespace

int WriteRunReplay(const std::string& report) {
  view::ReplayOptions replay;
  replay.report_dir = report;
  replay.assets_dir = view::DefaultAssetsDir(ExecutableDir());
  try {
    std::fprintf(stderr, "skate run: replay %s\n", view::WriteReplay(replay).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skate run: --view: %s\n", e.what());
    return runtime::kExitBadInput;
  }
  return runtime::kExitOk;
}

Command AddViewCommand(CLI::App* parent) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* app = parent->add_subcommand(
      "view", "Write a run's 3D replay page (index.html opens from file://; docs/view.md)");
  app->add_option("report", o->replay.report_dir, "Report folder of skate run")
      ->required()
      ->check(CLI::ExistingDirectory);
  app->add_option("-o,--out", o->replay.out_dir, "Output folder (default REPORT/view)");
  app->add_option("--rate", o->replay.rate_hz, "Frames per second of robot time (default 50)")
      ->check(CLI::Range(1.0, 400.0));
  app->add_option("--assets", o->replay.assets_dir,
                  "The built page (default <exe>/../share/skate/web)");
  app->add_flag("--serve", o->serve, "Then serve the folder on http://127.0.0.1:PORT/");
  app->add_option("--port", o->port, "Port for --serve (default 8020)")
      ->check(CLI::Range(1, 65535));
  return {app, [o](const std::vector<std::string>&) { return RunView(*o); }};
}

}  // namespace skate::tools
