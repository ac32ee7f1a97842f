#pragma once
// Plays a scenario's <commands> live on the wall clock: the command in force at t seconds
// after Start() is the last <at> with time <= t (stand before the first), as the host applies
// a script by step number in lockstep. Ends after the scenario's duration.

#include <chrono>

#include "command_source.h"
#include "skate/config/scenario_config.h"

namespace skate::teleop {

class ScriptSource : public CommandSource {
 public:
  explicit ScriptSource(ScenarioConfig scenario) : scenario_(std::move(scenario)) {}
  // Starts the clock (the teleop calls it once the robot listens).
  void Start() { start_ = std::chrono::steady_clock::now(); }
  bool Poll(std::chrono::milliseconds timeout, OperatorCommand* command) override;
  double Elapsed() const;
  const ScenarioConfig& scenario() const { return scenario_; }

 private:
  ScenarioConfig scenario_;
  std::chrono::steady_clock::time_point start_{std::chrono::steady_clock::now()};
};

// The command of `scenario` at `t` seconds (exposed for tests).
OperatorCommand ScriptCommandAt(const ScenarioConfig& scenario, double t);

}  // namespace skate::teleop
