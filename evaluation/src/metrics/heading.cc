// How far the robot turned.

#include <Eigen/Cholesky>

#include "metric_support.h"
#include "skate/evaluation/metrics.h"

namespace skate::evaluation {
namespace {

namespace g = logs::ground_truth;

// The gliding turn's radius: the circle fitted (algebraically, Kasa's least squares) to the
// torso's horizontal path over the ticks skating with a yaw rate in the metrics window. Not
// set (a criterion on it cannot be evaluated) when those ticks turn the torso by less than
// 0.3 rad: a near-straight path fits no circle well.
void TurnRadius(const RunLogs& logs, const RunInfo& info, const std::vector<double>& heading,
                Metrics* m) {
  const LogTable& plan = logs.plan;
  const LogTable& gt = logs.ground_truth;
  const int p_t = plan.Column(logs::kTime), p_mode = plan.Column(logs::plan::kMode),
            p_rate = plan.Column(logs::plan::kYawRate), c_p = gt.Column(g::kP_IB_I);
  std::vector<Eigen::Vector2d> points;
  double first = 0.0, last = 0.0;
  for (size_t k = 0; k < plan.rows(); ++k) {
    const auto mode = static_cast<SkateMode>(static_cast<int>(plan.At(k, p_mode)));
    const bool skating = mode == SkateMode::kSkateForward || mode == SkateMode::kSkateBackward;
    if (!skating || std::abs(plan.At(k, p_rate)) < 1e-3 || plan.At(k, p_t) < info.window_start) {
      continue;
    }
    const size_t r = std::min(gt.rows() - 1, k * static_cast<size_t>(info.substeps()));
    if (points.empty()) first = heading[r];
    last = heading[r];
    points.emplace_back(gt.At(r, c_p), gt.At(r, c_p + 1));
  }
  if (points.size() < 10 || std::abs(last - first) < 0.3) return;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  // x² + y² + D x + E y + F = 0 about the mean (well conditioned): the normal equations.
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d q = p - mean;
    const Eigen::Vector3d a(q.x(), q.y(), 1.0);
    AtA += a * a.transpose();
    Atb -= a * q.squaredNorm();
  }
  const Eigen::Vector3d def = AtA.ldlt().solve(Atb);
  const double r2 = 0.25 * (def[0] * def[0] + def[1] * def[1]) - def[2];
  if (r2 > 0.0 && std::isfinite(r2)) m->values["turn_radius"] = std::sqrt(r2);
}

// How far the torso travels in a stepping turn before it has turned 90°: its horizontal path
// from the first tick standing with a yaw rate, sampled at 10 Hz (the sway of the shifts
// counts; the physics steps' vibration, which a 1.2 kHz sum would add up to metres, does not).
// Not set when the turn never reaches 90°.
void StepTurnPath(const LogTable& gt, const RunInfo& info, const std::vector<double>& heading,
                  size_t start, Metrics* m) {
  const int c_p = gt.Column(g::kP_IB_I);
  const size_t stride = std::max<size_t>(1, static_cast<size_t>(std::lround(info.physics_hz / 10)));
  double path = 0.0;
  Eigen::Vector2d last(gt.At(start, c_p), gt.At(start, c_p + 1));
  for (size_t r = start + stride; r < gt.rows(); r += stride) {
    const Eigen::Vector2d p(gt.At(r, c_p), gt.At(r, c_p + 1));
    path += (p - last).norm();
    last = p;
    if (std::abs(heading[r] - heading[start]) >= internal::kPi / 2) {
      m->values["step_turn_path_length"] = path;
      return;
    }
  }
}

}  // namespace

void HeadingMetrics(const RunLogs& logs, const RunInfo& info, Metrics* m) {
  const std::vector<double> heading = internal::UnwrappedHeading(logs.ground_truth);
  const size_t n = heading.size();
  if (n == 0) throw std::runtime_error(logs.ground_truth.file() + ": no rows");
  m->values["final_heading_change"] = heading[n - 1] - heading[0];
  // The stepping turn: from the first tick standing with a yaw rate to the end of the run.
  const LogTable& plan = logs.plan;
  const int p_mode = plan.Column(logs::plan::kMode), p_rate = plan.Column(logs::plan::kYawRate);
  m->values["step_turn_heading_change"] = 0.0;
  for (size_t k = 0; k < plan.rows(); ++k) {
    const auto mode = static_cast<SkateMode>(static_cast<int>(plan.At(k, p_mode)));
    if (mode == SkateMode::kStand && std::abs(plan.At(k, p_rate)) > 1e-3) {
      const size_t r = std::min(n - 1, k * static_cast<size_t>(info.substeps()));
      m->values["step_turn_heading_change"] = std::abs(heading[n - 1] - heading[r]);
      StepTurnPath(logs.ground_truth, info, heading, r, m);
      break;
    }
  }
  TurnRadius(logs, info, heading, m);
}

}  // namespace skate::evaluation
