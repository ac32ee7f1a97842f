#pragma once
// The figures of a run, computed from its report folder: the simulator's ground truth
// (ground_truth.csv, physics rate), the host's plan and estimate (control rate), and the two
// processes' summaries. Everything physical comes from the ground truth; tracking compares the
// plan with the estimate the controller acted on; estimator errors compare it with the truth.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace skate::tools {

struct RunInfo {
  std::string report_dir;
  std::vector<std::string> legs;  // config order
  std::vector<double> leg_y;      // nominal lateral position of each leg, m (sign = side)
  std::vector<double> leg_x;      // nominal x (front legs > 0)
  double wheel_radius{0.0};       // 0 when the skate has no wheel
  double total_mass{0.0};         // kg, as configured (robot + skates)
  double control_hz{400.0};
  double physics_hz{1200.0};
  double window_start{2.0};  // s: speed and COT over [window_start, end]
  bool skating{true};
  // Contact points of every leg (in I) for a base pose and joint positions (config joint order),
  // from the robot model and skate: the walking metrics (COM in the support polygon) and the
  // derived log need them. Empty: skipped.
  std::function<void(const Eigen::Isometry3d& X_IB, const Eigen::VectorXd& q,
                     std::vector<Eigen::Vector3d>* p_IWi_I)>
      contact_points;
  std::vector<std::string> joints;  // config order, for the q_<joint> columns
};

struct RunMetrics {
  std::map<std::string, double> values;  // criterion-style names, see run_metrics.cc
  bool fell{false};
  std::string fell_reason;
};

RunMetrics ComputeRunMetrics(const RunInfo& info);

}  // namespace skate::tools
