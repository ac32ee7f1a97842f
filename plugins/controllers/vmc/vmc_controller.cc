// skate::VmcController — the paper's controller (Sec. IV): the virtual model (eq. 1), the
// contact-force QP (eq. 2), the glide-direction spring-damper (eq. 3) and the Jacobian-transpose
// torque map with the gravity of every body (eq. 4); swing legs track joint references from
// damped-least-squares IK. All in the control frame C; real-time safe after Configure.
// A leg whose skate the plan asks locked (MotionPlan::wheel_lock) stands like a foot once its
// locks have had their engage time: the QP gives its whole force inside the locked rows (a
// friction pyramid); until then, and from the moment it is let go, it rolls.

#include <algorithm>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "contact_force_distribution.h"
#include "skate/config/parameter_reader.h"
#include "skate/model/robot_model.h"
#include "skate/plugin/motion_controller.h"
#include "skate/plugin/plugin_abi.h"
#include "skate/plugin/skate_model.h"
#include "skate/plugin/wheel_lock_tracker.h"
#include "virtual_model.h"

namespace skate::plugins::vmc {
namespace {

Eigen::Vector3d Vector3(const ParameterReader& p, const char* name, const Eigen::Vector3d& d) {
  return p.GetVector(name, Eigen::VectorXd(d));
}

const char* QpFault(QpStatus status) {
  switch (status) {
    case QpStatus::kInfeasible:
      return "contact-force QP infeasible";
    case QpStatus::kNotPositiveDefinite:
      return "contact-force QP not positive definite";
    case QpStatus::kIterationLimit:
      return "contact-force QP hit its iteration limit";
    case QpStatus::kNotFinite:
      return "contact-force QP not finite (bad state?)";
    case QpStatus::kBadSize:
      return "contact-force QP: no contacts or too many";
    case QpStatus::kOptimal:
      break;
  }
  return "contact-force QP failed";
}

bool Satisfies(const ContactConstraintRows& rows, const Eigen::Vector3d& f) {
  for (int i = 0; i < rows.num_inequalities; ++i) {
    if (rows.G.row(i).dot(f) > rows.h[i] + 1e-9) return false;
  }
  return true;
}

}  // namespace

class VmcController final : public MotionController {
 public:
  void Configure(const PluginContext& context) override {
    model_ = context.model;
    skate_ = context.skate;
    data_ = model_->MakeData();
    const ParameterReader& p = *context.params;
    VirtualModelGains gains;
    gains.kp_force = Vector3(p, "kp_force", gains.kp_force);
    gains.ki_force = Vector3(p, "ki_force", gains.ki_force);
    gains.kd_force = Vector3(p, "kd_force", gains.kd_force);
    gains.kp_torque = Vector3(p, "kp_torque", gains.kp_torque);
    gains.ki_torque = Vector3(p, "ki_torque", gains.ki_torque);
    gains.kd_torque = Vector3(p, "kd_torque", gains.kd_torque);
    gains.integral_limit = p.GetDouble("integral_limit", gains.integral_limit, 0.0, 1.0);
    // Gains tuned on one robot, kept for another: the force gains times the mass ratio and the
    // torque gains times the inertia ratio per torso axis keep the closed loop's frequencies and
    // damping ratios (`skate robot init` writes both from the template's robot and the new one).
    const double force_scale = p.GetDouble("force_gain_scale", 1.0, 0.01, 100.0);
    const Eigen::Vector3d torque_scale = Vector3(p, "torque_gain_scale", Eigen::Vector3d::Ones());
    if (!(torque_scale.minCoeff() >= 0.01 && torque_scale.maxCoeff() <= 100.0)) {
      p.Fail("torque_gain_scale", "expected three factors in [0.01, 100]");
    }
    gains.kp_force *= force_scale;
    gains.ki_force *= force_scale;
    gains.kd_force *= force_scale;
    gains.kp_torque = gains.kp_torque.cwiseProduct(torque_scale);
    gains.ki_torque = gains.ki_torque.cwiseProduct(torque_scale);
    gains.kd_torque = gains.kd_torque.cwiseProduct(torque_scale);
    virtual_model_.Configure(gains, model_->total_mass(), context.control_period);
    Eigen::Matrix<double, 6, 1> S;
    S << Vector3(p, "wrench_weight_force", Eigen::Vector3d(0.1, 1.0, 1.0)),
        Vector3(p, "wrench_weight_torque", Eigen::Vector3d(10.0, 10.0, 10.0));
    distribution_.Configure(S, p.GetDouble("force_regularization", 1e-4, 1e-9, 1.0));
    kp_glide_ = p.GetDouble("kp_glide", 400.0, 0.0, 1e5, "N/m");
    kd_glide_ = p.GetDouble("kd_glide", 40.0, 0.0, 1e4, "N·s/m");
    // The same spring-damper drives a pushing claw back along the glide: its force is the push.
    kp_push_ = p.GetDouble("kp_push", kp_push_, 0.0, 1e5, "N/m");
    kd_push_ = p.GetDouble("kd_push", kd_push_, 0.0, 1e4, "N·s/m");
    kp_swing_ = p.GetDouble("kp_swing", 150.0, 0.0, 1e4, "N·m/rad");
    kd_swing_ = p.GetDouble("kd_swing", 4.0, 0.0, 1e3, "N·m·s/rad");
    gravity_I_ = Eigen::Vector3d(0.0, 0.0, -p.GetDouble("gravity", 9.81, 0.0, 30.0, "m/s²"));
    Q_gravity_.setZero(model_->num_velocities());
    tau_.setZero(model_->num_joints());
    // A skate splits each contact force: glide component from eq. (3), the rest from the QP.
    splits_glide_ = skate_->GlidesIn(LegPhase::kStance);
    locks_.Configure(*skate_, model_->num_legs());
  }

  void Activate() override {
    virtual_model_.Reset();
    locks_.Reset();
  }

  UpdateStatus Update(const RobotState& state, const MotionPlan& plan,
                      JointCommand* command) noexcept override {
    const RobotModel& model = *model_;
    Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
    X_IB.linear() = state.q_IB.toRotationMatrix();
    X_IB.translation() = state.p_IB_I;
    model.UpdateKinematics(X_IB, state.q, &data_);
    const Eigen::Matrix3d& R_IC = state.R_IC;
    const Eigen::Matrix3d R_CI = R_IC.transpose();
    const Eigen::Matrix3d R_IB = X_IB.linear();

    // Eq. (1): the desired torso wrench in C, gravity of every body compensated.
    TorsoState torso{R_CI * state.p_IB_I, R_CI * state.v_IB_I, R_CI * state.w_IB_I,
                     Eigen::Quaterniond(R_CI * R_IB)};
    TorsoReference ref{plan.p_IB_C, plan.v_IB_C, plan.a_IB_C, plan.w_IB_C, plan.q_CB};
    const Eigen::Vector3d f_gravity_I = model.total_mass() * gravity_I_;
    const Eigen::Vector3d tau_gravity_B_I =
        (model.CenterOfMass(data_) - state.p_IB_I).cross(f_gravity_I);
    Eigen::Vector3d f_d_C, t_d_C;
    virtual_model_.ComputeWrench(torso, ref, R_CI * f_gravity_I, R_CI * tau_gravity_B_I, &f_d_C,
                                 &t_d_C);

    if (!locks_.Update(state.time, plan.wheel_lock)) {
      return UpdateStatus::Fault("the plan asks to lock a skate that has no wheel lock");
    }
    command->wheel_lock = plan.wheel_lock;

    // Eq. (3) first: along each contact's glide direction s, a spring-damper on the contact
    // point relative to B. A rolling skate cannot pass it to the ground (it moves the leg), but a
    // pushing claw can: the QP of eq. (2) distributes the desired wrench less the pushes' moments,
    // so their yaw and pitch moments are balanced by the other legs instead of disturbing the
    // torso. (A push's force along the glide is the propulsion; the virtual model asks for none.)
    distribution_.Clear();
    int num_contacts = 0;
    Eigen::Vector3d t_push_C = Eigen::Vector3d::Zero();
    for (int i = 0; i < model.num_legs(); ++i) {
      const LegPhase phase = plan.legs[i].phase;
      const LegReference& leg_ref = plan.legs[i];
      contact_of_leg_[i] = -1;
      lambda_m_[i] = 0.0;
      if (phase == LegPhase::kSwing) continue;
      const RobotLeg& leg = model.legs()[i];
      const Eigen::Isometry3d X_IF = model.FramePose(data_, leg.foot_frame);
      const ContactFrame cf = skate_->ComputeContact(X_IF, R_IB, state.terrain, phase);
      p_IWi_I_[i] = cf.p_IWi_I;
      R_CT_[i] = R_CI * cf.R_IT;
      if (StandsLocked(i, phase)) {
        skate_->ComputeLockedConstraintRows(R_CT_[i], &rows_[i]);
      } else {
        skate_->ComputeConstraintRows(phase, R_CT_[i], &rows_[i]);
      }
      const Eigen::Vector3d p_BWi_C = R_CI * (cf.p_IWi_I - state.p_IB_I);
      if (!distribution_.AddContact(p_BWi_C, rows_[i])) {
        return UpdateStatus::Fault("too many contacts for the contact-force QP");
      }
      contact_of_leg_[i] = num_contacts++;
      if (!splits_glide_ || StandsLocked(i, phase)) continue;
      model.LegJacobian(data_, i, p_IWi_I_[i], &J_leg_I_[i]);
      const Eigen::Vector3d s_C = R_CT_[i].col(0);
      Eigen::Vector3d v_BWi_I = state.w_IB_I.cross(p_IWi_I_[i] - state.p_IB_I);
      for (size_t k = 0; k < leg.joints.size(); ++k) {
        v_BWi_I += J_leg_I_[i].col(static_cast<Eigen::Index>(k)) * state.qd[leg.joints[k]];
      }
      const Eigen::Vector3d v_BWi_C = R_CI * v_BWi_I;
      const bool push = phase == LegPhase::kPush;
      lambda_m_[i] = -(push ? kp_push_ : kp_glide_) * s_C.dot(leg_ref.p_BWi_C - p_BWi_C) -
                     (push ? kd_push_ : kd_glide_) * s_C.dot(leg_ref.v_BWi_C - v_BWi_C);
      if (push) t_push_C += p_BWi_C.cross(lambda_m_[i] * s_C);
    }
    if (num_contacts == 0) return UpdateStatus::Fault("no leg in contact: nothing to stand on");
    // Eq. (2).
    const QpStatus status = distribution_.Solve(f_d_C, t_d_C - t_push_C);
    if (status != QpStatus::kOptimal) return UpdateStatus::Fault(QpFault(status));

    // Eq. (4): τ = -Σ_i J_Wiᵀ (S_f λ_f + (I - S_f) λ_m) - Σ_k J_kᵀ f_g,k (joint rows).
    model.GravityGeneralizedForce(data_, gravity_I_, Q_gravity_);
    tau_ = -Q_gravity_.tail(model.num_joints());
    command->step = state.step;
    for (int i = 0; i < model.num_legs(); ++i) {
      const RobotLeg& leg = model.legs()[i];
      const LegReference& leg_ref = plan.legs[i];
      if (contact_of_leg_[i] < 0) {
        SwingLeg(i, state, X_IB, R_IC, leg_ref, command);
        continue;
      }
      Eigen::Vector3d lambda_C = distribution_.force(contact_of_leg_[i]);
      if (!splits_glide_ || StandsLocked(i, leg_ref.phase)) {  // the QP's force, whole
        model.LegJacobian(data_, i, p_IWi_I_[i], &J_leg_I_[i]);
      } else {  // the glide split of eq. (3); the loop above kept the contact's Jacobian
        const Eigen::Vector3d s_C = R_CT_[i].col(0);
        const double lambda_m = lambda_m_[i];
        const Eigen::Vector3d lambda_f_C = lambda_C - s_C.dot(lambda_C) * s_C;
        lambda_C = lambda_f_C + lambda_m * s_C;
        // A pushing claw transmits its glide force through friction: stay inside its rows.
        if (leg_ref.phase == LegPhase::kPush && !Satisfies(rows_[i], lambda_C)) {
          double lo = 0.0, hi = 1.0;
          for (int it = 0; it < 20; ++it) {
            const double mid = 0.5 * (lo + hi);
            (Satisfies(rows_[i], lambda_f_C + mid * lambda_m * s_C) ? lo : hi) = mid;
          }
          lambda_C = lambda_f_C + lo * lambda_m * s_C;
        }
      }
      const Eigen::Vector3d lambda_I = R_IC * lambda_C;
      for (size_t k = 0; k < leg.joints.size(); ++k) {
        const int j = leg.joints[k];
        tau_[j] -= J_leg_I_[i].col(static_cast<Eigen::Index>(k)).dot(lambda_I);
        const double limit = model.joints()[j].effort;
        command->mode[j] = JointMode::kTorque;
        command->tau_ff[j] = std::clamp(tau_[j], -limit, limit);
        command->kp[j] = command->kd[j] = command->q_d[j] = command->qd_d[j] = 0.0;
      }
    }
    return UpdateStatus::Ok();
  }

 private:
  // On its engaged locks (WheelLockTracker) in stance: a foot, not a rolling skate.
  bool StandsLocked(int leg, LegPhase phase) const {
    return phase == LegPhase::kStance && locks_.locked(leg);
  }

  // Joint position/velocity tracking of the swing reference through DLS IK, with the leg's
  // gravity torques as feed-forward.
  void SwingLeg(int i, const RobotState& state, const Eigen::Isometry3d& X_IB,
                const Eigen::Matrix3d& R_IC, const LegReference& ref, JointCommand* command) {
    const RobotModel& model = *model_;
    const RobotLeg& leg = model.legs()[i];
    const int n = static_cast<int>(leg.joints.size());
    const Eigen::Matrix3d R_BI = X_IB.linear().transpose();
    const Eigen::Isometry3d X_IF = model.FramePose(data_, leg.foot_frame);
    const Eigen::Vector3d p_IWi_I =
        skate_->ComputeContact(X_IF, X_IB.linear(), state.terrain, LegPhase::kSwing).p_IWi_I;
    // The reference is for the contact point; keep the current contact-to-foot offset.
    const Eigen::Vector3d p_BF_B =
        R_BI * R_IC * ref.p_BWi_C + R_BI * (X_IF.translation() - p_IWi_I);
    for (int k = 0; k < n; ++k) q_leg_[k] = state.q[leg.joints[k]];
    model.SolveLegIk(i, p_BF_B, q_leg_.head(n), 10);
    // qd_d = J⁺ v with the leg's Jacobian in B (damped least squares).
    Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxLegJoints> J_leg;
    model.LegJacobian(data_, i, X_IF.translation(), &J_leg);
    J_leg = R_BI * J_leg;
    const Eigen::Vector3d v_B = R_BI * R_IC * ref.v_BWi_C;
    const Eigen::Matrix3d JJt = J_leg * J_leg.transpose() + 1e-4 * Eigen::Matrix3d::Identity();
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLegJoints, 1> qd =
        J_leg.transpose() * JJt.ldlt().solve(v_B);
    for (int k = 0; k < n; ++k) {
      const int j = leg.joints[k];
      const double limit = model.joints()[j].effort;
      command->mode[j] = JointMode::kPositionVelocity;
      command->q_d[j] = q_leg_[k];
      command->qd_d[j] = qd[k];
      command->kp[j] = kp_swing_;
      command->kd[j] = kd_swing_;
      command->tau_ff[j] = std::clamp(tau_[j], -limit, limit);  // gravity only
    }
  }

  static constexpr int kMaxLegs = ContactForceDistribution::kMaxContacts;
  const RobotModel* model_{nullptr};
  const SkateModel* skate_{nullptr};
  RobotData data_;
  VirtualModel virtual_model_;
  ContactForceDistribution distribution_;
  Eigen::VectorXd Q_gravity_;
  Eigen::VectorXd tau_;
  Eigen::Vector3d gravity_I_{0.0, 0.0, -9.81};
  Eigen::Vector3d p_IWi_I_[kMaxLegs];
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxLegJoints>
      J_leg_I_[kMaxLegs];  // contact Jacobians, leg columns
  Eigen::Matrix3d R_CT_[kMaxLegs];
  ContactConstraintRows rows_[kMaxLegs];
  int contact_of_leg_[kMaxLegs] = {};
  double lambda_m_[kMaxLegs] = {};  // eq. (3) force along each contact's glide direction
  Eigen::Matrix<double, kMaxLegJoints, 1> q_leg_{Eigen::Matrix<double, kMaxLegJoints, 1>::Zero()};
  double kp_glide_{400.0}, kd_glide_{40.0};
  double kp_push_{1500.0}, kd_push_{80.0};
  double kp_swing_{150.0}, kd_swing_{4.0};
  bool splits_glide_{true};
  WheelLockTracker locks_;
};

}  // namespace skate::plugins::vmc

SKATE_PLUGIN_LIBRARY("skate_vmc",
                     SKATE_PLUGIN_CLASS(skate::plugins::vmc::VmcController, "skate::VmcController"))
