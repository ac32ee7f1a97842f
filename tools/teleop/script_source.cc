#include "script_source.h"

#include <thread>

namespace skate::teleop {

OperatorCommand ScriptCommandAt(const ScenarioConfig& scenario, double t) {
  OperatorCommand command;
  for (const TimedCommand& c : scenario.commands) {
    if (c.time > t) break;
    command = c.command;
  }
  return command;
}

double ScriptSource::Elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool ScriptSource::Poll(std::chrono::milliseconds timeout, OperatorCommand* command) {
  std::this_thread::sleep_for(timeout);  // the script has no input to wait for: pace the loop
  const double t = Elapsed();
  if (t >= scenario_.duration) {
    *command = ScriptCommandAt(scenario_, scenario_.duration);
    command->v_forward = command->v_lateral = command->yaw_rate = 0.0;
    return false;
  }
  *command = ScriptCommandAt(scenario_, t);
  return true;
}

}  // namespace skate::teleop
