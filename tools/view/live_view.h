#pragma once
// skate view --live: the replay page fed live over DDS. It subscribes, as an observer that never
// publishes, to what the host publishes: the estimate (rt/odom), the measured joints
// (rt/joint_states), the controller's status (skate/controller_status: mode, leg phases,
// contacts) and the operator's rt/cmd_vel; by default it never reads the simulator's ground
// truth, so the ground_truth_readers criterion keeps counting the host alone (`truth` below). Every
// rt/odom sample becomes one frame (the robot's bodies by forward kinematics of the estimate and
// the joints), streamed to the page as Server-Sent Events on /events; the page and its scene
// (robot, skates, world) are served from a folder written like a replay's (docs/view.md).

#include <string>

namespace skate::view {

struct LiveOptions {
  std::string robot_config;  // the robot's config: its model, skates, DDS domain and profile
  std::string world_file;    // drawn as the world; empty: flat ground
  std::string out_dir;       // the page's folder (default: a temporary one)
  std::string assets_dir;    // the built page (DefaultAssetsDir)
  int domain{-1};            // -1: the config's (SKATE_DOMAIN overrides it, as everywhere)
  std::string profile;       // empty: the config's
  int port{8020};
  double duration{0.0};  // s of wall time, then exit 0; 0: until SIGINT / SIGTERM
  // Also read the simulator's skate/ground_truth: the torso's true pose and every leg's true
  // contact force (arrows), the legs still from rt/joint_states. The view is then a
  // ground-truth reader, which a run's max_ground_truth_readers criterion counts.
  bool truth{false};
};

// Serves until the duration or a stop signal; returns the process's exit code (non-zero, with
// the reason on stderr, when the config, the assets, the port or DDS fail).
int RunLiveView(const LiveOptions& options);

}  // namespace skate::view
