#pragma once
// When a leg stands on its locked skate: the one rule the controller and the estimator share.
// A planner asks for a leg's wheel locks in MotionPlan::wheel_lock; a lock takes its skate's
// lock_engage_time to hold (SkatePrimitive), so a leg counts as locked only once the plan has
// asked for it that long without a break, and as rolling the moment the plan lets go (a lock
// fading out is the rolling's safe side). Real time after Configure: no allocation.

#include <algorithm>
#include <array>
#include <cstdint>

#include "skate/capacities.h"
#include "skate/config/parameter_reader.h"
#include "skate/plugin/skate_model.h"

namespace skate {

class WheelLockTracker {
 public:
  // Configure time: which legs can lock (every one of a skate that CanLock; num_legs ≤
  // kMaxLegs) and the slowest lock's engage time.
  void Configure(const SkateModel& skate, int num_legs) {
    lockable_ = 0;
    engage_time_ = 0.0;
    if (skate.CanLock()) {
      lockable_ = (1u << std::clamp(num_legs, 0, kMaxLegs)) - 1u;
      for (const SkatePrimitive& p : skate.Geometry().primitives) {
        if (p.lock_torque > 0.0) engage_time_ = std::max(engage_time_, p.lock_engage_time);
      }
    }
    Reset();
  }
  void Reset() {
    asked_at_.fill(-1.0);
    locked_ = 0;
  }
  // The plan's request at `time` (s, robot time). False, changing nothing, when it asks to lock
  // a leg that cannot.
  bool Update(double time, std::uint32_t asked) {
    if ((asked & ~lockable_) != 0) return false;
    locked_ = 0;
    for (int i = 0; i < kMaxLegs; ++i) {
      if (((asked >> i) & 1u) == 0) {
        asked_at_[i] = -1.0;
        continue;
      }
      if (asked_at_[i] < 0.0) asked_at_[i] = time;
      if (time - asked_at_[i] >= engage_time_) locked_ |= 1u << i;
    }
    return true;
  }
  // Whether leg i stands on its engaged locks (after the last Update).
  bool locked(int leg) const { return ((locked_ >> leg) & 1u) != 0; }
  std::uint32_t lockable() const { return lockable_; }
  double engage_time() const { return engage_time_; }  // s

 private:
  std::uint32_t lockable_{0};
  double engage_time_{0.0};
  std::array<double, kMaxLegs> asked_at_{};  // s, when the plan began asking; -1 not asked
  std::uint32_t locked_{0};
};

// A planner's `lock_wheels` parameter (default false): the mask asking every one of the
// `num_legs` legs' locks, or 0. Configure time: refused at the parameter's line on a skate
// without a lock.
inline std::uint32_t ReadLockWheels(const ParameterReader& params, const SkateModel& skate,
                                    int num_legs) {
  if (!params.GetBool("lock_wheels", false)) return 0;
  if (!skate.CanLock()) {
    params.Fail("lock_wheels", "the skate has no wheel lock (a wheel skate's lock_torque > 0)");
  }
  return (1u << std::clamp(num_legs, 0, kMaxLegs)) - 1u;
}

}  // namespace skate
