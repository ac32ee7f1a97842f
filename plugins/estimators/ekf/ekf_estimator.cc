// skate::EkfEstimator — the state estimator of the paper (Sec. V): leg-odometry EKF (IMU +
// kinematics, glide direction left free), contact state from thresholded estimated contact
// force, terrain plane by least squares through recent contacts, control frame C from it.

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <Eigen/Core>

#include "leg_odometry_ekf.h"
#include "skate/config/parameter_reader.h"
#include "skate/config/sensor_spec.h"
#include "skate/math/plane_fit.h"
#include "skate/math/so3.h"
#include "skate/model/robot_model.h"
#include "skate/plugin/plugin_abi.h"
#include "skate/plugin/skate_model.h"
#include "skate/plugin/state_estimator.h"
#include "skate/plugin/wheel_lock_tracker.h"

namespace skate::plugins::ekf {

class EkfEstimator final : public StateEstimator {
 public:
  void Configure(const PluginContext& context) override {
    model_ = context.model;
    skate_ = context.skate;
    const ParameterReader& p = *context.params;
    if (model_->num_legs() > kMaxLegs) {
      throw ConfigError(p.file(), p.line(), p.owner(),
                        "at most " + std::to_string(kMaxLegs) + " legs are supported");
    }
    EkfNoise noise;
    noise.accelerometer = p.GetDouble("accelerometer_noise", noise.accelerometer, 0.0, 10.0);
    noise.gyro = p.GetDouble("gyro_noise", noise.gyro, 0.0, 10.0);
    gyro_noise_ = noise.gyro;
    noise.accelerometer_bias =
        p.GetDouble("accelerometer_bias_walk", noise.accelerometer_bias, 0.0, 1.0);
    noise.gyro_bias = p.GetDouble("gyro_bias_walk", noise.gyro_bias, 0.0, 1.0);
    noise.foot_stance = p.GetDouble("foot_stance_noise", noise.foot_stance, 1e-6, 1.0);
    noise.foot_glide = p.GetDouble("foot_glide_noise", noise.foot_glide, 1e-6, 100.0);
    noise.kinematics = p.GetDouble("kinematics_noise", noise.kinematics, 1e-6, 1.0);
    gravity_ = p.GetDouble("gravity", 9.81, 0.0, 30.0, "m/s²");
    // 0 turns the IMU attitude measurement off.
    attitude_noise_ = p.GetDouble("imu_attitude_noise", attitude_noise_, 0.0, 1.0, "rad");
    ekf_.Configure(model_->num_legs(), noise, Eigen::Vector3d(0, 0, -gravity_));
    contact_on_ = p.GetDouble("contact_force_on", 40.0, 0.0, 1e4, "N");
    contact_off_ = p.GetDouble("contact_force_off", 20.0, 0.0, 1e4, "N");
    // A touchdown taken only once the foot has stopped (0: off, the force alone): its contact
    // point at rest along the terrain normal (below contact_speed_max) while loaded, for
    // contact_settle_time. A leg the plan puts in stance before it lands carries its commanded
    // force in the air, and a contact taken there starts above the ground (walking on locked
    // wheels, whose swing ends a few millimetres up: every such touchdown raised the estimate).
    contact_speed_max_ = p.GetDouble("contact_speed_max", 0.0, 0.0, 10.0, "m/s");
    contact_settle_time_ = p.GetDouble("contact_settle_time", 0.0, 0.0, 1.0, "s");
    if (contact_speed_max_ == 0.0 && p.Has("contact_settle_time")) {
      p.Fail("contact_settle_time", "it needs a contact_speed_max > 0");
    }
    claw_force_ = p.GetDouble("claw_force", 15.0, 0.0, 1e4, "N");
    // How a push's claw is known to hold the ground (claw_detection). "force": the estimated
    // contact force along the glide exceeds claw_force. "geometry": the claw's lowest point comes
    // within claw_contact_height of the glide primitive's (the foot has pitched onto its toe),
    // with hysteresis up to claw_release_height. "force_and_geometry": both. The force estimate
    // from the joint torques shows the commanded push force whether or not the claw holds (a
    // rolling wheel or a sliding blade carries none of it; the leg's inertia does), so by force
    // alone a push whose claw misses the ground is taken as planted, and the torso's velocity is
    // dragged along with the foot: 0.5 m/s of error in 50 ms on the wheels' first push of a turn,
    // with no encoder to contradict it. On ice the force never tells (geometry alone). The
    // geometry rests on the skate model's claw and glide primitives meeting the ground as
    // modelled, so it is the robot config's choice; the default is the force alone.
    const std::string detection =
        p.GetChoice("claw_detection", "force", {"force", "geometry", "force_and_geometry"});
    claw_geometry_ = detection != "force";
    claw_force_needed_ = detection != "geometry";
    claw_contact_height_ = p.GetDouble("claw_contact_height", claw_contact_height_, -0.1, 0.1, "m");
    claw_release_height_ = p.GetDouble("claw_release_height", claw_release_height_, -0.1, 0.1, "m");
    // Yaw from the IMU's attitude output (0: off, yaw from the gyro alone). Only its drift is
    // used: the offset between it and the estimate at start-up is kept (the AHRS's absolute
    // heading carries a per-run bias).
    yaw_noise_ = p.GetDouble("imu_yaw_noise", yaw_noise_, 0.0, 1.0, "rad");
    initial_terrain_.offset = p.GetDouble("initial_terrain_height", 0.0, -100.0, 100.0, "m");
    // Passive-wheel encoders (when the robot has them, the frame says so): each rolling wheel's
    // speed is a measurement of the torso's velocity along the wheel's rolling direction. The
    // wheel carrying each leg's encoder (SkateGeometry::EncoderWheel) gives the geometry; the
    // rolling radius is its radius times wheel_radius_scale (a worn or deflected wheel rolls
    // smaller than nominal).
    const double radius_scale = p.GetDouble("wheel_radius_scale", 1.0, 0.5, 1.5);
    if (context.sensors == nullptr || context.sensors->wheel_encoders.present) {
      RobotData nominal = model_->MakeData();
      model_->UpdateKinematics(Eigen::Isometry3d::Identity(), model_->NominalJointPositions(),
                               &nominal);
      const SkateGeometry& geometry = skate_->Geometry();
      for (int i = 0; i < model_->num_legs(); ++i) {
        const RobotLeg& leg = model_->legs()[i];
        int w = -1;
        try {
          w = geometry.EncoderWheel(model_->FramePose(nominal, leg.foot_frame).translation(),
                                    leg.name);
        } catch (const std::invalid_argument& e) {
          throw ConfigError(p.file(), p.line(), p.owner(), e.what());
        }
        if (w < 0) continue;
        const SkatePrimitive& prim = geometry.primitives[static_cast<size_t>(w)];
        encoder_wheel_[i].present = have_wheel_ = true;
        encoder_wheel_[i].p_FC_F = prim.X_FP.translation();
        encoder_wheel_[i].a_F = prim.X_FP.linear().col(1);
        encoder_wheel_[i].radius = prim.radius * radius_scale;
        wheel_radius_ = std::max(wheel_radius_, encoder_wheel_[i].radius);
      }
    }
    use_wheel_encoders_ = p.GetBool("use_wheel_encoders", true);
    // σ of one wheel-speed sample, m/s. Default: the declared encoder's noise differentiated over
    // a control period (√2 σ_θ / T), times the radius, plus what the foot's rate adds.
    double encoder_noise = 1.05e-3;
    if (context.sensors != nullptr) encoder_noise = context.sensors->wheel_encoders.noise;
    const double from_encoder =
        wheel_radius_ * std::sqrt(2.0) * encoder_noise / context.control_period;
    wheel_speed_noise_ =
        p.GetDouble("wheel_speed_noise", std::hypot(from_encoder, 0.005), 1e-4, 10.0, "m/s");
    // Normalised innovation beyond which a wheel's reading is taken as a slip and skipped.
    wheel_gate_ = p.GetDouble("wheel_innovation_gate", 16.0, 1.0, 1e6);
    // An external velocity input (skate/odometry) is fused when it arrives; samples older than
    // the estimate history are dropped.
    use_odometry_ = p.GetBool("use_odometry", true);
    dt_default_ = context.control_period;
    on_skates_ = skate_->GlidesIn(LegPhase::kStance);
    data_ = model_->MakeData();
    Q_.setZero(model_->num_velocities());
    history_.setZero(3, kHistory);
    initial_contacts_.setZero(3, model_->num_legs());
    locks_.Configure(*skate_, model_->num_legs());
  }

  void Activate() override {
    initialized_ = false;
    settled_since_.fill(-1.0);
    locks_.Reset();
    history_count_ = history_next_ = 0;
    terrain_ = initial_terrain_;
    for (bool& c : contact_) c = false;
    for (bool& c : claw_down_) c = false;
    for (LegPhase& p : phase_) p = LegPhase::kStance;
    have_angles_ = false;
    odometry_sequence_ = 0;
    history_size_ = history_head_ = 0;
    wheel_updates_ = wheel_rejections_ = odometry_updates_ = 0;
  }

  UpdateStatus Update(const SensorFrame& sensors, const MotionPlan& plan,
                      RobotState* state) noexcept override {
    const RobotModel& model = *model_;
    const int legs = model.num_legs();
    if (!sensors.q.allFinite() || !sensors.qd.allFinite() || !sensors.imu.a_IB_B.allFinite() ||
        !sensors.imu.w_IB_B.allFinite() || !sensors.imu.q_IB.coeffs().allFinite()) {
      return UpdateStatus::Fault("non-finite sensor values");
    }
    if (!initialized_) Initialize(sensors);
    // A leg on its engaged wheel locks stands like a foot; a plan that asks to lock a skate
    // without a lock is the controller's fault to report: here the legs roll on.
    if (!locks_.Update(sensors.time, plan.wheel_lock)) locks_.Update(sensors.time, 0u);
    const double dt = sensors.time > last_time_ ? sensors.time - last_time_ : dt_default_;
    last_time_ = sensors.time;

    // Kinematics at the prior pose; contact points and their glide directions.
    Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
    X_IB.linear() = ekf_.R_IB();
    X_IB.translation() = ekf_.p_IB_I();
    model.UpdateKinematics(X_IB, sensors.q, &data_);
    model.GravityGeneralizedForce(data_, Eigen::Vector3d(0, 0, -gravity_), Q_);
    for (int i = 0; i < legs; ++i) {
      const RobotLeg& leg = model.legs()[i];
      const LegPhase phase = plan.legs.empty() ? LegPhase::kStance : plan.legs[i].phase;
      const Eigen::Isometry3d X_IF = model.FramePose(data_, leg.foot_frame);
      X_IF_[i] = X_IF;
      ContactFrame cf = skate_->ComputeContact(
          X_IF, X_IB.linear(), terrain_, phase == LegPhase::kSwing ? LegPhase::kStance : phase);
      bool claw_down = phase == LegPhase::kPush;
      if (claw_geometry_ && on_skates_ && phase == LegPhase::kPush) {
        // The claw's contact point against the glide primitive's, along the normal.
        const ContactFrame glide =
            skate_->ComputeContact(X_IF, X_IB.linear(), terrain_, LegPhase::kStance);
        const double above = terrain_.n_I.dot(cf.p_IWi_I - glide.p_IWi_I);
        claw_down = above < (claw_down_[i] ? claw_release_height_ : claw_contact_height_);
        if (!claw_down) cf = glide;  // still on the blade: it glides
      }
      p_BWi_B_[i] = X_IB.linear().transpose() * (cf.p_IWi_I - X_IB.translation());
      // Static contact force from the measured torques: τ = -J_jᵀ λ - Q_j(g).
      const int n = static_cast<int>(leg.joints.size());
      Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxLegJoints> Jl;
      model.LegJacobian(data_, i, cf.p_IWi_I, &Jl);
      Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLegJoints, 1> rhs(n);
      for (int k = 0; k < n; ++k) rhs[k] = -(sensors.tau[leg.joints[k]] + Q_[6 + leg.joints[k]]);
      // λ = (J Jᵀ + εI)⁻¹ J rhs, the least-squares solution of Jᵀ λ = rhs.
      const Eigen::Matrix3d JJt = Jl * Jl.transpose() + 1e-6 * Eigen::Matrix3d::Identity();
      force_I_[i] = JJt.ldlt().solve(Jl * rhs);
      const double normal = force_I_[i].dot(terrain_.n_I);
      const bool planned_swing = phase == LegPhase::kSwing;
      // On skates a contact is free along its glide — unless it is a push whose claw has bitten
      // (it pushes along the glide): a rolling wheel must not be taken for a planted claw.
      const Eigen::Vector3d s_I = cf.R_IT.col(0);
      // A claw the plan holds at rest in B at the end of its push (a parked brake, claw_brake.h)
      // carries no force along the glide, yet static friction holds it: planted by geometry.
      const bool held = phase == LegPhase::kPush && !plan.legs.empty() &&
                        plan.legs[i].phase_progress >= 1.0 && plan.legs[i].v_BWi_C.isZero();
      const bool claw_bitten = claw_down && (!claw_force_needed_ || held ||
                                             std::abs(force_I_[i].dot(s_I)) > claw_force_);
      // The claw touching down or lifting: the contact moves to another point of the foot.
      claw_changed_[i] = claw_geometry_ && claw_down != claw_down_[i];
      claw_down_[i] = claw_down;
      glide_I_[i] = on_skates_ && !claw_bitten && !locks_.locked(i) ? s_I : Eigen::Vector3d::Zero();
      const bool loaded = !planned_swing && normal > contact_on_;
      contact_now_[i] = contact_[i] ? !planned_swing && normal > contact_off_
                                    : loaded && Settled(i, sensors, cf, Jl);
      if (contact_[i] || !loaded) settled_since_[i] = -1.0;  // timed afresh at each touchdown
    }

    ekf_.Predict(sensors.imu.a_IB_B, sensors.imu.w_IB_B, dt, contact_now_, glide_I_);
    for (int i = 0; i < legs; ++i) {
      if (!contact_now_[i]) {
        contact_[i] = false;
        continue;
      }
      // A new contact, or the same leg touching with another part (wheel -> claw at a push):
      // a new point on the ground.
      if (!contact_[i] || phase_[i] != PhaseOf(plan, i) || claw_changed_[i]) {
        ekf_.ResetContact(i, p_BWi_B_[i]);
        RememberContact(ekf_.p_IWi_I(i));
      } else {
        ekf_.UpdateContact(i, p_BWi_B_[i]);
      }
      contact_[i] = true;
    }
    for (int i = 0; i < legs; ++i) phase_[i] = PhaseOf(plan, i);
    if (attitude_noise_ > 0.0 && yaw_noise_ > 0.0) {
      ekf_.UpdateAttitude(R_imu_offset_ * sensors.imu.q_IB.normalized().toRotationMatrix(),
                          attitude_noise_, yaw_noise_);
    } else if (attitude_noise_ > 0.0) {
      ekf_.UpdateGravityDirection(
          sensors.imu.q_IB.normalized().toRotationMatrix().transpose() * Eigen::Vector3d::UnitZ(),
          attitude_noise_);
    }
    UpdateWheelSpeeds(sensors, dt);
    UpdateOdometry(sensors);
    if (!ekf_.healthy()) return UpdateStatus::Fault("state estimate diverged (non-finite)");
    Remember(sensors.time);

    // Terrain through recent contacts, refreshed every 0.1 s.
    if (sensors.time - last_terrain_sample_ >= 0.1) {
      last_terrain_sample_ = sensors.time;
      for (int i = 0; i < legs; ++i) {
        if (contact_[i]) RememberContact(ekf_.p_IWi_I(i));
      }
      FitPlane(history_.leftCols(history_count_), Eigen::Vector3d::UnitZ(), &terrain_);
    }

    state->step = sensors.step;
    state->time = sensors.time;
    state->p_IB_I = ekf_.p_IB_I();
    state->q_IB = ekf_.q_IB();
    state->v_IB_I = ekf_.v_IB_I();
    state->w_IB_I = ekf_.R_IB() * (sensors.imu.w_IB_B - ekf_.gyro_bias());
    state->q = sensors.q;
    state->qd = sensors.qd;
    for (int i = 0; i < legs; ++i) {
      state->in_contact[i] = contact_[i] ? 1 : 0;
      state->f_Wi_I[i] = force_I_[i];
    }
    state->terrain = terrain_;
    state->R_IC = ControlFrameRotation(terrain_.n_I, ekf_.R_IB());
    FillCovariances(state);
    return UpdateStatus::Ok();
  }

 private:
  static constexpr int kHistory = 12;

  // The error state's covariance in ROS's order. Error state [δp δv δθ δb_a δb_g ...] with
  // R = R̂ Exp(δθ): the rotation error about I's axes is R δθ; v_B = Rᵀ v gives
  // δv_B = Rᵀ δv + [v_B]× δθ; ω_B = gyro - b_g gives δω_B = -δb_g plus the gyro's white noise
  // over a control period.
  void FillCovariances(RobotState* state) const {
    const auto& P = ekf_.covariance();
    const Eigen::Matrix3d& R = ekf_.R_IB();
    const Eigen::Vector3d v_B = R.transpose() * ekf_.v_IB_I();
    // By 3×3 blocks: a tick pays for what is not zero only.
    Eigen::Matrix<double, 6, 6>& C = state->pose_covariance;
    C.topLeftCorner<3, 3>() = P.block<3, 3>(0, 0);
    C.topRightCorner<3, 3>().noalias() = P.block<3, 3>(0, 6) * R.transpose();
    C.bottomLeftCorner<3, 3>() = C.topRightCorner<3, 3>().transpose();
    C.bottomRightCorner<3, 3>().noalias() = R * P.block<3, 3>(6, 6) * R.transpose();
    Eigen::Matrix<double, 3, 6> A;  // δv_B on (δv, δθ)
    A << R.transpose(), Skew(v_B);
    Eigen::Matrix<double, 6, 6>& T = state->twist_covariance;
    T.topLeftCorner<3, 3>().noalias() = A * P.block<6, 6>(3, 3) * A.transpose();
    T.topRightCorner<3, 3>().noalias() = -A * P.block<6, 3>(3, 12);
    T.bottomLeftCorner<3, 3>() = T.topRightCorner<3, 3>().transpose();
    T.bottomRightCorner<3, 3>() =
        P.block<3, 3>(12, 12) +
        (gyro_noise_ * gyro_noise_ / dt_default_) * Eigen::Matrix3d::Identity();
  }
  static constexpr int kPast = 400;  // estimates remembered for delayed measurements (1 s)
  struct Past {
    double time{0.0};
    Eigen::Vector3d v_IB_I{Eigen::Vector3d::Zero()};
    Eigen::Matrix3d R_IB{Eigen::Matrix3d::Identity()};
  };

  // Whether leg i, loaded and not yet in contact, has had its contact point at rest along the
  // terrain normal for contact_settle_time (always true with contact_speed_max off). Jl: the
  // leg's contact Jacobian in I, its columns the leg's joints.
  bool Settled(int i, const SensorFrame& sensors, const ContactFrame& cf,
               const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxLegJoints>& Jl) {
    if (contact_speed_max_ <= 0.0) return true;
    const RobotLeg& leg = model_->legs()[i];
    Eigen::Vector3d v_IWi_I =
        ekf_.v_IB_I() +
        (ekf_.R_IB() * (sensors.imu.w_IB_B - ekf_.gyro_bias())).cross(cf.p_IWi_I - ekf_.p_IB_I());
    for (size_t k = 0; k < leg.joints.size(); ++k) {
      v_IWi_I += Jl.col(static_cast<Eigen::Index>(k)) * sensors.qd[leg.joints[k]];
    }
    if (std::abs(terrain_.n_I.dot(v_IWi_I)) >= contact_speed_max_) {
      settled_since_[i] = -1.0;
      return false;
    }
    if (settled_since_[i] < 0.0) settled_since_[i] = sensors.time;
    return sensors.time - settled_since_[i] >= contact_settle_time_;
  }

  static LegPhase PhaseOf(const MotionPlan& plan, int leg) {
    return plan.legs.empty() ? LegPhase::kStance : plan.legs[leg].phase;
  }

  void Initialize(const SensorFrame& sensors) {
    // Orientation from the IMU; height from the kinematics, contacts on the initial terrain.
    Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
    X_IB.linear() = sensors.imu.q_IB.normalized().toRotationMatrix();
    model_->UpdateKinematics(X_IB, sensors.q, &data_);
    const int legs = model_->num_legs();
    auto contacts = [&](const TerrainPlane& terrain) {
      for (int i = 0; i < legs; ++i) {
        p_IWi_I_[i] = skate_
                          ->ComputeContact(model_->FramePose(data_, model_->legs()[i].foot_frame),
                                           X_IB.linear(), terrain, LegPhase::kStance)
                          .p_IWi_I;
        initial_contacts_.col(i) = p_IWi_I_[i];
      }
    };
    contacts(terrain_);
    // Set down on a slope (every leg on the ground, their plane tilted more than 2°): the
    // terrain starts as that plane, at the configured height below the base, and the contacts
    // are found along its normal. Nearer level the configured flat terrain stands: sensor noise
    // tilts a fit through four feet by a fraction of a degree.
    TerrainPlane slope;
    const bool on_slope = legs >= 3 &&
                          FitPlane(initial_contacts_, Eigen::Vector3d::UnitZ(), &slope) &&
                          slope.n_I.z() < std::cos(2.0 * M_PI / 180.0);
    Eigen::Vector3d p_IB_I;
    if (on_slope) {
      contacts(slope);
      FitPlane(initial_contacts_, Eigen::Vector3d::UnitZ(), &slope);
      // The base above the plane's point at (0, 0): that point at initial_terrain_height.
      const double base_z = initial_terrain_.offset - slope.offset / slope.n_I.z();
      p_IB_I = Eigen::Vector3d(0.0, 0.0, base_z);
      slope.offset += slope.n_I.z() * base_z;
      terrain_ = slope;
    } else {
      double lowest = 0.0;
      for (int i = 0; i < legs; ++i) lowest = std::min(lowest, p_IWi_I_[i].z());
      p_IB_I = Eigen::Vector3d(0.0, 0.0, initial_terrain_.offset - lowest);
    }
    for (int i = 0; i < legs; ++i) p_IWi_I_[i] += p_IB_I;
    ekf_.Reset(p_IB_I, sensors.imu.q_IB, p_IWi_I_);
    // The estimate starts at the AHRS attitude: from now on only its change is measured.
    R_imu_offset_ = ekf_.R_IB() * sensors.imu.q_IB.normalized().toRotationMatrix().transpose();
    last_time_ = sensors.time;
    last_terrain_sample_ = sensors.time;
    initialized_ = true;
  }

  // Each rolling wheel with an encoder: r (ω_rel + ω_F·a) is the wheel centre's velocity along
  // its rolling direction t = a × n; less the centre's motion relative to the torso, it
  // measures tᵀ v_IB.
  void UpdateWheelSpeeds(const SensorFrame& sensors, double dt) {
    const WheelEncoderReadings& enc = sensors.wheel_encoders;
    const bool usable = use_wheel_encoders_ && have_wheel_ && enc.present != 0;
    if (!usable || !have_angles_ || !(dt > 0.0)) {
      previous_angles_ = enc.angle;
      have_angles_ = usable;
      return;
    }
    const RobotModel& model = *model_;
    const Eigen::Matrix3d& R_IB = ekf_.R_IB();
    const Eigen::Vector3d w_I = R_IB * (sensors.imu.w_IB_B - ekf_.gyro_bias());
    for (int i = 0; i < model.num_legs(); ++i) {
      const double omega_rel = (enc.angle[i] - previous_angles_[i]) / dt;
      // Only a wheel that carries load and glides (not a push's claw, not a swing).
      const EncoderWheel& wheel = encoder_wheel_[i];
      if (!wheel.present || !enc.Has(i) || !contact_now_[i] || glide_I_[i].isZero()) continue;
      const RobotLeg& leg = model.legs()[i];
      const Eigen::Vector3d a_I = X_IF_[i].linear() * wheel.a_F;
      const Eigen::Vector3d p_IC_I = X_IF_[i] * wheel.p_FC_F;
      Eigen::Vector3d t_I = a_I.cross(terrain_.n_I);
      if (t_I.norm() < 0.5) continue;  // axle far from the ground plane: not rolling on it
      t_I.normalize();
      // The foot's angular velocity: the torso's plus the leg joints'.
      Eigen::Vector3d w_F_I = w_I;
      model.LegJacobian(data_, i, p_IC_I, &J_leg_I_);
      Eigen::Vector3d v_rel_I = Eigen::Vector3d::Zero();
      for (size_t k = 0; k < leg.joints.size(); ++k) {
        const int j = leg.joints[k];
        w_F_I += data_.axis_I[j] * sensors.qd[j];
        v_rel_I += J_leg_I_.col(static_cast<Eigen::Index>(k)) * sensors.qd[j];
      }
      v_rel_I += w_I.cross(p_IC_I - ekf_.p_IB_I());
      const double rolling = wheel.radius * (omega_rel + w_F_I.dot(a_I));
      const double z = rolling - t_I.dot(v_rel_I);
      // Gate: a wheel that slides or lifts does not measure the torso's velocity.
      const double predicted = t_I.dot(ekf_.v_IB_I());
      const double s2 = wheel_speed_noise_ * wheel_speed_noise_ +
                        t_I.dot(ekf_.covariance().block<3, 3>(3, 3) * t_I);
      if ((z - predicted) * (z - predicted) / s2 > wheel_gate_) {
        ++wheel_rejections_;
        continue;
      }
      ekf_.UpdateVelocityAlong(t_I, z, wheel_speed_noise_);
      ++wheel_updates_;
    }
    previous_angles_ = enc.angle;
  }

  // The newest external velocity sample, against the estimate at its own time.
  void UpdateOdometry(const SensorFrame& sensors) {
    const OdometryInput& odo = sensors.odometry;
    if (!use_odometry_ || odo.sequence == 0 || odo.sequence == odometry_sequence_) return;
    odometry_sequence_ = odo.sequence;
    if (!odo.v_IB_B.allFinite() || !odo.cov_B.allFinite()) return;
    // The newest remembered estimate at or before the sample's time.
    const Past* then = nullptr;
    for (int k = 0; k < history_size_; ++k) {
      const Past& p = past_[(history_head_ - 1 - k + kPast) % kPast];
      if (p.time <= odo.time + 1e-9) {
        then = &p;
        break;
      }
    }
    if (then == nullptr) return;  // older than the remembered second: dropped
    ekf_.UpdateDelayedBodyVelocity(odo.v_IB_B, odo.cov_B, then->v_IB_I, then->R_IB);
    ++odometry_updates_;
  }

  void Remember(double time) {
    Past& p = past_[history_head_];
    p.time = time;
    p.v_IB_I = ekf_.v_IB_I();
    p.R_IB = ekf_.R_IB();
    history_head_ = (history_head_ + 1) % kPast;
    history_size_ = std::min(history_size_ + 1, kPast);
  }

  void RememberContact(const Eigen::Vector3d& p) {
    history_.col(history_next_) = p;
    history_next_ = (history_next_ + 1) % kHistory;
    history_count_ = std::min(history_count_ + 1, kHistory);
  }

  const RobotModel* model_{nullptr};
  const SkateModel* skate_{nullptr};
  LegOdometryEkf ekf_;
  RobotData data_;
  // A wheel centre's Jacobian, its leg's columns (UpdateWheelSpeeds).
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxLegJoints> J_leg_I_;
  Eigen::VectorXd Q_;
  double gravity_{9.81};
  double attitude_noise_{0.01};
  double contact_on_{40.0}, contact_off_{20.0}, claw_force_{15.0};
  double contact_speed_max_{0.0}, contact_settle_time_{0.0};  // m/s (0: off), s
  std::array<double, kMaxLegs> settled_since_{};              // s; -1: moving
  bool claw_geometry_{false}, claw_force_needed_{true};
  double claw_contact_height_{0.0002}, claw_release_height_{0.0006};
  double yaw_noise_{0.0};
  Eigen::Matrix3d R_imu_offset_{Eigen::Matrix3d::Identity()};
  bool claw_down_[kMaxLegs] = {};
  bool claw_changed_[kMaxLegs] = {};
  double dt_default_{0.0025};
  double gyro_noise_{0.005};  // rad/s/√Hz, the EKF's own (EkfNoise::gyro)
  bool on_skates_{true};
  TerrainPlane initial_terrain_, terrain_;
  bool initialized_{false};
  double last_time_{0.0}, last_terrain_sample_{0.0};
  bool contact_[kMaxLegs] = {};
  bool contact_now_[kMaxLegs] = {};
  LegPhase phase_[kMaxLegs] = {};
  Eigen::Vector3d p_BWi_B_[kMaxLegs];
  Eigen::Vector3d p_IWi_I_[kMaxLegs];
  Eigen::Vector3d glide_I_[kMaxLegs];
  Eigen::Vector3d force_I_[kMaxLegs];
  Eigen::Matrix3Xd history_;
  Eigen::Matrix3Xd initial_contacts_;  // 3 x legs, Initialize's contact points
  WheelLockTracker locks_;
  int history_count_{0}, history_next_{0};
  Eigen::Isometry3d X_IF_[kMaxLegs];
  // Wheel encoders.
  bool have_wheel_{false}, use_wheel_encoders_{true}, have_angles_{false};
  // Per leg, the wheel carrying its encoder: centre and axle in F, rolling radius (m).
  struct EncoderWheel {
    bool present{false};
    Eigen::Vector3d p_FC_F{Eigen::Vector3d::Zero()};
    Eigen::Vector3d a_F{Eigen::Vector3d::UnitY()};
    double radius{0.0};
  };
  EncoderWheel encoder_wheel_[kMaxLegs];
  double wheel_radius_{0.0}, wheel_speed_noise_{0.03}, wheel_gate_{16.0};
  std::array<double, kMaxLegs> previous_angles_{};
  std::int64_t wheel_updates_{0}, wheel_rejections_{0};
  // External odometry.
  bool use_odometry_{true};
  std::uint64_t odometry_sequence_{0};
  std::int64_t odometry_updates_{0};
  std::array<Past, kPast> past_;
  int history_size_{0}, history_head_{0};
};

}  // namespace skate::plugins::ekf

SKATE_PLUGIN_LIBRARY("skate_ekf",
                     SKATE_PLUGIN_CLASS(skate::plugins::ekf::EkfEstimator, "skate::EkfEstimator"))
