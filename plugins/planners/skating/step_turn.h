#pragma once
// The stepping turn of the skating planner (paper Sec. VI: large curvatures by stepping the
// skates around). A skate's yaw is the torso's (3-DOF legs), so a skate cannot be turned on its
// own. One turn cycle:
//   [rotate] every skate down: the torso yaws by up to `max_angle`; each skate pivots on its
//            contact point, so in the torso frame the skates turn about the torso by -Δψ
//            (the legs move them along their glide directions; the wheels roll, lateral
//            friction holds them);
//   then for each leg in turn (LF, RH, RF, LH): [shift] the torso moves over the support
//            triangle of the other three (feet move in the torso frame: along x they roll,
//            along y the torso moves sideways), [step] the leg lifts and is set down at its
//            nominal place (still shifted);
//   [centre] the torso back over the middle.
// With a lead (0 < `lead` ≤ 1), a turn that goes on sets each skate down ahead of its nominal
// place, turned by +lead·angle about B (against the coming rotation), and the next rotation
// swings it through its nominal place to -(1 - lead)·angle: a cycle then turns `angle` with
// every skate at most max(lead, 1 - lead)·angle from nominal, so a turn takes fewer cycles for
// the same reach (lead 0.5: twice the angle). The first rotation of a turn starts from the
// nominal stance, so it turns (1 - lead)·angle; when the turn is no longer asked for, the
// skates step back to their nominal places (a pass of shifts and steps with no rotation)
// before the turn ends. Without a lead every cycle ends at the nominal stance.
// All quantities are in the torso's yaw frame: positions of the skate contacts relative to B
// (p_BWi, ≈ C on flat ground), the shift δ of the torso over its skates, the yaw offset Δψ.
// Real-time safe: fixed-size state, no allocation.

#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "skate/math/quintic_spline.h"

namespace skate::plugins::skating {

struct StepTurnTiming {
  double max_angle{0.25};      // rad, yaw per cycle
  double rotate{0.8};          // s, shortest rotation (slower when the commanded rate asks)
  double shift{0.5};           // s
  double step{0.45};           // s
  double height{0.06};         // m, skate lift in a step
  double shift_fraction{0.5};  // of the way to the centroid of the support triangle
  double lead{0.0};            // of max_angle: a step's lead against the rotation to come
};

class StepTurn {
 public:
  enum class Segment { kIdle, kRotate, kShift, kStep, kCentre };

  // step_order: the legs in the order they step turning left (counter-clockwise);
  // mirrored_order: turning right, the same order mirrored left for right (the turn is then
  // the left turn's mirror image); nullptr: the same order both ways.
  void Configure(const StepTurnTiming& timing, const Eigen::Vector3d* nominal_p_BWi,
                 const int step_order[4], const int* mirrored_order = nullptr) {
    timing_ = timing;
    for (int i = 0; i < 4; ++i) {
      nominal_[i] = nominal_p_BWi[i];
      orders_[0][i] = step_order[i];
      orders_[1][i] = mirrored_order != nullptr ? mirrored_order[i] : step_order[i];
    }
  }

  void Reset() {
    segment_ = Segment::kIdle;
    psi_ = 0.0;
    phi_ = 0.0;
    delta_.setZero();
    delta_v_.setZero();
  }
  bool active() const { return segment_ != Segment::kIdle; }
  Segment segment() const { return segment_; }
  // The leg being stepped, or -1.
  int stepping_leg() const { return segment_ == Segment::kStep ? StepLeg() : -1; }
  double progress() const { return std::clamp(ts_ / duration_, 0.0, 1.0); }

  // Starts a turn at time t turning at `yaw_rate` (rad/s, sign = direction).
  void Start(double t, double yaw_rate) {
    phi_ = 0.0;
    for (int i = 0; i < 4; ++i) feet_[i] = nominal_[i];
    BeginRotation(t, yaw_rate);
  }

  // Advances to time t; `requested_rate` (rad/s): the turn asked for now, 0 when none (with a
  // lead it decides whether the skates step ahead for another cycle or back to nominal).
  // Returns the yaw increment of this tick (rad) so the planner's heading follows the
  // rotation, and sets the yaw rate.
  double Advance(double t, double requested_rate, double* yaw_rate) {
    *yaw_rate = 0.0;
    if (segment_ == Segment::kIdle) return 0.0;
    ts_ = t - start_;
    double dpsi = 0.0;
    if (segment_ == Segment::kRotate) {
      const SplinePoint r = rotation_.Evaluate(ts_);
      dpsi = r.x - psi_;
      psi_ = r.x;
      *yaw_rate = r.v;
      const Eigen::Matrix2d R = Eigen::Rotation2Dd(phi_ - psi_).toRotationMatrix();
      for (int i = 0; i < 4; ++i) feet_[i].head<2>() = R * nominal_[i].head<2>();
    }
    if (segment_ == Segment::kShift || segment_ == Segment::kCentre) {
      const SplinePoint sx = shift_.Evaluate(ts_), sy = shift_y_.Evaluate(ts_);
      delta_ = Eigen::Vector2d(sx.x, sy.x);
      delta_v_ = Eigen::Vector2d(sx.v, sy.v);
    } else {
      delta_v_.setZero();  // held between shifts
    }
    if (ts_ < duration_) return dpsi;

    // The segment ended: the next one.
    switch (segment_) {
      case Segment::kRotate: {
        phi_ -= psi_;
        psi_ = 0.0;
        // Going on in the same direction: step ahead for the next cycle; else to nominal.
        const bool go_on = timing_.lead > 0.0 && requested_rate * direction_ > 0.0;
        BeginPass(t, go_on ? direction_ * timing_.lead * timing_.max_angle : 0.0);
        break;
      }
      case Segment::kShift: {
        const int leg = StepLeg();
        step_from_ = feet_[leg];
        Begin(Segment::kStep, t, timing_.step);
        break;
      }
      case Segment::kStep:
        feet_[StepLeg()] = target_[StepLeg()];
        if (++step_index_ < 4) {
          BeginShift(t);
        } else {
          shift_ = QuinticSegment({delta_.x(), 0.0, 0.0}, {0.0, 0.0, 0.0}, timing_.shift);
          shift_y_ = QuinticSegment({delta_.y(), 0.0, 0.0}, {0.0, 0.0, 0.0}, timing_.shift);
          Begin(Segment::kCentre, t, timing_.shift);
        }
        break;
      case Segment::kCentre:
        delta_.setZero();
        delta_v_.setZero();
        phi_ = target_phi_;
        if (phi_ == 0.0) {
          segment_ = Segment::kIdle;
        } else if (requested_rate * direction_ > 0.0) {
          BeginRotation(t, requested_rate);  // the skates ahead: the next cycle
        } else {
          BeginPass(t, 0.0);  // no longer asked to turn: back to nominal, no rotation
        }
        break;
      case Segment::kIdle:
        break;
    }
    return dpsi;
  }

  // The torso's shift over its skates (torso yaw frame, m and m/s).
  const Eigen::Vector2d& delta() const { return delta_; }
  const Eigen::Vector2d& delta_velocity() const { return delta_v_; }

  // Where leg i's skate contact should be relative to B (torso yaw frame), and its velocity;
  // z is relative to the nominal height (the lift of a step).
  void Foot(int i, double yaw_rate, Eigen::Vector3d* p, Eigen::Vector3d* v) const {
    *p = feet_[i];
    *v = Eigen::Vector3d::Zero();
    if (segment_ == Segment::kRotate) {
      // d/dt (R(-ψ) p) = -ψ̇ ẑ × p.
      v->x() = yaw_rate * p->y();
      v->y() = -yaw_rate * p->x();
    }
    if (stepping_leg() == i) {
      const double T = timing_.step, half = 0.5 * T;
      const QuinticSegment3 xy(step_from_, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                               target_[i], Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), T);
      Eigen::Vector3d a;
      xy.Evaluate(ts_, p, v, &a);
      const SplinePoint z =
          ts_ < half
              ? QuinticSegment({0.0, 0.0, 0.0}, {timing_.height, 0.0, 0.0}, half).Evaluate(ts_)
              : QuinticSegment({timing_.height, 0.0, 0.0}, {0.0, 0.0, 0.0}, half)
                    .Evaluate(ts_ - half);
      p->z() = nominal_[i].z() + z.x;
      v->z() = z.v;
    }
    // The torso is δ over its skates: the skates are -δ in B.
    p->head<2>() -= delta_;
    v->head<2>() -= delta_v_;
  }

 private:
  void Begin(Segment s, double t, double duration) {
    segment_ = s;
    start_ = t;
    ts_ = 0.0;
    duration_ = duration;
  }

  // A rotation from the skates' yaw offset now (phi_) to -(1 - lead)·max_angle (to -max_angle
  // without a lead), at the rate asked for, no faster than `rotate` allows.
  void BeginRotation(double t, double yaw_rate) {
    direction_ = yaw_rate < 0.0 ? -1.0 : 1.0;
    side_ = direction_ < 0.0 ? 1 : 0;
    const double end = -direction_ * (1.0 - timing_.lead) * timing_.max_angle;
    const double angle = phi_ - end;
    const double duration =
        std::max(timing_.rotate, std::abs(angle) / std::max(std::abs(yaw_rate), 1e-3));
    rotation_ = QuinticSegment({0.0, 0.0, 0.0}, {angle, 0.0, 0.0}, duration);
    shift_ = QuinticSegment({0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, 1.0);
    shift_y_ = shift_;
    delta_.setZero();
    Begin(Segment::kRotate, t, duration);
  }

  // The leg the pass steps now (this turn's order).
  int StepLeg() const { return orders_[side_][step_index_]; }

  // A pass of four shifts and steps setting the skates down at their nominal places turned by
  // phi about B.
  void BeginPass(double t, double phi) {
    SetStepTargets(phi);
    step_index_ = 0;
    BeginShift(t);
  }

  // Where the coming steps set the skates down: their nominal places turned by phi about B.
  void SetStepTargets(double phi) {
    target_phi_ = phi;
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(phi).toRotationMatrix();
    for (int i = 0; i < 4; ++i) {
      target_[i] = nominal_[i];
      target_[i].head<2>() = R * nominal_[i].head<2>();
    }
  }

  // Over the support triangle of the legs other than the next to step.
  void BeginShift(double t) {
    const int leg = StepLeg();
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero(), all = Eigen::Vector2d::Zero();
    for (int i = 0; i < 4; ++i) {
      all += feet_[i].head<2>() / 4.0;
      if (i != leg) centroid += feet_[i].head<2>() / 3.0;
    }
    const Eigen::Vector2d target = timing_.shift_fraction * (centroid - all) + all;
    shift_ = QuinticSegment({delta_.x(), 0.0, 0.0}, {target.x(), 0.0, 0.0}, timing_.shift);
    shift_y_ = QuinticSegment({delta_.y(), 0.0, 0.0}, {target.y(), 0.0, 0.0}, timing_.shift);
    Begin(Segment::kShift, t, timing_.shift);
  }

  StepTurnTiming timing_;
  Eigen::Vector3d nominal_[4];
  Eigen::Vector3d target_[4];  // where the steps of this pass set the skates down
  Eigen::Vector3d feet_[4];
  Eigen::Vector3d step_from_{Eigen::Vector3d::Zero()};
  int orders_[2][4] = {{0, 3, 1, 2}, {0, 3, 1, 2}};  // turning left, right
  int side_{0};                                      // this turn's: 0 left, 1 right
  Segment segment_{Segment::kIdle};
  int step_index_{0};
  double start_{0.0}, ts_{0.0}, duration_{1.0};
  double psi_{0.0};         // rad, the rotation's progress in this cycle
  double phi_{0.0};         // rad, the skates' yaw offset about B when the rotation began
  double target_phi_{0.0};  // rad, the skates' offset once this pass's steps are done
  double direction_{1.0};   // the turn's sign
  QuinticSegment rotation_, shift_, shift_y_;
  Eigen::Vector2d delta_{Eigen::Vector2d::Zero()}, delta_v_{Eigen::Vector2d::Zero()};
};

}  // namespace skate::plugins::skating
