// skate — the command-line front end: each subcommand adds itself (commands.h).

#include <CLI/CLI.hpp>

#include "../teleop/teleop_command.h"
#include "commands.h"
#include "skate/version.h"

int main(int argc, char** argv) {
  CLI::App app{"Skate: force-controlled quadrupeds on skates (version " SKATE_VERSION_STRING ")",
               "skate"};
  app.require_subcommand(1);
  app.set_version_flag("--version", SKATE_VERSION_STRING);
  const skate::tools::Command commands[] = {
      skate::tools::AddCheckCommand(&app),   skate::tools::AddPluginsCommand(&app),
      skate::tools::AddRunCommand(&app),     skate::tools::AddRegressCommand(&app),
      skate::teleop::AddTeleopCommand(&app), skate::tools::AddSecurityCommand(&app),
      skate::tools::AddRobotCommand(&app),   skate::tools::AddViewCommand(&app),
      skate::tools::AddSweepCommand(&app)};
  CLI11_PARSE(app, argc, argv);
  const std::vector<std::string> command_line(argv, argv + argc);
  for (const skate::tools::Command& c : commands) {
    if (c.app->parsed()) return c.run(command_line);
  }
  return 2;
}
