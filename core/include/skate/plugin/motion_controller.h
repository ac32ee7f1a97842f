#pragma once
// Motion controller plugin: state + plan -> joint commands.

#include "skate/plugin/plugin.h"
#include "skate/types.h"

namespace skate {

class SKATE_API MotionController : public Plugin {
 public:
  static constexpr const char* kInterfaceName = "skate::MotionController";
  static constexpr unsigned kInterfaceVersion = 1;
  ~MotionController() override;

  // Real-time: no allocation, no exceptions.
  virtual UpdateStatus Update(const RobotState& state, const MotionPlan& plan,
                              JointCommand* command) noexcept = 0;
};

}  // namespace skate
