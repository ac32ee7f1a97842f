#pragma once
// The skating planner's brake: a robot asked to stand while it still rolls stops through its
// contact forces, on the claws of the skates that push in its direction of travel (the hind
// toe claws skating forward, the front heel claws skating backward). One stop:
//   [preposition] both braking skates glide back in the torso frame B (against the travel) to
//                 where their claws meet the ground (the skate pitches onto them), speeding up
//                 to the ground's speed in B, never beyond: a claw that bites early brakes;
//   [stroke]      the claws down (LegPhase::kPush): their reference moves on back in B at the
//                 torso's speed falling to zero at `deceleration`, as a planted claw would if
//                 the torso slowed so. The controller's push spring-damper turns the torso's lag
//                 behind that profile into the braking force, within the claw's friction;
//   [parked]      once the robot is still, the claws stay down, held where they are, while the
//                 robot is asked to stand;
//   [release]     asked to move, the skates glide back to the nominal stance on their wheels.
// A claw that has not reached the ground when the stroke should start (a turn's or a lean's
// posture) would leave the robot pivoting on the other: then no stroke [coast]: the skates stay
// on their rolling parts where they are until the robot is slow, then glide back [release].
// The stroke is at most `length_max` long: faster than sqrt(2·a·length_max) the profile ends
// at zero speed in B with the robot still moving, and the parked claws drag it to a stop.
// Quantities are x components in the torso frame of the contacts relative to B (p_BWi, ≈ C on
// flat ground). Real-time safe: fixed-size state, no allocation.

#include <algorithm>
#include <cmath>

#include "skate/math/quintic_spline.h"
#include "skate/types.h"

namespace skate::plugins::skating {

struct ClawBrakeParams {
  double speed{0.05};           // m/s: a stand request faster than this brakes
  double deceleration{1.0};     // m/s², of the stroke's speed profile
  double length_max{0.16};      // m, of the stroke
  double preposition{0.1};      // s, gliding to the claws: at least
  double preposition_max{1.0};  // s: at most (at low speed the skates reach the ground's speed)
  double release{0.4};          // s, gliding back to the nominal stance
  double min_stroke{0.1};       // s, the shortest stroke
  double stop_speed{0.01};      // m/s: parked below this after the stroke
  double stop_timeout{2.0};     // s after the stroke: parked even if still moving
};

class ClawBrake {
 public:
  enum class Stage { kOff, kPreposition, kStroke, kParked, kCoast, kRelease };

  // x0[i]: leg i's nominal contact x in B; offset[d][i] (m, ≥ 0, NaN: no claw within reach):
  // how far leg i moves from x0 against the travel for its claw to meet the ground, travelling
  // forward (d = 0, the hind legs brake) and backward (d = 1, the front legs brake).
  void Configure(const ClawBrakeParams& params, const double x0[4], const int hind[2],
                 const int front[2], const double offset[2][4]) {
    params_ = params;
    for (int i = 0; i < 4; ++i) {
      x0_[i] = x0[i];
      offset_[0][i] = offset[0][i];
      offset_[1][i] = offset[1][i];
    }
    for (int k = 0; k < 2; ++k) {
      legs_[0][k] = hind[k];
      legs_[1][k] = front[k];
    }
    Reset();
  }
  void Reset() { stage_ = Stage::kOff; }

  Stage stage() const { return stage_; }
  bool idle() const { return stage_ == Stage::kOff; }
  // Braking, parked or coasting with the skates back: asked to move, they glide back first.
  bool engaged() const { return stage_ != Stage::kOff && stage_ != Stage::kRelease; }
  // Whether the robot can brake travelling forward (backward = false) or backward.
  bool Available(bool backward) const {
    const int d = backward ? 1 : 0;
    return std::isfinite(offset_[d][legs_[d][0]]) && std::isfinite(offset_[d][legs_[d][1]]);
  }
  const ClawBrakeParams& params() const { return params_; }
  // Braking against backward travel (the front legs) rather than forward (the hind legs).
  bool backward() const { return backward_; }
  // Putting the claws down: gliding to them or in the stroke.
  bool stopping() const { return stage_ == Stage::kPreposition || stage_ == Stage::kStroke; }

  // Starts a stop at time t, the torso moving at v_along (m/s, signed along the heading);
  // x_now[i]: leg i's reference x this tick before the brake (a push cut short by the stand
  // request leaves its skate back).
  void Engage(double t, double v_along, const double x_now[4]) {
    backward_ = v_along < 0.0;
    const int d = backward_ ? 1 : 0;
    direction_ = backward_ ? 1.0 : -1.0;  // the braking contacts move against the travel in B
    const double v0 = std::abs(v_along);
    // To the claws: a skate moving back in B (against the travel) never faster than the ground
    // does, so a claw that meets the ground early brakes and never pushes: the reference's speed
    // rises smoothly from 0 to the torso's (a quintic from rest to v0 over 2Δ/v0).
    double duration = params_.preposition;
    for (int k = 0; k < 2; ++k) {
      const int leg = legs_[d][k];
      const double back = direction_ * (x0_[leg] + direction_ * offset_[d][leg] - x_now[leg]);
      duration = std::max(duration, std::min(2.0 * std::max(back, 0.0) /
                                                 std::max(kPrepositionSpeedShare * v0, 1e-3),
                                             params_.preposition_max));
    }
    v_start_ = v0;
    for (int k = 0; k < 2; ++k) {
      const int leg = legs_[d][k];
      x_[k] = x_now[leg];
      x_claw_[k] = x0_[leg] + direction_ * offset_[d][leg];
      const double back = direction_ * (x_claw_[k] - x_[k]);
      // Already at (or beyond) its claw: it comes to rest there; else it reaches it at the
      // ground's speed (or less, if the preposition's longest time is not enough).
      const double v_end =
          back > 1e-3 ? std::min(kPrepositionSpeedShare * v0, 2.0 * back / duration) : 0.0;
      v_start_ = std::min(v_start_, v_end);
      segment_[k] =
          QuinticSegment({x_[k], 0.0, 0.0}, {x_claw_[k], direction_ * v_end, 0.0}, duration);
    }
    stroke_length_ = 0.0;
    Begin(Stage::kPreposition, t, duration);
  }

  // Asked to move: the skates glide back to the nominal stance on their wheels.
  // x_rolling[k]: braking leg k's rolling-part contact x now (the reference of a stance leg;
  // the stroke's was the claw's).
  void Release(double t, const double x_rolling[2]) {
    if (stage_ == Stage::kOff || stage_ == Stage::kRelease) return;
    const int d = backward_ ? 1 : 0;
    for (int k = 0; k < 2; ++k) {
      x_[k] = x_rolling[k];
      segment_[k] =
          QuinticSegment({x_[k], 0.0, 0.0}, {x0_[legs_[d][k]], 0.0, 0.0}, params_.release);
    }
    Begin(Stage::kRelease, t, params_.release);
  }

  // A claw did not reach the ground: no stroke. The skates stay where they are on their
  // rolling parts (gliding them back while the robot rolls would shove the torso) until the
  // robot is slower than `speed` (Advance), then glide back to the stance. x_rolling as Release.
  void Coast(double t, const double x_rolling[2]) {
    for (int k = 0; k < 2; ++k) x_[k] = x_rolling[k];
    Begin(Stage::kCoast, t, 0.0);
  }

  enum class Event { kNone, kStroke, kParked };
  // Advances to time t; speed: the torso's speed along the travel now (m/s, ≥ 0), which sizes
  // the stroke when it begins and ends it. On kStroke and kParked the caller gives each braking
  // claw's contact x now (ClawAt): the stroke starts from it, so the claw's spring is not loaded
  // by the claw's offset from the rolling contact; parked, the claw is held there, so the
  // spring, loaded by however far the robot rolled beyond the stroke, does not pull it back.
  Event Advance(double t, double speed) {
    switch (stage_) {
      case Stage::kPreposition: {
        if (t - start_ < duration_) return Event::kNone;
        // The stroke: from the claws' speed at the preposition's end to rest in B, over the
        // time the torso's speed now takes to fall to zero at `deceleration`.
        const double v0 = std::max(speed, 0.0);
        const double T = std::max(v0 / params_.deceleration, params_.min_stroke);
        stroke_length_ = std::min(0.5 * v_start_ * T, params_.length_max);
        Begin(Stage::kStroke, t, T);
        return Event::kStroke;
      }
      case Stage::kStroke:
        // Parked once the robot is still (past the stroke the claws hold where it ended), or
        // stop_timeout after the stroke: a robot dragging its claws is parked as it is.
        if (speed > params_.stop_speed && t - start_ < duration_ + params_.stop_timeout) {
          return Event::kNone;
        }
        Begin(Stage::kParked, t, 0.0);
        return Event::kParked;
      case Stage::kCoast:
        if (speed <= params_.speed) {
          const double x_rolling[2] = {x_[0], x_[1]};
          Release(t, x_rolling);
        }
        return Event::kNone;
      case Stage::kRelease:
        if (t - start_ >= duration_) Begin(Stage::kOff, t, 0.0);
        return Event::kNone;
      default:
        return Event::kNone;
    }
  }

  // After Advance's kStroke or kParked: braking leg k's claw contact x now (m, in B).
  void ClawAt(int k, double x) {
    x_[k] = x;
    if (stage_ != Stage::kStroke) return;
    const double v_start = 2.0 * stroke_length_ / duration_;
    segment_[k] = QuinticSegment({x, direction_ * v_start, 0.0},
                                 {x + direction_ * stroke_length_, 0.0, 0.0}, duration_);
  }
  // The braking legs, left then right (valid while not idle).
  int leg(int k) const { return legs_[backward_ ? 1 : 0][k]; }

  // Writes the braking legs' references (x along the glide, its rate, the phase and the progress
  // through it) at time t;
  // other legs are left as they are. Returns whether leg i is one of them.
  bool Leg(double t, int i, double* x, double* v, LegPhase* phase, double* progress) {
    if (stage_ == Stage::kOff) return false;
    const int d = backward_ ? 1 : 0;
    for (int k = 0; k < 2; ++k) {
      if (legs_[d][k] != i) continue;
      if (stage_ == Stage::kParked || stage_ == Stage::kCoast) {
        *v = 0.0;
      } else {
        const SplinePoint s = segment_[k].Evaluate(std::clamp(t - start_, 0.0, duration_));
        x_[k] = s.x;
        *v = s.v;
      }
      *x = x_[k];
      *phase = stage_ == Stage::kStroke || stage_ == Stage::kParked ? LegPhase::kPush
                                                                    : LegPhase::kStance;
      // Parked: the push complete, the claw at rest in B (the estimator takes it as planted).
      *progress = stage_ == Stage::kParked
                      ? 1.0
                      : std::clamp((t - start_) / std::max(duration_, 1e-9), 0.0, 1.0);
      return true;
    }
    return false;
  }

 private:
  void Begin(Stage stage, double t, double duration) {
    stage_ = stage;
    start_ = t;
    duration_ = duration;
  }

  // The skates reach their claws at this share of the torso's speed at the stop's start: the
  // torso slows meanwhile (the gait's last lean, rolling resistance), and a claw moving back in
  // B faster than the ground pushes.
  static constexpr double kPrepositionSpeedShare = 0.7;

  ClawBrakeParams params_;
  Stage stage_{Stage::kOff};
  double x0_[4] = {};
  double offset_[2][4] = {};
  int legs_[2][2] = {{2, 3}, {0, 1}};  // [forward: hind, backward: front][left, right]
  bool backward_{false};
  double direction_{-1.0};
  double start_{0.0}, duration_{0.0};
  double x_[2] = {};       // m, each braking leg's reference now
  double x_claw_[2] = {};  // m, where its claw meets the ground
  double stroke_length_{0.0};
  double v_start_{0.0};  // m/s, the braking skates' speed in B when the stroke starts
  QuinticSegment segment_[2];
};

}  // namespace skate::plugins::skating
