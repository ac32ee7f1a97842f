// Plugins that fail on purpose, for the host's fault containment tests: a controller whose
// update reports a fault after a number of ticks, and one whose configure throws.

#include "skate/config/parameter_reader.h"
#include "skate/plugin/motion_controller.h"
#include "skate/plugin/plugin_abi.h"

namespace skate::test {

class FailingController : public MotionController {
 public:
  void Configure(const PluginContext& context) override {
    fail_after_ = context.params->GetInt("fail_after_ticks", 100, 0, 1000000);
  }
  void Activate() override { ticks_ = 0; }
  UpdateStatus Update(const RobotState&, const MotionPlan&,
                      JointCommand* command) noexcept override {
    if (++ticks_ > fail_after_)
      return UpdateStatus::Fault("test::FailingController failed on purpose");
    // Until then: hold the joints where they are, softly.
    for (size_t j = 0; j < command->mode.size(); ++j) {
      command->mode[j] = JointMode::kDamping;
      command->kd[static_cast<Eigen::Index>(j)] = 1.0;
    }
    return UpdateStatus::Ok();
  }

 private:
  int fail_after_{100};
  int ticks_{0};
};

class ThrowingController : public MotionController {
 public:
  void Configure(const PluginContext&) override {
    throw std::runtime_error("cannot open /dev/imaginary_device");
  }
  UpdateStatus Update(const RobotState&, const MotionPlan&, JointCommand*) noexcept override {
    return UpdateStatus::Ok();
  }
};

}  // namespace skate::test

SKATE_PLUGIN_LIBRARY("skate_test_failing",
                     SKATE_PLUGIN_CLASS(skate::test::FailingController, "test::FailingController"),
                     SKATE_PLUGIN_CLASS(skate::test::ThrowingController,
                                        "test::ThrowingController"))
