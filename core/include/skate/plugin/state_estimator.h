#pragma once
// State estimator plugin: sensors (+ the last command) -> RobotState.

#include "skate/plugin/plugin.h"
#include "skate/types.h"

namespace skate {

class SKATE_API StateEstimator : public Plugin {
 public:
  static constexpr const char* kInterfaceName = "skate::StateEstimator";
  static constexpr unsigned kInterfaceVersion = 1;
  ~StateEstimator() override;

  // `plan` is the previous tick's plan (leg phases tell which contacts are meant to be loaded).
  // Real-time: no allocation, no exceptions.
  virtual UpdateStatus Update(const SensorFrame& sensors, const MotionPlan& plan,
                              RobotState* state) noexcept = 0;
};

}  // namespace skate
