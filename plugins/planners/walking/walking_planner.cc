// skate::WalkingPlanner — walking on point feet with the same VMC and contact-force QP (friction
// pyramid), for the paper's comparison (Table I): a static walk (one leg at a time, the torso
// first shifted into the support triangle of the other three) and a trot (diagonal pairs).
// Footholds come from the commanded velocity; swing legs follow quintic splines; the torso
// keeps a constant height above the terrain and its heading.

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "skate/config/parameter_reader.h"
#include "skate/math/quintic_spline.h"
#include "skate/model/robot_model.h"
#include "skate/plugin/motion_planner.h"
#include "skate/plugin/plugin_abi.h"
#include "skate/plugin/skate_model.h"
#include "skate/plugin/wheel_lock_tracker.h"
#include "skate/robot_setup.h"

namespace skate::plugins::walking {

class WalkingPlanner final : public MotionPlanner {
 public:
  void Configure(const PluginContext& context) override {
    const RobotModel& model = *context.model;
    const ParameterReader& p = *context.params;
    if (model.num_legs() != 4) {
      throw ConfigError(p.file(), p.line(), p.owner(), "the walking gaits need four legs");
    }
    model_ = &model;
    skate_ = context.skate;
    data_ = model.MakeData();
    dt_ = context.control_period;
    trot_ = p.GetChoice("gait", "trot", {"trot", "static_walk"}) == "trot";
    swing_ = p.GetDouble("swing_duration", trot_ ? 0.25 : 0.45, 0.05, 5.0, "s");
    stance_ = p.GetDouble("double_support_duration", trot_ ? 0.04 : 0.45, 0.0, 5.0, "s");
    swing_height_ = p.GetDouble("swing_height", trot_ ? 0.08 : 0.07, 0.0, 0.3, "m");
    max_step_ = p.GetDouble("max_step", 0.25, 0.0, 0.6, "m");
    // A static walk's torso moves in shifts and stops: its measured velocity says nothing about
    // the gait's mean speed, so no Raibert feedback by default there.
    feedback_ = p.GetDouble("velocity_feedback", trot_ ? 0.2 : 0.0, 0.0, 1.0, "s");
    max_accel_ = p.GetDouble("max_acceleration", 0.5, 0.01, 10.0, "m/s²");
    max_speed_ = p.GetDouble("max_speed", 0.6, 0.0, 3.0, "m/s");
    margin_ = p.GetDouble("support_margin", 0.03, 0.0, 0.2, "m");
    // Walking on a reconfigurable skate: every leg's wheel locks engaged, so each skate stands
    // like a foot (refused on a skate without a lock).
    wheel_lock_ = ReadLockWheels(p, *skate_, model.num_legs());
    const std::vector<Eigen::Vector3d> nominal = NominalContactPoints(model, *skate_);
    double lowest = 0.0;
    for (int i = 0; i < 4; ++i) {
      nominal_p_BWi_[i] = nominal[i];
      lowest = std::min(lowest, nominal_p_BWi_[i].z());
    }
    height_ = p.GetDouble("height", -lowest, 0.05, 3.0, "m");
    // Where the COM sits relative to the torso at the nominal stance (B = I here): the static
    // walk keeps the COM, not the torso origin, inside the support triangle.
    RobotData data = model.MakeData();
    model.UpdateKinematics(Eigen::Isometry3d::Identity(), model.NominalJointPositions(), &data);
    com_offset_ = model.CenterOfMass(data);
    // Static-walk order: LH, LF, RH, RF (each hind leg before the front leg of its side).
    for (int i = 0; i < 4; ++i) {
      const bool front = nominal_p_BWi_[i].x() > 0, left = nominal_p_BWi_[i].y() > 0;
      const int slot = front ? (left ? 1 : 3) : (left ? 0 : 2);
      walk_order_[slot] = i;
      // Trot pairs: LF+RH swing together, then RF+LH.
      trot_pair_[i] = (front == left) ? 0 : 1;
    }
  }

  void Activate() override { initialized_ = false; }

  UpdateStatus Update(const RobotState& state, const OperatorCommand& command,
                      MotionPlan* plan) noexcept override {
    const Eigen::Matrix3d R_CI = state.R_IC.transpose();
    const Eigen::Vector3d& n_I = state.terrain.n_I;
    const double t = state.time;
    if (!initialized_) Initialize(state);

    const bool walking = command.mode != SkateMode::kStand;
    const double v_target = walking ? std::clamp(command.v_forward, -max_speed_, max_speed_) : 0.0;
    v_cmd_ += std::clamp(v_target - v_cmd_, -max_accel_ * dt_, max_accel_ * dt_);
    heading_ += std::clamp(command.yaw_rate, -0.5, 0.5) * dt_ * (walking ? 1.0 : 0.0);
    const Eigen::Vector3d h_I = Heading(n_I);
    const Eigen::Vector3d l_I = n_I.cross(h_I);

    // The gait clock runs while walking and finishes the current segment when told to stop.
    if (walking && gait_start_ < 0) {
      gait_start_ = t;
      segment_ = -1;
    }
    const double segment_duration = swing_ + stance_;
    if (gait_start_ >= 0) {
      const int segment = static_cast<int>((t - gait_start_) / segment_duration);
      if (segment != segment_) {
        if (!walking && segment_ >= 0) {
          gait_start_ = -1;  // stop between segments, all feet down
          for (int i = 0; i < 4; ++i) {
            if (swinging_[i]) foot_I_[i] = target_I_[i];
            swinging_[i] = false;
          }
        } else {
          if (!trot_) MeasureFeet(state);
          BeginSegment(segment, t, state.v_IB_I, h_I, l_I);
          segment_ = segment;
        }
      }
    }
    const double ts = t - segment_start_;

    // Torso reference.
    Eigen::Vector3d p_ref_I, v_ref_I, a_ref_I;
    if (trot_) {
      torso_I_ += h_I * v_cmd_ * dt_;
      // Stay on the path line through the feet's centre, laterally.
      p_ref_I = torso_I_;
      v_ref_I = h_I * v_cmd_;
      a_ref_I.setZero();
    } else {
      // The path the gait follows on average; the torso sways about it, shift by shift.
      path_I_ += h_I * v_cmd_ * dt_;
      torso_shift_.Evaluate(ts, &p_ref_I, &v_ref_I, &a_ref_I);
      torso_I_ = p_ref_I;
    }
    p_ref_I += (height_ - state.terrain.Height(p_ref_I)) * n_I;
    v_ref_I -= v_ref_I.dot(n_I) * n_I;
    plan->step = state.step;
    plan->p_IB_C = R_CI * p_ref_I;
    plan->v_IB_C = R_CI * v_ref_I;
    plan->a_IB_C = R_CI * a_ref_I;
    Eigen::Matrix3d R_IBd;
    R_IBd.col(0) = h_I;
    R_IBd.col(1) = l_I;
    R_IBd.col(2) = n_I;
    plan->q_CB = Eigen::Quaterniond(R_CI * R_IBd);
    plan->w_IB_C.setZero();
    plan->wheel_lock = wheel_lock_;

    // Legs: stance legs where their feet are, swing legs along their quintics.
    for (int i = 0; i < 4; ++i) {
      LegReference& leg = plan->legs[i];
      Eigen::Vector3d p_foot = foot_I_[i], v_foot = Eigen::Vector3d::Zero();
      // A static walk's swing follows the torso shift; a trot's starts at once.
      const double local = ts - (trot_ ? 0.0 : stance_);
      if (swinging_[i] && local >= 0.0 && local < swing_) {
        leg.phase = LegPhase::kSwing;
        leg.phase_progress = local / swing_;
        Eigen::Vector3d a;
        swing_xy_[i].Evaluate(local, &p_foot, &v_foot, &a);
        const double half = 0.5 * swing_;
        const SplinePoint z = local < half ? lift_.Evaluate(local) : lower_.Evaluate(local - half);
        p_foot += z.x * n_I;
        v_foot += z.v * n_I;
      } else {
        if (swinging_[i] && local >= swing_) {  // touch-down
          swinging_[i] = false;
          foot_I_[i] = target_I_[i];
          p_foot = foot_I_[i];
        }
        leg.phase = LegPhase::kStance;
        leg.phase_progress = 0.0;
      }
      leg.p_BWi_C = R_CI * (p_foot - state.p_IB_I);
      leg.v_BWi_C = R_CI * (v_foot - state.v_IB_I);
    }
    return UpdateStatus::Ok();
  }

 private:
  Eigen::Vector3d Heading(const Eigen::Vector3d& n_I) const {
    const Eigen::Vector3d h(std::cos(heading_), std::sin(heading_), 0.0);
    return (h - h.dot(n_I) * n_I).normalized();
  }

  void Initialize(const RobotState& state) {
    const Eigen::Matrix3d R_IB = state.q_IB.toRotationMatrix();
    heading_ = std::atan2(R_IB(1, 0), R_IB(0, 0));
    Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
    X_IB.linear() = R_IB;
    X_IB.translation() = state.p_IB_I;
    model_->UpdateKinematics(X_IB, state.q, &data_);
    for (int i = 0; i < 4; ++i) {
      const Eigen::Isometry3d X_IF = model_->FramePose(data_, model_->legs()[i].foot_frame);
      foot_I_[i] = skate_->ComputeContact(X_IF, R_IB, state.terrain, LegPhase::kStance).p_IWi_I;
      target_I_[i] = foot_I_[i];
      swinging_[i] = false;
    }
    torso_I_ = state.p_IB_I;
    path_I_ = state.p_IB_I;
    torso_shift_ = QuinticSegment3(torso_I_, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                   torso_I_, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1.0);
    v_cmd_ = 0.0;
    gait_start_ = -1.0;
    segment_ = -1;
    segment_start_ = state.time;
    initialized_ = true;
  }

  // The support triangle of a static walk is where the feet are, not where they were meant to
  // land: at a segment's start every foot is down (the last swing just ended), so the planned
  // footholds are replaced by the measured contact points (from the estimate and kinematics).
  void MeasureFeet(const RobotState& state) {
    Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
    X_IB.linear() = state.q_IB.toRotationMatrix();
    X_IB.translation() = state.p_IB_I;
    model_->UpdateKinematics(X_IB, state.q, &data_);
    for (int i = 0; i < 4; ++i) {
      const Eigen::Isometry3d X_IF = model_->FramePose(data_, model_->legs()[i].foot_frame);
      const Eigen::Vector3d p =
          skate_->ComputeContact(X_IF, X_IB.linear(), state.terrain, LegPhase::kStance).p_IWi_I;
      foot_I_[i] = target_I_[i] = p;
      swinging_[i] = false;
    }
  }

  // Where a foot lands: under its hip at the middle of the next stance, plus a velocity
  // correction (Raibert), at most max_step from where it lifted off.
  Eigen::Vector3d Foothold(int leg, const Eigen::Vector3d& torso_at_touchdown,
                           const Eigen::Vector3d& h_I, const Eigen::Vector3d& l_I,
                           double stance_time, const Eigen::Vector3d& v_I) const {
    const double v_along = h_I.dot(v_I), v_lateral = l_I.dot(v_I);
    const Eigen::Vector3d& nominal = nominal_p_BWi_[leg];
    Eigen::Vector3d p = torso_at_touchdown + nominal.x() * h_I + nominal.y() * l_I;
    p += h_I * (0.5 * v_cmd_ * stance_time + feedback_ * (v_along - v_cmd_));
    p += l_I * (feedback_ * v_lateral);
    Eigen::Vector3d step = p - foot_I_[leg];
    step -= step.dot(h_I.cross(l_I)) * h_I.cross(l_I);  // on the ground plane
    if (step.norm() > max_step_) step *= max_step_ / step.norm();
    return foot_I_[leg] + step;
  }

  void BeginSegment(int segment, double t, const Eigen::Vector3d& v_along,
                    const Eigen::Vector3d& h_I, const Eigen::Vector3d& l_I) {
    segment_start_ = t;
    const double segment_duration = swing_ + stance_;
    // A swing that ends with its segment touches down here.
    for (int i = 0; i < 4; ++i) {
      if (swinging_[i]) foot_I_[i] = target_I_[i];
      swinging_[i] = false;
    }
    if (trot_) {
      const int pair = segment % 2;
      const Eigen::Vector3d torso_td = torso_I_ + h_I * v_cmd_ * swing_;
      for (int i = 0; i < 4; ++i) {
        if (trot_pair_[i] != pair) continue;
        StartSwing(i, Foothold(i, torso_td, h_I, l_I, segment_duration, v_along));
      }
      return;
    }
    // Static walk: each segment first shifts the torso into the triangle of the three legs
    // that stay down, then (after the shift) swings the fourth. The segment's first part is
    // the shift (stance_), the second the swing.
    const int leg = walk_order_[segment % 4];
    // The torso goes as far as the commanded speed takes it, kept inside the triangle of the
    // three legs that stay down, inset by the margin: the least motion that keeps the COM
    // (≈ torso) statically supported.
    Eigen::Vector2d tri[3];
    int k = 0;
    for (int i = 0; i < 4; ++i) {
      if (i != leg) tri[k++] = Eigen::Vector2d(h_I.dot(foot_I_[i]), l_I.dot(foot_I_[i]));
    }
    // The COM (torso plus its nominal offset in the heading frame) is what must stay inside.
    const Eigen::Vector3d com_offset_I = com_offset_.x() * h_I + com_offset_.y() * l_I;
    // The COM aims at the path where it will be halfway through the segment.
    const Eigen::Vector3d wish = path_I_ + com_offset_I + h_I * (0.5 * v_cmd_ * segment_duration);
    const Eigen::Vector2d q =
        ClosestInInsetTriangle(tri, Eigen::Vector2d(h_I.dot(wish), l_I.dot(wish)), margin_);
    const Eigen::Vector3d n_I = h_I.cross(l_I);
    const Eigen::Vector3d centroid =
        q.x() * h_I + q.y() * l_I + n_I.dot(torso_I_) * n_I - com_offset_I;
    // The shift: a quintic from rest to rest over the segment's first part (the swing waits for
    // it, so the COM is inside the triangle before the foot lifts). Without it the torso stayed
    // where it started while the feet walked away from it: the walk fell in its second cycle.
    torso_shift_ =
        QuinticSegment3(torso_I_, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), centroid,
                        Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), std::max(stance_, dt_));
    // The foot lands (at the segment's end) under its hip as seen from the path at the middle
    // of its next stance (three segments and a shift long), so the feet stay centred on the
    // path and the triangles follow it.
    const double to_mid_stance = segment_duration + 0.5 * (3.0 * segment_duration + stance_);
    StartSwing(leg, Foothold(leg, path_I_, h_I, l_I, 2.0 * to_mid_stance, v_along));
  }

  // The point of triangle `t`, inset by `margin` (its incircle shrunk), closest to `p`.
  static Eigen::Vector2d ClosestInInsetTriangle(const Eigen::Vector2d* t, const Eigen::Vector2d& p,
                                                double margin) {
    const double a = (t[1] - t[2]).norm(), b = (t[2] - t[0]).norm(), c = (t[0] - t[1]).norm();
    const Eigen::Vector2d incenter = (a * t[0] + b * t[1] + c * t[2]) / (a + b + c);
    const Eigen::Vector2d e1 = t[1] - t[0], e2 = t[2] - t[0];
    const double area = 0.5 * std::abs(e1.x() * e2.y() - e1.y() * e2.x());
    const double r = 2.0 * area / (a + b + c);
    const double scale = r > margin ? (r - margin) / r : 0.0;
    Eigen::Vector2d v[3];
    for (int i = 0; i < 3; ++i) v[i] = incenter + scale * (t[i] - incenter);
    // Inside (same side of every edge as the incenter)?
    auto side = [](const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& x) {
      const Eigen::Vector2d d = a1 - a0, e = x - a0;
      return d.x() * e.y() - d.y() * e.x();
    };
    bool inside = true;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector2d& a0 = v[i];
      const Eigen::Vector2d& a1 = v[(i + 1) % 3];
      if (side(a0, a1, p) * side(a0, a1, incenter) < 0) inside = false;
    }
    if (inside) return p;
    Eigen::Vector2d best = incenter;
    double best_d = 1e300;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector2d& a0 = v[i];
      const Eigen::Vector2d d = v[(i + 1) % 3] - a0;
      const double s =
          d.squaredNorm() > 0 ? std::clamp((p - a0).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
      const Eigen::Vector2d x = a0 + s * d;
      if ((x - p).squaredNorm() < best_d) {
        best_d = (x - p).squaredNorm();
        best = x;
      }
    }
    return best;
  }

  void StartSwing(int leg, const Eigen::Vector3d& target) {
    target_I_[leg] = target;
    swinging_[leg] = true;
    swing_xy_[leg] =
        QuinticSegment3(foot_I_[leg], Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), target,
                        Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), swing_);
    lift_ = QuinticSegment({0, 0, 0}, {swing_height_, 0, 0}, 0.5 * swing_);
    lower_ = QuinticSegment({swing_height_, 0, 0}, {0, 0, 0}, 0.5 * swing_);
  }

 private:
  const RobotModel* model_{nullptr};
  const SkateModel* skate_{nullptr};
  RobotData data_;
  double dt_{0.0025};
  bool trot_{true};
  std::uint32_t wheel_lock_{0};  // bit i: leg i's wheels locked (lock_wheels)
  double swing_{0.3}, stance_{0.04}, swing_height_{0.08}, max_step_{0.25}, feedback_{0.1};
  double max_accel_{0.5}, max_speed_{0.6}, margin_{0.03}, height_{0.5};
  Eigen::Vector3d com_offset_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d nominal_p_BWi_[4];
  int walk_order_[4] = {2, 0, 3, 1};
  int trot_pair_[4] = {0, 1, 1, 0};
  bool initialized_{false};
  double heading_{0.0}, v_cmd_{0.0};
  double gait_start_{-1.0}, segment_start_{0.0};
  int segment_{-1};
  Eigen::Vector3d foot_I_[4], target_I_[4];
  bool swinging_[4] = {false, false, false, false};
  Eigen::Vector3d torso_I_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d path_I_{Eigen::Vector3d::Zero()};
  QuinticSegment3 torso_shift_;
  QuinticSegment3 swing_xy_[4];
  QuinticSegment lift_, lower_;
};

}  // namespace skate::plugins::walking

SKATE_PLUGIN_LIBRARY("skate_walking_planner",
                     SKATE_PLUGIN_CLASS(skate::plugins::walking::WalkingPlanner,
                                        "skate::WalkingPlanner"))
