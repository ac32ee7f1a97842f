#pragma once
// Helpers for the simulator tests: robots configured through the same skate-model plugins the
// host uses, and joint commands the tests compute themselves (no controller plugins).

#include <fstream>
#include <memory>
#include <string>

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

// The ANYmal-B config with its <skate> element replaced: writes it next to the build tree.
inline std::string WriteRobotConfig(const std::string& name, const std::string& skate_element) {
  const std::string path = std::string(SKATE_BINARY_DIR) + "/tests/" + name + ".xml";
  std::ofstream out(path);
  out << "<?xml version=\"1.0\"?>\n<skate_robot name=\"" << name << "\" format=\"1\">\n"
      << "  <urdf file=\"" << SourcePath("configs/robots/anymal_b.urdf") << "\"/>\n"
      << "  <legs>\n"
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

inline SimOptions QuietOptions(double physics_hz = 1200.0) {
  SimOptions o;
  o.physics_hz = physics_hz;
  return o;
}

}  // namespace skate::sim::test
