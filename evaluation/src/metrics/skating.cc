// Skating: the gliding pair on its wheels, claws only while pushing, wheels rolling without
// slip, and the pushes themselves (alternating, the claw biting, the COM shifted first).

#include "metric_support.h"
#include "skate/evaluation/metrics.h"

namespace skate::evaluation {
namespace {

namespace g = logs::ground_truth;

// A leg glides on the ground when its rolling part carries more than this; a claw touches
// outside a push above kClawTouchN and bites (carries the push) above kClawBiteN.
constexpr double kGlidingN = 1.0;
constexpr double kClawTouchN = 5.0;
constexpr double kClawBiteN = 20.0;

// The gliding pair: the front legs skating forward, the hind legs skating backward.
bool InGlidingPair(const RunInfo& info, int leg, bool backward) {
  return (info.leg_x[static_cast<size_t>(leg)] > 0) != backward;
}

}  // namespace

void SkateContactMetrics(const RunLogs& logs, const RunInfo& info, Metrics* m) {
  if (!info.skating) return;
  const LogTable& gt = logs.ground_truth;
  const int legs = static_cast<int>(info.legs.size());
  const bool backward = internal::SkatesBackward(logs);
  const int c_q = gt.Column(g::kQ_IB), c_v = gt.Column(g::kV_IB_I);
  std::vector<int> glide_col, claw_col, wheel_col;
  for (const std::string& leg : info.legs) {
    glide_col.push_back(gt.Column(g::kGlideFn, leg));
    claw_col.push_back(gt.Column(g::kClawFn, leg));
    wheel_col.push_back(gt.Column(g::kWheelQd, leg));
  }
  const internal::PlannedPhases phases(logs, info);
  long front_steps = 0, front_contact = 0, claw_outside = 0, steps = 0;
  // Rolling without slip: each gliding wheel's rim speed against the base's forward speed
  // (heading frame, signed), summed over the steps that wheel glides on the ground.
  std::vector<double> wheel_sum(static_cast<size_t>(legs), 0.0), base_sum(wheel_sum);
  for (size_t r = internal::WindowStartRow(gt, info.window_start); r < gt.rows(); ++r) {
    ++steps;
    const double yaw = internal::Heading(gt.Quaternion(r, c_q).toRotationMatrix());
    const double v_forward = std::cos(yaw) * gt.At(r, c_v) + std::sin(yaw) * gt.At(r, c_v + 1);
    for (int i = 0; i < legs; ++i) {
      const LegPhase phase = phases.At(r, i);
      const bool gliding = gt.At(r, glide_col[i]) > kGlidingN;
      if (InGlidingPair(info, i, backward)) {
        ++front_steps;
        if (gliding) ++front_contact;
      }
      if (phase != LegPhase::kPush && gt.At(r, claw_col[i]) > kClawTouchN) ++claw_outside;
      // The gliding pair only: their feet stay put under the torso, so the torso's speed is
      // their wheels' ground speed; a pusher's foot still moves in the torso frame after its
      // swing (set down, then pulled to its nominal place).
      if (info.wheel_radius > 0 && phase == LegPhase::kStance && gliding &&
          InGlidingPair(info, i, backward)) {
        wheel_sum[i] += gt.At(r, wheel_col[i]) * info.wheel_radius;
        base_sum[i] += v_forward;
      }
    }
  }
  double wheel_error = 0.0;
  for (int i = 0; i < legs; ++i) {
    if (std::abs(base_sum[i]) > 1e-9) {
      wheel_error = std::max(wheel_error, std::abs(wheel_sum[i] / base_sum[i] - 1.0));
    }
  }
  m->values["front_wheel_contact"] =
      front_steps ? static_cast<double>(front_contact) / static_cast<double>(front_steps) : 0;
  m->values["claw_contact_outside_push"] =
      steps ? static_cast<double>(claw_outside) / static_cast<double>(steps * legs) : 0;
  if (info.wheel_radius > 0) m->values["wheel_speed_error"] = wheel_error;
}

void PushMetrics(const RunLogs& logs, const RunInfo& info, Metrics* m) {
  if (!info.skating) return;
  const LogTable& gt = logs.ground_truth;
  const int legs = static_cast<int>(info.legs.size());
  const int c_q = gt.Column(g::kQ_IB), c_com = gt.Column(g::kP_ICom_I);
  std::vector<int> claw_col;
  for (const std::string& leg : info.legs) claw_col.push_back(gt.Column(g::kClawFn, leg));
  const double heading0 = internal::Heading(gt.Quaternion(0, c_q).toRotationMatrix());
  const Eigen::Vector2d l(-std::sin(heading0), std::cos(heading0));  // left of the start
  const internal::PlannedPhases phases(logs, info);
  int pushes = 0, bitten = 0, alternations = 0, successions = 0, last_leg = -1;
  double min_shift = 1e9, last_com_lateral = 0;
  bool have_last = false;
  std::vector<LegPhase> previous(static_cast<size_t>(legs), LegPhase::kStance);
  for (size_t r = 0; r < gt.rows(); ++r) {
    for (int i = 0; i < legs; ++i) {
      const LegPhase phase = phases.At(r, i);
      // A push begins (a claw put down while the operator asks to stand is a brake).
      if (phase == LegPhase::kPush && previous[i] != LegPhase::kPush &&
          phases.SkatingCommanded(r)) {
        ++pushes;
        if (last_leg >= 0) ++successions;
        if (last_leg >= 0 && last_leg != i) ++alternations;
        const double com_lateral = l.dot(Eigen::Vector2d(gt.At(r, c_com), gt.At(r, c_com + 1)));
        if (have_last && last_leg != i) {
          const double side = info.leg_y[static_cast<size_t>(i)] > 0 ? 1.0 : -1.0;
          min_shift = std::min(min_shift, side * 0.5 * (com_lateral - last_com_lateral));
        }
        last_com_lateral = com_lateral;
        have_last = true;
        last_leg = i;
        // Did the claw carry load during this push?
        double max_claw = 0;
        for (size_t s = r; s < gt.rows() && phases.At(s, i) == LegPhase::kPush; ++s) {
          max_claw = std::max(max_claw, gt.At(s, claw_col[i]));
        }
        if (max_claw > kClawBiteN) ++bitten;
      }
      previous[i] = phase;
    }
  }
  m->values["pushes"] = pushes;
  m->values["claw_bite_fraction"] = pushes ? static_cast<double>(bitten) / pushes : 0;
  m->values["push_alternation"] =
      successions > 0 ? static_cast<double>(alternations) / successions : 0;
  m->values["com_shift_before_push"] = pushes > 1 ? min_shift : 0;
}

}  // namespace skate::evaluation
