#pragma once
// Helpers the metric functions share (not part of the library's interface).

#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "skate/evaluation/log_schema.h"
#include "skate/evaluation/run_logs.h"
#include "skate/types.h"

namespace skate::evaluation::internal {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kGravity = 9.81;  // m/s², as eq. 5 uses it

struct Rms {
  double sum{0.0};
  long n{0};
  void Add(double e) {
    sum += e * e;
    ++n;
  }
  double value() const { return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0; }
};

inline void RollPitch(const Eigen::Matrix3d& R, double* roll, double* pitch) {
  *roll = std::atan2(R(2, 1), R(2, 2));
  *pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
}

inline double Heading(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

// The first ground-truth row of the steady-state window.
size_t WindowStartRow(const LogTable& gt, double window_start);
// The plan row (control step) of a ground-truth row (physics step).
inline size_t ControlRow(const RunLogs& logs, const RunInfo& info, size_t gt_row) {
  return std::min(logs.plan.rows() - 1, gt_row / static_cast<size_t>(info.substeps()));
}
// The ground-truth row at the end of control step k.
inline size_t TruthRowOfStep(const RunLogs& logs, const RunInfo& info, size_t k) {
  return std::min(logs.ground_truth.rows() - 1, k * static_cast<size_t>(info.substeps()) - 1);
}
// The planned phase of each leg at a ground-truth row (columns looked up once).
class PlannedPhases {
 public:
  PlannedPhases(const RunLogs& logs, const RunInfo& info);
  LegPhase At(size_t gt_row, int leg) const {
    const size_t k = std::min(plan_.rows() - 1, gt_row / substeps_);
    return static_cast<LegPhase>(static_cast<int>(plan_.At(k, columns_[leg])));
  }
  // Whether the operator command at a ground-truth row asks to skate (forward or backward): a
  // claw down in a push phase otherwise is the planner's brake (claw_brake.h), not a push.
  bool SkatingCommanded(size_t gt_row) const {
    const size_t k = std::min(plan_.rows() - 1, gt_row / substeps_);
    const auto mode = static_cast<SkateMode>(static_cast<int>(plan_.At(k, mode_column_)));
    return mode == SkateMode::kSkateForward || mode == SkateMode::kSkateBackward;
  }

 private:
  const LogTable& plan_;
  size_t substeps_;
  std::vector<int> columns_;
  int mode_column_;
};
// Any tick commanded skate_backward: the hind legs glide, distances count backward.
bool SkatesBackward(const RunLogs& logs);
// The true heading of every ground-truth row, unwrapped (turns may exceed π).
std::vector<double> UnwrappedHeading(const LogTable& gt);
// Signed distance of `p` to the convex hull of `points` (positive inside), 3 or more points.
double SupportMargin(std::vector<Eigen::Vector2d> points, const Eigen::Vector2d& p);

}  // namespace skate::evaluation::internal
