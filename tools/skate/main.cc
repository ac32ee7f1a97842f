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

  CLI11_PARSE(app, argc, argv);
  if (check->parsed()) return skate::tools::RunCheck(config);
  if (plugins->parsed()) return skate::tools::RunPlugins(verbose);
  return 2;
}
