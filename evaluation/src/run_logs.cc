#include "skate/evaluation/run_logs.h"

#include <cmath>
#include <memory>
#include <stdexcept>

namespace skate::evaluation {

RunInfo DescribeRobot(const ConfiguredRobot& robot) {
  RunInfo info;
  const RobotModel& model = *robot.model;
  info.total_mass = model.total_mass();
  info.control_hz = robot.config.control_hz;
  info.physics_hz = robot.config.physics_hz;
  RobotData data = model.MakeData();
  model.UpdateKinematics(Eigen::Isometry3d::Identity(), model.NominalJointPositions(), &data);
  for (const RobotLeg& leg : model.legs()) {
    info.legs.push_back(leg.name);
    const Eigen::Vector3d p = model.FramePose(data, leg.foot_frame).translation();
    info.leg_x.push_back(p.x());
    info.leg_y.push_back(p.y());
    info.leg_joints.push_back(leg.joints);
  }
  info.skating = robot.skate->GlidesIn(LegPhase::kStance);
  for (const RobotJoint& j : model.joints()) info.joints.push_back(j.name);
  info.has_claws = false;
  for (const SkatePrimitive& p : robot.skate->Geometry().primitives) {
    if (p.kind == SkatePrimitive::Kind::kWheel) info.wheel_radius = p.radius;
    if (p.kind == SkatePrimitive::Kind::kClaw) info.has_claws = true;
  }
  // Each leg's stance contact point for a base pose and joint positions, from the model and the
  // skate (one kinematics workspace, shared by the calls).
  auto kinematics = std::make_shared<RobotData>(model.MakeData());
  const RobotModel* m = &model;
  const SkateModel* skate = robot.skate.get();
  info.contact_points = [m, skate, kinematics](const Eigen::Isometry3d& X_IB,
                                               const Eigen::VectorXd& q,
                                               std::vector<Eigen::Vector3d>* p_IWi_I) {
    m->UpdateKinematics(X_IB, q, kinematics.get());
    p_IWi_I->clear();
    for (const RobotLeg& leg : m->legs()) {
      const Eigen::Isometry3d X_IF = m->FramePose(*kinematics, leg.foot_frame);
      p_IWi_I->push_back(
          skate->ComputeContact(X_IF, X_IB.linear(), TerrainPlane{}, LegPhase::kStance).p_IWi_I);
    }
  };
  return info;
}

int RunInfo::substeps() const { return static_cast<int>(std::lround(physics_hz / control_hz)); }

RunLogs RunLogs::Load(const std::string& dir, const RunInfo& info) {
  RunLogs r;
  r.dir = dir;
  std::string problems;
  auto attempt = [&](auto&& load) {
    try {
      load();
    } catch (const std::exception& e) {
      problems += std::string(problems.empty() ? "" : "; ") + e.what();
    }
  };
  auto table = [&](LogTable* out, const logs::LogFile& schema) {
    attempt([&] {
      *out = LogTable::Load(dir + "/" + std::string(schema.file), schema, info.joints, info.legs);
    });
  };
  table(&r.ground_truth, logs::ground_truth::kLog);
  table(&r.estimate, logs::estimate::kLog);
  table(&r.plan, logs::plan::kLog);
  table(&r.sensors, logs::sensors::kLog);
  attempt([&] { r.sim = ReadSimSummary(dir + "/" + SimSummary::kFile); });
  attempt([&] { r.host = ReadHostSummary(dir + "/" + HostSummary::kFile); });
  if (!problems.empty()) throw std::runtime_error("the run's report is incomplete: " + problems);
  return r;
}

}  // namespace skate::evaluation
