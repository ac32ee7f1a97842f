#pragma once
// Helpers for the simulator tests: robots configured through the same skate-model plugins the
// host uses, and joint commands the tests compute themselves (no controller plugins).

#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "skate/config/robot_config.h"
#include "skate/plugin/plugin_loader.h"
#include "skate/robot_setup.h"
#include "skate/sim/simulator.h"

namespace skate::sim::test {

inline std::string SourcePath(const std::string& relative) {
  return std::string(SKATE_SOURCE_DIR) + "/" + relative;
}

// A robot config (its URDF, legs, skate model) configured with the skate plugin only, as
// skate-sim does.
struct TestRobot {
  std::unique_ptr<PluginLoader> loader;
  ConfiguredRobot robot;
  SimRobotDescription Description() const {
    return SimRobotDescription::FromConfig(robot.config, robot.skate->Geometry());
  }
};

inline TestRobot LoadTestRobot(const std::string& config_path) {
  TestRobot t;
  t.loader = std::make_unique<PluginLoader>(std::vector<std::string>{SKATE_PLUGIN_BUILD_DIR});
  t.robot = ConfigureRobot(LoadRobotConfig(config_path), *t.loader, RobotParts::kSkateOnly);
  return t;
}

// The ANYmal-B config with its <skate> element replaced (and attributes added to <legs>):
// writes it next to the build tree.
inline std::string WriteRobotConfig(const std::string& name, const std::string& skate_element,
                                    const std::string& legs_attributes = "") {
  const std::string path = std::string(SKATE_BINARY_DIR) + "/tests/" + name + ".xml";
  std::ofstream out(path);
  out << "<?xml version=\"1.0\"?>\n<skate_robot name=\"" << name << "\" format=\"1\">\n"
      << "  <urdf file=\"" << SourcePath("configs/robots/anymal_b.urdf") << "\"/>\n"
      << "  <legs" << (legs_attributes.empty() ? "" : " " + legs_attributes) << ">\n"
      << "    <leg name=\"LF\" foot_frame=\"LF_FOOT\" nominal_joint_positions=\"0.03 0.4 -0.8\"/>\n"
      << "    <leg name=\"RF\" foot_frame=\"RF_FOOT\" nominal_joint_positions=\"-0.03 0.4 "
         "-0.8\"/>\n"
      << "    <leg name=\"LH\" foot_frame=\"LH_FOOT\" nominal_joint_positions=\"0.03 -0.4 0.8\"/>\n"
      << "    <leg name=\"RH\" foot_frame=\"RH_FOOT\" nominal_joint_positions=\"-0.03 -0.4 "
         "0.8\"/>\n"
      << "  </legs>\n"
      << "  <rates control_hz=\"400\" physics_hz=\"1200\"/>\n"
      << "  <dds domain=\"0\" profile=\"loopback\"/>\n"
      << skate_element << "\n"
      << "  <estimator class=\"skate::GroundTruthEstimator\"/>\n"
      << "  <planner class=\"skate::StandPlanner\"/>\n"
      << "  <controller class=\"skate::JointPdController\"/>\n"
      << "</skate_robot>\n";
  return path;
}

// A copy of a source-tree file (e.g. "configs/robots/anymal_b.urdf") in the build tree with
// every occurrence of each `from` replaced by its `to`; fails the test when a `from` is absent.
inline std::string WriteVariant(const std::string& name, const std::string& source_relative,
                                const std::vector<std::pair<std::string, std::string>>& edits) {
  std::ifstream in(SourcePath(source_relative));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : edits) {
    size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "'" << from << "' is not in " << source_relative;
    for (; at != std::string::npos; at = text.find(from, at + to.size())) {
      text.replace(at, from.size(), to);
    }
  }
  const std::string extension = source_relative.substr(source_relative.rfind('.'));
  const std::string path = std::string(SKATE_BINARY_DIR) + "/tests/" + name + extension;
  std::ofstream(path) << text;
  return path;
}

// A shipped robot config (configs/robots/NAME.xml) with edits, its URDF path made absolute (or
// replaced by `urdf`).
inline std::string WriteConfigVariant(const std::string& name, const std::string& shipped,
                                      std::vector<std::pair<std::string, std::string>> edits,
                                      const std::string& urdf = "") {
  edits.insert(
      edits.begin(),
      {"file=\"anymal_b.urdf\"",
       "file=\"" + (urdf.empty() ? SourcePath("configs/robots/anymal_b.urdf") : urdf) + "\""});
  return WriteVariant(name, "configs/robots/" + shipped + ".xml", edits);
}

// Joint PD on every joint towards q_d, written by the test (the drive evaluates it at physics
// rate).
inline JointCommand PdCommand(const Eigen::VectorXd& q_d, double kp, double kd) {
  JointCommand c;
  c.SizeFor(static_cast<int>(q_d.size()));
  for (auto& m : c.mode) m = JointMode::kPositionVelocity;
  c.q_d = q_d;
  c.qd_d.setZero();
  c.tau_ff.setZero();
  c.kp.setConstant(kp);
  c.kd.setConstant(kd);
  return c;
}

// Feed-forward joint torques that hold the robot's weight in the stance q with the base level:
// vertical foot forces that balance the weight about the COM (least norm), mapped through the
// foot Jacobians, plus the legs' own gravity. With them a joint PD holds the stance without
// sagging.
inline Eigen::VectorXd StanceFeedForward(const RobotModel& model, const Eigen::VectorXd& q,
                                         const Eigen::Vector3d& g_I = {0.0, 0.0, -9.81}) {
  RobotData data = model.MakeData();
  model.UpdateKinematics(Eigen::Isometry3d::Identity(), q, &data);
  const int n_legs = model.num_legs();
  const Eigen::Vector3d com = model.CenterOfMass(data);
  const double weight = -model.total_mass() * g_I.z();
  Eigen::MatrixXd A(3, n_legs);
  std::vector<Eigen::Vector3d> feet;
  for (int l = 0; l < n_legs; ++l) {
    feet.push_back(model.FramePose(data, model.legs()[l].foot_frame).translation());
    A.col(l) << 1.0, feet.back().x() - com.x(), feet.back().y() - com.y();
  }
  const Eigen::Vector3d b(weight, 0.0, 0.0);
  const Eigen::VectorXd f = A.transpose() * (A * A.transpose()).ldlt().solve(b);
  Eigen::VectorXd generalized = Eigen::VectorXd::Zero(model.num_velocities());
  model.GravityGeneralizedForce(data, g_I, generalized);
  Eigen::MatrixXd J(3, model.num_velocities());
  for (int l = 0; l < n_legs; ++l) {
    const int body = model.frames()[model.legs()[l].foot_frame].body;
    model.PointJacobian(data, body, feet[l], J);
    generalized += J.transpose() * Eigen::Vector3d(0.0, 0.0, f[l]);
  }
  // Statics: τ + Σ J_Wiᵀ f_i + τ_g = 0 on the joint rows.
  return -generalized.tail(model.num_joints());
}

inline JointCommand StanceCommand(const RobotModel& model, double kp = 200.0, double kd = 5.0) {
  const Eigen::VectorXd q = model.NominalJointPositions();
  JointCommand c = PdCommand(q, kp, kd);
  c.tau_ff = StanceFeedForward(model, q);
  return c;
}

inline SimOptions QuietOptions(double physics_hz = 1200.0) {
  SimOptions o;
  o.physics_hz = physics_hz;
  return o;
}

}  // namespace skate::sim::test
