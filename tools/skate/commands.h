#pragma once
// Subcommands of the `skate` front end. Each returns the process exit code.

#include <string>

namespace skate::tools {

// Loads and configures everything CONFIG names without running; prints a summary.
int RunCheck(const std::string& config_path);
// Lists the plugin libraries found, their classes and interface versions.
int RunPlugins(bool verbose);

struct RunOptions {
  std::string scenario;
  std::string report;  // default report/<scenario name>
  int domain{-1};      // default: 100 + pid % 100
  long long seed{-1};  // default: the scenario's
  bool quiet{false};
};
// Runs a scenario through skate-sim and skate-host over DDS and checks its criteria.
int RunScenario(const RunOptions& options);

}  // namespace skate::tools
