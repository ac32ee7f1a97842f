#pragma once
// Motion controller plugin: state + plan -> joint commands.

#include "skate/plugin/plugin.h"
#include "skate/types.h"

namespace skate {

class SKATE_API MotionController : public Plugin {
 public:
  static constexpr const char* kInterfaceName = "skate::MotionController";
  // 2: MotionPlan::wheel_lock, JointCommand::wheel_lock (a plugin built against 1 lays both out
  // differently).
  static constexpr unsigned kInterfaceVersion = 2;
  ~MotionController() override;

  // Real-time: no allocation, no exceptions.
  virtual UpdateStatus Update(const RobotState& state, const MotionPlan& plan,
                              JointCommand* command) noexcept = 0;
};

}  // namespace skate
