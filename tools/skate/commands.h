#pragma once
// Subcommands of the `skate` front end. Each returns the process exit code.

#include <string>

namespace skate::tools {

// Loads and configures everything CONFIG names without running; prints a summary.
int RunCheck(const std::string& config_path);
// Lists the plugin libraries found, their classes and interface versions.
int RunPlugins(bool verbose);

}  // namespace skate::tools
