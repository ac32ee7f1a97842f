// skate view REPORT_DIR: the replay page of a run (tools/view, docs/view.md); --serve serves it
// on localhost.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "../view/live_view.h"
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
  bool live{false};
  view::LiveOptions live_options;
};

int RunView(const ViewOptions& o) {
  if (o.live) {
    view::LiveOptions live = o.live_options;
    live.port = o.port;
    live.out_dir = o.replay.out_dir;
    live.assets_dir =
        o.replay.assets_dir.empty() ? view::DefaultAssetsDir(ExecutableDir()) : o.replay.assets_dir;
    if (live.robot_config.empty()) {
      std::fprintf(stderr, "skate view --live: give the robot's config (--robot CONFIG.xml)\n");
      return runtime::kExitBadInput;
    }
    return view::RunLiveView(live);
  }
  if (o.replay.report_dir.empty()) {
    std::fprintf(stderr, "skate view: give a report folder (or --live --robot CONFIG.xml)\n");
    return runtime::kExitBadInput;
  }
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
      ->check(CLI::ExistingDirectory);
  app->add_option("-o,--out", o->replay.out_dir, "Output folder (default REPORT/view)");
  app->add_option("--rate", o->replay.rate_hz, "Frames per second of robot time (default 50)")
      ->check(CLI::Range(1.0, 400.0));
  app->add_option("--assets", o->replay.assets_dir,
                  "The built page (default <exe>/../share/skate/web)");
  app->add_flag("--serve", o->serve, "Then serve the folder on http://127.0.0.1:PORT/");
  app->add_option("--port", o->port, "Port for --serve and --live (default 8020)")
      ->check(CLI::Range(1, 65535));
  app->add_flag("--live", o->live,
                "Watch a running robot: the page fed over DDS with what its host publishes "
                "(rt/odom, rt/joint_states, skate/controller_status), on http://127.0.0.1:PORT/");
  app->add_option("--robot", o->live_options.robot_config,
                  "--live: the robot's config (model, skates, DDS domain and profile)")
      ->check(CLI::ExistingFile);
  app->add_option("--world", o->live_options.world_file, "--live: the world to draw (default flat)")
      ->check(CLI::ExistingFile);
  app->add_option("--domain", o->live_options.domain, "--live: DDS domain (default the config's)")
      ->check(CLI::Range(0, 232));
  app->add_option("--profile", o->live_options.profile,
                  "--live: loopback or lan (default the config's)");
  app->add_flag("--truth", o->live_options.truth,
                "--live: also read the simulator's ground truth (the true torso pose and contact "
                "forces); the view then counts as a ground-truth reader");
  app->add_option("--duration", o->live_options.duration,
                  "--live: stop after this many seconds of wall time (default: at Ctrl-C)")
      ->check(CLI::Range(0.0, 1e6));
  return {app, [o](const std::vector<std::string>&) { return RunView(*o); }};
}

}  // namespace skate::tools
