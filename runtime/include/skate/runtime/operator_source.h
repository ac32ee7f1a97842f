#pragma once
// Where the host's operator command comes from each tick: a scenario's timed script (applied by
// step number, so lockstep runs are deterministic) or a live operator (DDS, dds_links.h).

#include <cstdint>

#include "skate/config/scenario_config.h"
#include "skate/evaluation/summaries.h"
#include "skate/types.h"

namespace skate::runtime {

class OperatorSource {
 public:
  virtual ~OperatorSource() = default;
  // The command for the tick of `sensors`. Real time: no allocation.
  virtual OperatorCommand CommandFor(const SensorFrame& sensors) = 0;
  // The operator figures of the host summary (accepted, rejected, deadman stops, ...).
  virtual void Report(evaluation::HostSummary* /*summary*/) const {}
  virtual const char* name() const = 0;
  // Whether the mode in force was chosen from the velocity ("auto"), and how many times the
  // mode changed (controller status).
  virtual bool mode_automatic() const { return false; }
  virtual std::uint32_t mode_changes() const { return 0; }
};

// A scenario's <commands>, by step number.
class ScriptedOperator final : public OperatorSource {
 public:
  // `scenario` must outlive this.
  ScriptedOperator(const ScenarioConfig& scenario, double control_hz)
      : scenario_(scenario), control_hz_(control_hz) {}
  OperatorCommand CommandFor(const SensorFrame& sensors) override {
    return scenario_.CommandAt(sensors.step, control_hz_);
  }
  const char* name() const override { return "scenario script"; }

 private:
  const ScenarioConfig& scenario_;
  double control_hz_;
};

}  // namespace skate::runtime
