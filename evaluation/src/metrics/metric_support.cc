#include "metric_support.h"

#include <algorithm>

namespace skate::evaluation::internal {

namespace gt_log = logs::ground_truth;

size_t WindowStartRow(const LogTable& gt, double window_start) {
  const int c_t = gt.Column(logs::kTime);
  size_t w0 = 0;
  while (w0 + 1 < gt.rows() && gt.At(w0, c_t) < window_start) ++w0;
  return w0;
}

PlannedPhases::PlannedPhases(const RunLogs& logs, const RunInfo& info)
    : plan_(logs.plan), substeps_(static_cast<size_t>(info.substeps())) {
  if (plan_.rows() == 0) throw std::runtime_error(plan_.file() + ": no rows");
  for (const std::string& leg : info.legs)
    columns_.push_back(plan_.Column(logs::plan::kPhase, leg));
  mode_column_ = plan_.Column(logs::plan::kMode);
}

bool SkatesBackward(const RunLogs& logs) {
  const int c = logs.plan.Column(logs::plan::kMode);
  for (size_t k = 0; k < logs.plan.rows(); ++k) {
    if (static_cast<SkateMode>(static_cast<int>(logs.plan.At(k, c))) == SkateMode::kSkateBackward) {
      return true;
    }
  }
  return false;
}

std::vector<double> UnwrappedHeading(const LogTable& gt) {
  const int c_q = gt.Column(gt_log::kQ_IB);
  std::vector<double> heading(gt.rows());
  if (heading.empty()) return heading;
  heading[0] = Heading(gt.Quaternion(0, c_q).toRotationMatrix());
  for (size_t r = 1; r < gt.rows(); ++r) {
    const double d = Heading(gt.Quaternion(r, c_q).toRotationMatrix()) - heading[r - 1];
    heading[r] = heading[r - 1] + std::remainder(d, 2.0 * kPi);
  }
  return heading;
}

double SupportMargin(std::vector<Eigen::Vector2d> points, const Eigen::Vector2d& p) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {  // Andrew's monotone chain, counter-clockwise
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k > 0 ? k - 1 : 0);
  if (hull.size() < 3) return -1e9;
  double margin = 1e9;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d d = hull[(i + 1) % hull.size()] - a;
    margin = std::min(margin, (d.x() * (p - a).y() - d.y() * (p - a).x()) / d.norm());
  }
  return margin;
}

}  // namespace skate::evaluation::internal
