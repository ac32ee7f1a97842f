// A well-formed plugin library for the loader tests: an estimator, a planner, and an estimator
// that claims a future interface version.

#include "skate/plugin/motion_planner.h"
#include "skate/plugin/plugin_abi.h"
#include "skate/plugin/state_estimator.h"

// Counts live instances so a test can see the object was destroyed.
extern "C" {
__attribute__((visibility("default"))) int skate_test_live_objects = 0;
}

namespace skate::test {

class EchoEstimator : public StateEstimator {
 public:
  EchoEstimator() { ++skate_test_live_objects; }
  ~EchoEstimator() override { --skate_test_live_objects; }
  void Configure(const PluginContext&) override {}
  UpdateStatus Update(const SensorFrame& sensors, const MotionPlan&,
                      RobotState* state) noexcept override {
    state->step = sensors.step;
    return UpdateStatus::Ok();
  }
};

class IdlePlanner : public MotionPlanner {
 public:
  void Configure(const PluginContext&) override {}
  UpdateStatus Update(const RobotState&, const OperatorCommand&, MotionPlan*) noexcept override {
    return UpdateStatus::Ok();
  }
};

class FutureEstimator : public EchoEstimator {
 public:
  static constexpr unsigned kInterfaceVersion = 7;
};

}  // namespace skate::test

SKATE_PLUGIN_LIBRARY("skate_test_good",
                     SKATE_PLUGIN_CLASS(skate::test::EchoEstimator, "test::EchoEstimator"),
                     SKATE_PLUGIN_CLASS(skate::test::IdlePlanner, "test::IdlePlanner"),
                     SKATE_PLUGIN_CLASS(skate::test::FutureEstimator, "test::FutureEstimator"))
