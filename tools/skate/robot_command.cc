// skate robot init URDF --template CONFIG -o OUT: a robot config from a quadruped URDF
// (tools/robot_init/robot_init.h), then the checks of `skate check` on it.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "../robot_init/robot_init.h"
#include "commands.h"

namespace skate::tools {
namespace {

struct InitArgs {
  robot_init::Options options;
  std::string knees{"auto"};
  std::string output;
  bool force{false};
};

int RunRobotInit(const InitArgs& a) {
  robot_init::Options o = a.options;
  if (!robot_init::ParseKneeLayout(a.knees, &o.knees)) {
    std::fprintf(stderr, "skate robot init: --knees: expected auto, x, o, backward or forward\n");
    return 2;
  }
  if (std::filesystem::exists(a.output) && !a.force) {
    std::fprintf(stderr, "skate robot init: %s exists (give --force to replace it)\n",
                 a.output.c_str());
    return 2;
  }
  try {
    const robot_init::Proposal p = robot_init::ProposeRobotConfig(o, a.output);
    std::ofstream out(a.output);
    out << p.config_text;
    out.close();
    if (!out) {
      std::fprintf(stderr, "skate robot init: cannot write %s\n", a.output.c_str());
      return 1;
    }
    std::printf("skate robot init: wrote %s (base %.3f m above the ground)\n", a.output.c_str(),
                p.base_height);
    for (const robot_init::ProposedLeg& l : p.legs) {
      std::printf("  %s  foot %-16s knee %-8s q = [", l.name.c_str(), l.foot_frame.c_str(),
                  l.knee_backward ? "backward" : "forward");
      for (Eigen::Index i = 0; i < l.q.size(); ++i) std::printf("%s%.4f", i ? " " : "", l.q[i]);
      std::printf("] rad\n");
    }
    std::printf(
        "  mass %.2f kg, torso inertia %.3f %.3f %.3f kg m2 (template %.2f kg, "
        "%.3f %.3f %.3f)%s\n",
        p.mass, p.inertia.x(), p.inertia.y(), p.inertia.z(), p.template_mass,
        p.template_inertia.x(), p.template_inertia.y(), p.template_inertia.z(),
        p.gains_scaled ? ": the controller's gains scaled by the ratios"
                       : ": scale your controller's gains by the ratios");
  } catch (const std::exception& e) {
    std::cerr << "skate robot init: " << e.what() << "\n";
    return 1;
  }
  return RunCheck(a.output);
}

}  // namespace

Command AddRobotCommand(CLI::App* parent) {
  auto args = std::make_shared<InitArgs>();
  CLI::App* robot = parent->add_subcommand("robot", "Robot descriptions");
  robot->require_subcommand(1);
  CLI::App* init = robot->add_subcommand(
      "init",
      "Write a robot config for a quadruped URDF: legs and feet from its kinematic tree, the "
      "nominal stance by inverse kinematics, everything else from a template config; then check "
      "it");
  init->add_option("urdf", args->options.urdf_file, "The robot's URDF")
      ->required()
      ->check(CLI::ExistingFile);
  init->add_option("--template", args->options.template_config,
                   "A robot config to take the skate, sensors and plugins from (e.g. "
                   "configs/robots/anymal_b_wheels.xml)")
      ->required()
      ->check(CLI::ExistingFile);
  init->add_option("-o,--output", args->output, "The robot config to write")->required();
  init->add_option("--extension", args->options.leg_extension,
                   "Hip-to-foot height at the stance as a fraction of that at q = 0 (default 0.83, "
                   "the shipped ANYmal-B stance)")
      ->check(CLI::Range(0.3, 0.99));
  init->add_option("--height", args->options.stance_height,
                   "Base height above the ground at the stance, m (instead of --extension)")
      ->check(CLI::PositiveNumber);
  init->add_option("--knees", args->knees, "auto (default), x, o, backward or forward");
  init->add_flag("--force", args->force, "Replace the output file if it exists");
  return {robot, [args](const std::vector<std::string>&) { return RunRobotInit(*args); }};
}

}  // namespace skate::tools
