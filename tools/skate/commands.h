#pragma once
// Subcommands of the `skate` front end. Each Add*Command adds its subcommand and options to the
// app and returns how to run it; each Run* returns the process exit code
// (skate/runtime/exit_codes.h).

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace skate::tools {

struct Command {
  CLI::App* app{nullptr};
  std::function<int(const std::vector<std::string>& argv)> run;
};
Command AddCheckCommand(CLI::App* parent);
Command AddPluginsCommand(CLI::App* parent);
Command AddRunCommand(CLI::App* parent);
Command AddRegressCommand(CLI::App* parent);
Command AddSecurityCommand(CLI::App* parent);
Command AddRobotCommand(CLI::App* parent);
Command AddViewCommand(CLI::App* parent);  // view_command.cc
Command AddSweepCommand(CLI::App* parent);

// Checks FILE (robot config, scenario, world or HAL config) and everything it names, without
// running; prints a summary (check_command.cc).
int RunCheck(const std::string& config_path);
// Lists the plugin libraries found, their classes and interface versions.
int RunPlugins(bool verbose);

struct RunOptions {
  std::string scenario;
  std::string robot;            // a robot config in place of the scenario's (default: its own)
  std::string report;           // default report/<scenario name>
  int domain{-1};               // default: leased (runtime::DomainLease)
  long long seed{-1};           // default: the scenario's
  double initial_yaw_deg{0.0};  // the torso's heading at t = 0
  // The simulator's trial options, passed on as given (--friction-scale 1.1, --payload 2 0 0 0,
  // --no-wheel-encoders, ...; runtime::AddSimulationOptions has the list).
  std::vector<std::string> sim_options;
  bool inprocess{false};      // skate-inprocess instead of skate-sim + skate-host over DDS
  bool evaluate_only{false};  // evaluate an existing report folder, run nothing
  bool view{false};           // then write the replay page into <report>/view (skate view)
  bool quiet{false};
  std::vector<std::string> command_line;  // for the report's provenance
};
// Runs a scenario through skate-sim and skate-host over DDS and checks its criteria. Exit 0 all
// criteria hold, 1 some fail, 2 bad input, 3 the run failed, 5 the simulator and the host both
// lost each other (no result).
int RunScenario(const RunOptions& options);
// The replay page of a run's report folder into <report>/view (view_command.cc); exit code.
int WriteRunReplay(const std::string& report);

struct RegressOptions {
  std::string configs{"configs"};        // holds scenarios/ and reference/
  std::string report{"report/regress"};  // report folder
  int trials{5};                         // per Table I gait
  int jobs{0};                           // runs at a time (0: the machine's cores)
  bool vary_conditions{true};            // trials 2.. vary friction (±10 %) and yaw (±2°)
  bool check{false};                     // exit 1 when a trial, band, ratio, cell or plot fails
  std::vector<std::string> only;         // scenario names (default: all)
  // Band or ratio checks (names as in cot_bands.csv) known to fail, each an open issue: they
  // are reported, and must still fail (a known gap that holds is an error: drop the flag).
  std::vector<std::string> known_gaps;
  std::vector<std::string> command_line;  // for the report's provenance
};
// Runs every scenario (the Table I gaits several times), writes Table I and the figures.
int RunRegress(const RegressOptions& options);

struct SecurityInitOptions {
  std::string dir;
  bool force{false};  // replace an existing setup
};
// `skate security init DIR`: CA, identities, signed governance and permissions (openssl).
int RunSecurityInit(const SecurityInitOptions& options);

}  // namespace skate::tools
