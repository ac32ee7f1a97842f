#pragma once
// Motion planner plugin: state + operator command -> motion plan.

#include "skate/plugin/plugin.h"
#include "skate/types.h"

namespace skate {

class SKATE_API MotionPlanner : public Plugin {
 public:
  static constexpr const char* kInterfaceName = "skate::MotionPlanner";
  // 2: MotionPlan::wheel_lock (a plugin built against 1 lays MotionPlan out differently).
  static constexpr unsigned kInterfaceVersion = 2;
  ~MotionPlanner() override;

  // Real-time: no allocation, no exceptions.
  virtual UpdateStatus Update(const RobotState& state, const OperatorCommand& command,
                              MotionPlan* plan) noexcept = 0;
};

}  // namespace skate
