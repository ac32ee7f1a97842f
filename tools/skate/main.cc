// skate — the command-line front end.

#include <CLI/CLI.hpp>

#include "../teleop/teleop_command.h"
#include "commands.h"
#include "skate/version.h"

int main(int argc, char** argv) {
  CLI::App app{"Skate: force-controlled quadrupeds on skates (version " SKATE_VERSION_STRING ")",
               "skate"};
  app.require_subcommand(1);
  app.set_version_flag("--version", SKATE_VERSION_STRING);

  std::string config;
  CLI::App* check = app.add_subcommand(
      "check", "Load and configure everything a robot config names, without running");
  check->add_option("config", config, "Robot config XML")->required();

  bool verbose = false;
  CLI::App* plugins = app.add_subcommand(
      "plugins", "List plugin libraries found (SKATE_PLUGIN_PATH, then the install directory)");
  plugins->add_flag("-v,--verbose", verbose, "Also show build info");

  skate::tools::RunOptions run_options;
  CLI::App* run = app.add_subcommand(
      "run", "Run a scenario headless: skate-sim + skate-host over DDS, then its pass criteria");
  run->add_option("scenario", run_options.scenario, "Scenario XML")->required();
  run->add_option("--report", run_options.report, "Report folder (default report/<name>)");
  run->add_option("--domain", run_options.domain, "DDS domain (default 100 + pid % 100)")
      ->check(CLI::Range(0, 232));
  run->add_option("--seed", run_options.seed, "Override the scenario's seed");
  run->add_option("--initial-yaw", run_options.initial_yaw_deg,
                  "The torso's heading at t = 0, degrees (default 0)")
      ->check(CLI::Range(-180.0, 180.0));
  run->add_flag("-q,--quiet", run_options.quiet, "Only the JSON summary");

  skate::tools::RegressOptions regress_options;
  CLI::App* regress = app.add_subcommand(
      "regress",
      "Run every scenario (Table I gaits several times), write Table I and figures (gnuplot)");
  regress->add_option("--configs", regress_options.configs,
                      "Folder with scenarios/ and reference/ (default ./configs)");
  regress->add_option("--report", regress_options.report, "Report folder (default report/regress)");
  regress->add_option("--trials", regress_options.trials, "Trials per Table I gait (default 5)")
      ->check(CLI::Range(1, 50));
  regress->add_option("-j,--jobs", regress_options.jobs, "Runs at a time (default 2)")
      ->check(CLI::Range(1, 14));
  regress->add_option("--only", regress_options.only, "Only these scenarios (names)");
  bool fixed_conditions = false;
  regress->add_flag("--fixed-conditions", fixed_conditions,
                    "Keep the world's friction and the initial heading in every trial (default: "
                    "friction ±10 %, heading ±2°)");
  regress->add_flag("--check", regress_options.check,
                    "Exit 1 unless the COT bands and ratios hold, every Table I cell has a spread "
                    "and every plot is a PNG");
  regress->add_option("--known-gap", regress_options.known_gaps,
                      "A band/ratio check known to fail (an open issue): reported, must still "
                      "fail; repeatable");

  skate::teleop::TeleopOptions teleop_options;
  CLI::App* teleop = app.add_subcommand(
      "teleop",
      "Drive a robot running in real time over DDS (rt/cmd_vel, ROS 2 Twist): a scenario's "
      "commands on the wall clock, the keyboard, or a joystick");
  teleop
      ->add_option("--script", teleop_options.script,
                   "Scenario XML: play its <commands> live, then stop")
      ->check(CLI::ExistingFile);
  teleop->add_flag("--keyboard", teleop_options.keyboard,
                   "Arrows/WASD change speed and yaw rate, space stops, 1-4 mode, q quits");
  teleop->add_option("--joystick", teleop_options.joystick,
                     "Joystick device (/dev/input/jsN, js_event records)");
  teleop->add_option(
      "--joystick-config", teleop_options.joystick_config,
      "Joystick mapping ini file (key = value; see tools/teleop/joystick_mapping.h)");
  teleop->add_option("--joystick-set", teleop_options.joystick_set,
                     "Mapping override key=value (e.g. axis_yaw=3); repeatable");
  teleop->add_option("--config", teleop_options.config,
                     "Robot config: its DDS domain and profile (default: the script's)");
  teleop->add_option("--domain", teleop_options.domain, "DDS domain")->check(CLI::Range(0, 232));
  teleop->add_option("--profile", teleop_options.profile,
                     "DDS participant profile (loopback, lan, lan_udp_only, ...)");
  teleop->add_option("--security", teleop_options.security,
                     "DDS-Security directory from `skate security init` (default "
                     "$SKATE_DDS_SECURITY; unset: off)");
  teleop->add_option("--identity", teleop_options.identity,
                     "Identity in the security directory (default teleop)");
  teleop->add_option("--rate", teleop_options.rate, "Commands per second (default 20)")
      ->check(CLI::Range(2.0, 200.0));
  teleop
      ->add_option("--wait-for-robot", teleop_options.wait_for_robot,
                   "Script mode: seconds to wait for the robot to subscribe (default 20)")
      ->check(CLI::Range(0.0, 600.0));
  teleop->add_option("--speed-step", teleop_options.speed_step, "Keyboard: m/s per key press")
      ->check(CLI::Range(0.001, 1.0));
  teleop->add_option("--yaw-step", teleop_options.yaw_step, "Keyboard: rad/s per key press")
      ->check(CLI::Range(0.001, 1.0));
  teleop->add_option("--max-speed", teleop_options.max_speed, "Keyboard: speed bound, m/s")
      ->check(CLI::Range(0.0, 5.0));
  teleop
      ->add_option("--max-yaw-rate", teleop_options.max_yaw_rate, "Keyboard: yaw-rate bound, rad/s")
      ->check(CLI::Range(0.0, 5.0));
  teleop->add_flag("--echo", teleop_options.echo, "Print each new command on stdout");
  teleop->add_flag("-q,--quiet", teleop_options.quiet, "No status on stderr");

  skate::tools::SecurityInitOptions security_options;
  CLI::App* security = app.add_subcommand("security", "DDS-Security files (openssl)");
  security->require_subcommand(1);
  CLI::App* security_init = security->add_subcommand(
      "init",
      "Make a CA, identities (host, sim, hal, teleop, observer) and signed governance "
      "and permissions in DIR");
  security_init->add_option("dir", security_options.dir, "Directory to fill")->required();
  security_init->add_flag("--force", security_options.force, "Replace an existing setup");

  CLI11_PARSE(app, argc, argv);
  if (teleop->parsed()) return skate::teleop::RunTeleop(teleop_options);
  if (security_init->parsed()) return skate::tools::RunSecurityInit(security_options);
  regress_options.vary_conditions = !fixed_conditions;
  if (regress->parsed()) return skate::tools::RunRegress(regress_options);
  if (run->parsed()) return skate::tools::RunScenario(run_options);
  if (check->parsed()) return skate::tools::RunCheck(config);
  if (plugins->parsed()) return skate::tools::RunPlugins(verbose);
  return 2;
}
