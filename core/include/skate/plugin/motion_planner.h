#pragma once
// Motion planner plugin: state + operator command -> motion plan.

#include "skate/plugin/plugin.h"
#include "skate/types.h"

namespace skate {

class SKATE_API MotionPlanner : public Plugin {
 public:
  static constexpr const char* kInterfaceName = "skate::MotionPlanner";
  static constexpr unsigned kInterfaceVersion = 1;
  ~MotionPlanner() override;

  // Real-time: no allocation, no exceptions.
  virtual UpdateStatus Update(const RobotState& state, const OperatorCommand& command,
                              MotionPlan* plan) noexcept = 0;
};

}  // namespace skate
