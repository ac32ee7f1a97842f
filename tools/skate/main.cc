// skate — the command-line front end.

#include <CLI/CLI.hpp>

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

  CLI11_PARSE(app, argc, argv);
  regress_options.vary_conditions = !fixed_conditions;
  if (regress->parsed()) return skate::tools::RunRegress(regress_options);
  if (run->parsed()) return skate::tools::RunScenario(run_options);
  if (check->parsed()) return skate::tools::RunCheck(config);
  if (plugins->parsed()) return skate::tools::RunPlugins(verbose);
  return 2;
}
