#include "skate/robot_setup.h"

#include <limits>

namespace skate {

std::vector<FrameMass> SkateMasses(const SkateGeometry& geometry,
                                   const std::vector<LegConfig>& legs) {
  std::vector<FrameMass> masses;
  for (const LegConfig& leg : legs) {
    for (const SkatePrimitive& p : geometry.primitives) {
      if (p.mass <= 0.0) continue;
      const Eigen::Matrix3d R_FP = p.X_FP.linear();
      masses.push_back({leg.foot_frame, p.mass, p.X_FP.translation(),
                        R_FP * p.I_P_P.asDiagonal() * R_FP.transpose()});
    }
  }
  return masses;
}

std::vector<FrameMass> PayloadMasses(const PayloadSpec& p) {
  if (!(p.mass > 0.0)) return {};
  const double i = p.mass * p.size * p.size / 6.0;  // a solid cube about its centre
  return {{"", p.mass, p.p_BP_B, i * Eigen::Matrix3d::Identity()}};
}

std::vector<FrameMass> ModelMasses(const SkateGeometry& geometry,
                                   const std::vector<LegConfig>& legs, const PayloadSpec& payload) {
  std::vector<FrameMass> masses = SkateMasses(geometry, legs);
  for (FrameMass& m : PayloadMasses(payload)) masses.push_back(std::move(m));
  return masses;
}

std::vector<Eigen::Vector3d> NominalContactPoints(const RobotModel& model,
                                                  const SkateModel& skate) {
  RobotData data = model.MakeData();
  model.UpdateKinematics(Eigen::Isometry3d::Identity(), model.NominalJointPositions(), &data);
  std::vector<Eigen::Vector3d> points;
  for (const RobotLeg& leg : model.legs()) {
    points.push_back(skate
                         .ComputeContact(model.FramePose(data, leg.foot_frame),
                                         Eigen::Matrix3d::Identity(), TerrainPlane{},
                                         LegPhase::kStance)
                         .p_IWi_I);
  }
  return points;
}

double ClawTouchOffset(const RobotModel& model, const SkateModel& skate, int leg, double direction,
                       double lowered, double clearance, double max_travel) {
  const RobotLeg& l = model.legs()[static_cast<size_t>(leg)];
  const int n = static_cast<int>(l.joints.size());
  const Eigen::VectorXd nominal = model.NominalJointPositions();
  Eigen::VectorXd q = nominal;
  RobotData data = model.MakeData();
  model.UpdateKinematics(Eigen::Isometry3d::Identity(), q, &data);
  const Eigen::Isometry3d X_BF0 = model.FramePose(data, l.foot_frame);
  auto contact = [&](const Eigen::Isometry3d& X_BF, LegPhase phase) {
    return skate.ComputeContact(X_BF, Eigen::Matrix3d::Identity(), TerrainPlane{}, phase).p_IWi_I;
  };
  const Eigen::Vector3d p_BW0_B = contact(X_BF0, LegPhase::kStance);
  // The base lowered: the ground nearer in B.
  const Eigen::Vector3d p_BWt_B0 = p_BW0_B + Eigen::Vector3d(0.0, 0.0, lowered);
  Eigen::VectorXd q_leg(n);
  for (int k = 0; k < n; ++k) q_leg[k] = nominal[l.joints[static_cast<size_t>(k)]];
  // The claw's height above the rolling part's contact, that contact moved by d along x of B
  // and kept on the ground (the foot placed by IK, then corrected for the skate's pitch).
  auto claw_height = [&](double d, double* height) {
    const Eigen::Vector3d p_BWt_B = p_BWt_B0 + Eigen::Vector3d(direction * d, 0.0, 0.0);
    Eigen::Vector3d p_BF_B = X_BF0.translation() + (p_BWt_B - p_BW0_B);
    for (int it = 0;; ++it) {
      if (model.SolveLegIk(leg, p_BF_B, q_leg, 200) > 1e-4) return false;  // 0.1 mm: out of reach
      for (int k = 0; k < n; ++k) q[l.joints[static_cast<size_t>(k)]] = q_leg[k];
      model.UpdateKinematics(Eigen::Isometry3d::Identity(), q, &data);
      const Eigen::Isometry3d X_BF = model.FramePose(data, l.foot_frame);
      const Eigen::Vector3d p_BW_B = contact(X_BF, LegPhase::kStance);
      const Eigen::Vector3d error = p_BWt_B - p_BW_B;
      if (error.norm() < 1e-5 || it == 7) {
        *height = contact(X_BF, LegPhase::kPush).z() - p_BW_B.z();  // flat ground: along z
        return error.norm() < 1e-4;
      }
      p_BF_B += error;
    }
  };
  constexpr double kStep = 0.0025;  // m: a scan, then bisection to 0.1 mm
  double h = 0.0, previous = 0.0;
  for (double d = 0.0; d <= max_travel + 1e-12; d += kStep) {
    if (!claw_height(d, &h)) return std::numeric_limits<double>::quiet_NaN();
    if (h <= clearance) {
      if (d == 0.0) return 0.0;
      double lo = previous, hi = d;
      while (hi - lo > 1e-4) {
        const double mid = 0.5 * (lo + hi);
        if (!claw_height(mid, &h)) return std::numeric_limits<double>::quiet_NaN();
        (h <= clearance ? hi : lo) = mid;
      }
      return hi;
    }
    previous = d;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

namespace {

template <class Interface>
PluginHandle<Interface> CreateAndConfigure(PluginLoader& loader, const PluginConfig& pc,
                                           const RobotConfig& config, PluginContext context) {
  PluginHandle<Interface> handle =
      loader.Create<Interface>(pc.class_name, pc.library, config.directory, pc.Where());
  context.params = &pc.params;
  context.instance_name = pc.element;
  try {
    handle->Configure(context);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw PluginError(pc.Where() + ": " + pc.class_name + " failed to configure: " + e.what());
  }
  pc.params.CheckAllUsed();
  return handle;
}

}  // namespace

ConfiguredRobot ConfigureRobot(const RobotConfig& config, PluginLoader& loader, RobotParts parts) {
  ConfiguredRobot robot;
  robot.config = config;
  const RobotConfig& c = robot.config;
  PluginContext context;
  context.control_period = 1.0 / c.control_hz;
  context.sensors = &c.sensors;

  robot.skate = CreateAndConfigure<SkateModel>(loader, c.skate, c, context);
  robot.model = std::make_unique<RobotModel>(RobotModel::FromUrdf(
      c.urdf_file, c.legs, ModelMasses(robot.skate->Geometry(), c.legs, c.payload)));
  if (parts == RobotParts::kSkateOnly) return robot;

  context.model = robot.model.get();
  context.skate = robot.skate.get();
  robot.estimator = CreateAndConfigure<StateEstimator>(loader, c.estimator, c, context);
  robot.planner = CreateAndConfigure<MotionPlanner>(loader, c.planner, c, context);
  robot.controller = CreateAndConfigure<MotionController>(loader, c.controller, c, context);
  return robot;
}

}  // namespace skate
