// skate::JointPdController — joint-space position/velocity tracking of the plan's leg
// references through damped-least-squares IK. No force control: a baseline and a way to stand
// the robot up; the VMC is the skating controller.

#include <Eigen/Core>

#include "skate/config/parameter_reader.h"
#include "skate/model/robot_model.h"
#include "skate/plugin/motion_controller.h"
#include "skate/plugin/plugin_abi.h"
#include "skate/plugin/skate_model.h"

namespace skate::plugins {

class JointPdController final : public MotionController {
 public:
  void Configure(const PluginContext& context) override {
    model_ = context.model;
    skate_ = context.skate;
    data_ = model_->MakeData();
    kp_ = context.params->GetDouble("kp", 200.0, 0.0, 1e4, "N·m/rad");
    kd_ = context.params->GetDouble("kd", 5.0, 0.0, 1e3, "N·m·s/rad");
  }

  UpdateStatus Update(const RobotState& state, const MotionPlan& plan,
                      JointCommand* command) noexcept override {
    Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
    X_IB.linear() = state.q_IB.toRotationMatrix();
    X_IB.translation() = state.p_IB_I;
    model_->UpdateKinematics(X_IB, state.q, &data_);
    const Eigen::Matrix3d R_BC = X_IB.linear().transpose() * state.R_IC;
    command->step = state.step;
    for (int i = 0; i < model_->num_legs(); ++i) {
      const RobotLeg& leg = model_->legs()[i];
      const LegReference& ref = plan.legs[i];
      const Eigen::Isometry3d X_IF = model_->FramePose(data_, leg.foot_frame);
      const Eigen::Vector3d p_IWi_I =
          skate_->ComputeContact(X_IF, X_IB.linear(), state.terrain, ref.phase).p_IWi_I;
      // Keep the current contact-to-foot offset: the reference is for the contact point.
      const Eigen::Vector3d p_WiF_B = X_IB.linear().transpose() * (X_IF.translation() - p_IWi_I);
      const Eigen::Vector3d p_BF_B = R_BC * ref.p_BWi_C + p_WiF_B;
      const int n = static_cast<int>(leg.joints.size());
      for (int k = 0; k < n; ++k) q_leg_[k] = state.q[leg.joints[k]];
      model_->SolveLegIk(i, p_BF_B, q_leg_.head(n));
      for (int k = 0; k < n; ++k) {
        const int j = leg.joints[k];
        command->mode[j] = JointMode::kPositionVelocity;
        command->q_d[j] = q_leg_[k];
        command->qd_d[j] = 0.0;
        command->kp[j] = kp_;
        command->kd[j] = kd_;
        command->tau_ff[j] = 0.0;
      }
    }
    return UpdateStatus::Ok();
  }

 private:
  const RobotModel* model_{nullptr};
  const SkateModel* skate_{nullptr};
  RobotData data_;
  Eigen::Matrix<double, kMaxLegJoints, 1> q_leg_{Eigen::Matrix<double, kMaxLegJoints, 1>::Zero()};
  double kp_{200.0};
  double kd_{5.0};
};

}  // namespace skate::plugins

SKATE_PLUGIN_LIBRARY("skate_controllers", SKATE_PLUGIN_CLASS(skate::plugins::JointPdController,
                                                             "skate::JointPdController"))
