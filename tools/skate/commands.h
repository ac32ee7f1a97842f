#pragma once
// Subcommands of the `skate` front end. Each returns the process exit code.

#include <string>
#include <vector>

namespace skate::tools {

// Loads and configures everything CONFIG names without running; prints a summary.
int RunCheck(const std::string& config_path);
// Lists the plugin libraries found, their classes and interface versions.
int RunPlugins(bool verbose);

struct RunOptions {
  std::string scenario;
  std::string report;           // default report/<scenario name>
  int domain{-1};               // default: 100 + pid % 100
  long long seed{-1};           // default: the scenario's
  double initial_yaw_deg{0.0};  // the torso's heading at t = 0
  bool quiet{false};
};
// Runs a scenario through skate-sim and skate-host over DDS and checks its criteria. Exit 0 all
// criteria hold, 1 some fail, 2 bad input, 3 the run failed, kExitPeerLost the simulator and
// the host both lost each other (no result).
inline constexpr int kExitPeerLost = 5;
int RunScenario(const RunOptions& options);

struct RegressOptions {
  std::string configs{"configs"};        // holds scenarios/ and reference/
  std::string report{"report/regress"};  // report folder
  int trials{5};                         // per Table I gait
  int jobs{2};                           // runs at a time
  bool vary_conditions{true};            // trials 2.. vary friction (±10 %) and yaw (±2°)
  bool check{false};                     // exit 1 when a band, ratio, cell or plot fails
  std::vector<std::string> only;         // scenario names (default: all)
  // Band or ratio checks (names as in cot_bands.csv) known to fail, each an open issue: they
  // are reported, and must still fail (a known gap that holds is an error: drop the flag).
  std::vector<std::string> known_gaps;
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
