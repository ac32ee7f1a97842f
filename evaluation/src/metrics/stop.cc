// Stopping, from the truth: the first time the operator asks a skating robot to stand, how fast
// it went, how long it took to come to rest and how far it went meanwhile.

#include <cmath>

#include "metric_support.h"
#include "skate/evaluation/metrics.h"

namespace skate::evaluation {
namespace {

namespace g = logs::ground_truth;

// At rest: every window of this length from then on has a net speed (displacement / length)
// below kRestSpeed. (One sample's velocity is not: the torso sways on its legs.)
constexpr double kRestWindow = 0.25;  // s
constexpr double kRestSpeed = 0.02;   // m/s

bool Skating(SkateMode mode) {
  return mode == SkateMode::kSkateForward || mode == SkateMode::kSkateBackward;
}

}  // namespace

void StopMetrics(const RunLogs& logs, const RunInfo& info, Metrics* m) {
  const LogTable& plan = logs.plan;
  const LogTable& gt = logs.ground_truth;
  if (plan.rows() < 2 || gt.rows() < 2) return;
  const int c_mode = plan.Column(logs::plan::kMode);
  auto mode = [&](size_t k) {
    return static_cast<SkateMode>(static_cast<int>(plan.At(k, c_mode)));
  };
  // The request: the first control step commanding stand after one commanding to skate. The
  // stop lasts until the run ends or the operator asks to skate again.
  size_t k_request = 0, k_end = plan.rows() - 1;
  for (size_t k = 1; k < plan.rows(); ++k) {
    if (k_request == 0 && mode(k) == SkateMode::kStand && Skating(mode(k - 1))) k_request = k;
    if (k_request != 0 && k > k_request && Skating(mode(k))) {
      k_end = k - 1;
      break;
    }
  }
  if (k_request == 0) return;  // no stop: a criterion on one cannot be evaluated
  const size_t r0 = internal::TruthRowOfStep(logs, info, k_request);
  const size_t r1 = internal::TruthRowOfStep(logs, info, k_end);
  const int c_t = gt.Column(logs::kTime), c_p = gt.Column(g::kP_IB_I), c_v = gt.Column(g::kV_IB_I);
  auto xy = [&](size_t r) { return Eigen::Vector2d(gt.At(r, c_p), gt.At(r, c_p + 1)); };
  m->values["stop_speed"] = std::hypot(gt.At(r0, c_v), gt.At(r0, c_v + 1));
  // The last window start (from the end backward) whose net speed is not below kRestSpeed: at
  // rest from the next row, where every window from then on is still. A window starts at every
  // truth row.
  const double t_last = gt.At(r1, c_t);
  if (t_last - gt.At(r0, c_t) < 2.0 * kRestWindow) return;  // too short to tell
  size_t rest = r0;
  size_t b = r1;
  for (size_t a = r1; a-- > r0;) {
    while (b > a && gt.At(b - 1, c_t) >= gt.At(a, c_t) + kRestWindow) --b;
    if (gt.At(b, c_t) < gt.At(a, c_t) + kRestWindow - 1e-9) continue;  // window past the end
    if ((xy(b) - xy(a)).norm() / (gt.At(b, c_t) - gt.At(a, c_t)) >= kRestSpeed) {
      rest = a + 1;
      break;
    }
  }
  // Never at rest for a whole window before the end: not stopped (the metrics stay absent).
  if (t_last - gt.At(rest, c_t) < kRestWindow) return;
  double path = 0.0;
  for (size_t r = r0 + 1; r <= rest; ++r) path += (xy(r) - xy(r - 1)).norm();
  m->values["stop_time"] = gt.At(rest, c_t) - gt.At(r0, c_t);
  m->values["stop_distance"] = path;
}

}  // namespace skate::evaluation
