#include "skate/runtime/mode_arbiter.h"

#include <algorithm>
#include <cmath>

namespace skate::runtime {

OperatorCommand ModeArbiter::Arbitrate(double time, const OperatorCommand& filtered,
                                       const OperatorCommand& requested) {
  OperatorCommand out = filtered;
  if (!automatic_) {
    out.mode = mode_;
    return out;
  }
  const double v = filtered.v_forward;
  switch (mode_) {
    case SkateMode::kStand:
      if (v > spec_.auto_start_speed) {
        Set(SkateMode::kSkateForward);
      } else if (v < -spec_.auto_start_speed) {
        Set(SkateMode::kSkateBackward);
      }
      idle_since_ = -1.0;
      break;
    case SkateMode::kSkateForward:
    case SkateMode::kSkateBackward:
    case SkateMode::kWalk: {
      // Along the mode's own direction only: a reversal is a stop first. Idle once the operator
      // asks for (almost) nothing, however far the ramped command still has to decay.
      const double asked =
          mode_ == SkateMode::kSkateBackward ? -requested.v_forward : requested.v_forward;
      const bool idle = asked < spec_.auto_stop_speed &&
                        !(std::abs(requested.yaw_rate) > spec_.auto_turn_yaw_rate);
      if (!idle) {
        idle_since_ = -1.0;
      } else if (idle_since_ < 0.0) {
        idle_since_ = time;
      } else if (time - idle_since_ >= spec_.auto_idle_time) {
        Set(SkateMode::kStand);
        idle_since_ = -1.0;
      }
      break;
    }
  }
  if (mode_ == SkateMode::kSkateForward) out.v_forward = std::max(0.0, v);
  if (mode_ == SkateMode::kSkateBackward) out.v_forward = std::min(0.0, v);
  out.mode = mode_;
  return out;
}

}  // namespace skate::runtime
