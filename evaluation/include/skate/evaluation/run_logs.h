#pragma once
// A run's report folder in memory, and what the evaluation knows of the robot beside it.
// Loading names every file that is missing or malformed (RunLogs::Load throws one error that
// lists them all).

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "skate/evaluation/log_table.h"
#include "skate/evaluation/summaries.h"
#include "skate/robot_setup.h"

namespace skate::evaluation {

// The robot and run facts the metrics need (from the robot config, model and skate model).
struct RunInfo {
  std::vector<std::string> legs;             // config order
  std::vector<std::string> joints;           // model order
  std::vector<std::vector<int>> leg_joints;  // per leg, indices into `joints`
  std::vector<double> leg_x;  // nominal x of each leg's foot in B (front legs > 0), m
  std::vector<double> leg_y;  // nominal y (sign = side), m
  double wheel_radius{0.0};   // 0 when the skate has no wheel, m
  double total_mass{0.0};     // kg, as configured (robot + skates)
  double control_hz{400.0};
  double physics_hz{1200.0};
  double window_start{2.0};  // s: the steady-state figures use [window_start, end]
  bool skating{true};        // the skate glides in stance (wheels, blades)
  bool has_claws{true};      // the skate's geometry declares a claw
  // Contact points of every leg in I for a base pose and joint positions (model order): the
  // walking metrics and derived.csv need them. Empty: those figures are skipped.
  std::function<void(const Eigen::Isometry3d& X_IB, const Eigen::VectorXd& q,
                     std::vector<Eigen::Vector3d>* p_IWi_I)>
      contact_points;
  int substeps() const;  // physics steps per control step
};

// The facts of a configured robot (from its config, model and skate model; `robot` must outlive
// the returned contact_points).
RunInfo DescribeRobot(const ConfiguredRobot& robot);

struct RunLogs {
  std::string dir;
  LogTable ground_truth, estimate, plan, sensors;
  SimSummary sim;
  HostSummary host;
  // Throws std::runtime_error naming each missing or malformed file of `dir`.
  static RunLogs Load(const std::string& dir, const RunInfo& info);
};

}  // namespace skate::evaluation
