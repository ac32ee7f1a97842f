#include "skate/setup_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include <Eigen/SVD>

#include "skate/config/config_error.h"
#include "skate/model/link_collider.h"
#include "skate/robot_setup.h"

namespace skate {

std::string SetupFinding::ToString() const {
  char numbers[160];
  std::snprintf(numbers, sizeof(numbers), " %.4g%s%s, expected %s %.4g%s%s", value,
                unit.empty() ? "" : " ", unit.c_str(), relation.c_str(), bound,
                unit.empty() ? "" : " ", unit.c_str());
  return (leg.empty() ? std::string("robot: ") : "leg " + leg + ": ") + quantity + numbers +
         (detail.empty() ? "" : " (" + detail + ")");
}

namespace {

bool IsRolling(SkatePrimitive::Kind kind) {
  return kind == SkatePrimitive::Kind::kWheel || kind == SkatePrimitive::Kind::kBlade ||
         kind == SkatePrimitive::Kind::kSphere;
}

// The lowest point of a primitive's surface for its pose X_BP (as SkatePrimitive::LowestZ).
Eigen::Vector3d LowestPoint(const SkatePrimitive& p, const Eigen::Isometry3d& X_BP) {
  const Eigen::Vector3d c = X_BP.translation();
  if (p.kind == SkatePrimitive::Kind::kWheel || p.kind == SkatePrimitive::Kind::kBlade) {
    const Eigen::Vector3d a = X_BP.linear().col(1);
    Eigen::Vector3d down = -Eigen::Vector3d::UnitZ() + a.z() * a;
    if (down.norm() > 1e-9) return c + p.radius * down.normalized();
    return c;  // an axle straight up: the rim is level, any point is lowest
  }
  return c - p.radius * Eigen::Vector3d::UnitZ();
}

struct LegPlace {
  double rolling_z{std::numeric_limits<double>::infinity()};
  Eigen::Vector3d p_BWi_B{Eigen::Vector3d::Zero()};
  bool has_rolling{false};
};

}  // namespace

namespace {

// Vertical forces: Σ f = weight, Σ f (x, y) = weight · COM (x, y); least norm.
std::vector<Eigen::Vector3d> StandingForces(const RobotModel& model, const RobotData& data,
                                            const std::vector<Eigen::Vector3d>& p_BWi_B,
                                            const Eigen::Vector3d& g_B) {
  const int n_legs = model.num_legs();
  const Eigen::Vector3d com = model.CenterOfMass(data);
  const double weight = -model.total_mass() * g_B.z();
  Eigen::MatrixXd A(3, n_legs);
  for (int l = 0; l < n_legs; ++l) {
    A.col(l) << 1.0, p_BWi_B[l].x() - com.x(), p_BWi_B[l].y() - com.y();
  }
  const Eigen::VectorXd f = A.transpose() * (A * A.transpose())
                                                .completeOrthogonalDecomposition()
                                                .solve(Eigen::Vector3d(weight, 0.0, 0.0));
  std::vector<Eigen::Vector3d> out;
  for (int l = 0; l < n_legs; ++l) out.emplace_back(0.0, 0.0, f[l]);
  return out;
}

}  // namespace

Eigen::VectorXd JointTorquesForForces(const RobotModel& model, const Eigen::VectorXd& q,
                                      const std::vector<Eigen::Vector3d>& p_BWi_B,
                                      const std::vector<Eigen::Vector3d>& f_B,
                                      const Eigen::Vector3d& g_B) {
  RobotData data = model.MakeData();
  model.UpdateKinematics(Eigen::Isometry3d::Identity(), q, &data);
  Eigen::VectorXd generalized = Eigen::VectorXd::Zero(model.num_velocities());
  model.GravityGeneralizedForce(data, g_B, generalized);
  Eigen::MatrixXd J(3, model.num_velocities());
  for (int l = 0; l < model.num_legs(); ++l) {
    const int body = model.frames()[model.legs()[l].foot_frame].body;
    model.PointJacobian(data, body, p_BWi_B[l], J);
    generalized += J.transpose() * f_B[l];
  }
  return -generalized.tail(model.num_joints());
}

SetupReport CheckPhysicalSetup(const RobotConfig& config, const RobotModel& model,
                               const SkateModel& skate) {
  const SkateGeometry& geometry = skate.Geometry();
  const SetupCheckSpec& spec = config.setup_check;
  SetupReport report;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  report.max_rolling_height = report.min_claw_clearance = report.min_collider_clearance = kNaN;
  report.min_joint_limit_distance = report.min_reach_ratio = kNaN;
  report.max_standing_effort_fraction = report.max_push_effort_fraction = kNaN;
  // Worst cases: NaN (nothing measured yet) gives way to the first value.
  auto lowest = [](double* worst, double v) {
    *worst = std::isnan(*worst) ? v : std::min(*worst, v);
  };
  auto highest = [](double* worst, double v) {
    *worst = std::isnan(*worst) ? v : std::max(*worst, v);
  };
  std::vector<SetupFinding>& findings = report.findings;
  auto leg_line = [&](int l) {
    return l < static_cast<int>(config.legs.size()) ? config.legs[l].line : 0;
  };
  auto add = [&](int l, std::string quantity, double value, const char* relation, double bound,
                 const char* unit, std::string detail) {
    SetupFinding f;
    if (l >= 0) {
      f.leg = model.legs()[l].name;
      f.line = leg_line(l);
    } else {
      f.line = spec.line;
    }
    f.quantity = std::move(quantity);
    f.value = value;
    f.relation = relation;
    f.bound = bound;
    f.unit = unit;
    f.detail = std::move(detail);
    findings.push_back(std::move(f));
  };

  const Eigen::VectorXd q = model.NominalJointPositions();
  RobotData data = model.MakeData();
  model.UpdateKinematics(Eigen::Isometry3d::Identity(), q, &data);
  const int n_legs = model.num_legs();

  // Where each leg stands, and the ground under the lowest of them.
  std::vector<LegPlace> place(static_cast<size_t>(n_legs));
  std::vector<Eigen::Isometry3d> X_BF(static_cast<size_t>(n_legs));
  for (int l = 0; l < n_legs; ++l) {
    X_BF[l] = model.FramePose(data, model.legs()[l].foot_frame);
    for (const SkatePrimitive& p : geometry.primitives) {
      if (!IsRolling(p.kind) || !p.CarriedBy(X_BF[l].translation().x())) continue;
      const Eigen::Vector3d w = LowestPoint(p, X_BF[l] * p.X_FP);
      if (w.z() < place[l].rolling_z) {
        place[l].rolling_z = w.z();
        place[l].p_BWi_B = w;
        place[l].has_rolling = true;
      }
    }
  }
  double ground = std::numeric_limits<double>::infinity();
  for (const LegPlace& p : place) ground = std::min(ground, p.rolling_z);
  const bool standing = std::isfinite(ground);
  if (!standing) {
    add(-1, "skate rolling parts (wheel, blade or foot sphere)", 0.0, ">=", 1.0, "",
        "the skate model '" + geometry.model_name + "' has nothing to stand on");
  }

  // Skates: every rolling part on the ground, every claw above it.
  for (int l = 0; l < n_legs && standing; ++l) {
    if (!place[l].has_rolling) {
      add(l, "rolling parts", 0.0, ">=", 1.0, "", "no wheel, blade or foot sphere on this leg");
      continue;
    }
    const double height = place[l].rolling_z - ground;
    highest(&report.max_rolling_height, height);
    if (height > spec.stance_tolerance) {
      add(l, "height of its rolling part above the ground", height, "<=", spec.stance_tolerance,
          "m", "the nominal joint positions leave this skate in the air");
    }
    for (const SkatePrimitive& p : geometry.primitives) {
      if (p.kind != SkatePrimitive::Kind::kClaw || !p.CarriedBy(X_BF[l].translation().x())) {
        continue;
      }
      const double clearance = p.LowestZ(X_BF[l] * p.X_FP) - ground;
      lowest(&report.min_claw_clearance, clearance);
      if (clearance < spec.claw_clearance) {
        add(l, "claw '" + p.name + "' clearance above the ground", clearance,
            ">=", spec.claw_clearance, "m",
            "the claw would carry the robot instead of the skate: lift it, or level the skate "
            "mount (mount_rpy)");
      }
    }
  }

  // Link colliders above the ground.
  if (standing) {
    std::set<std::string> feet;
    for (const LegConfig& leg : config.legs) feet.insert(leg.foot_frame);
    for (const LinkCollider& c : LoadLinkColliders(config.urdf_file, model, feet)) {
      const double clearance = c.LowestZ(data.X_IBk[static_cast<size_t>(c.body)]) - ground;
      lowest(&report.min_collider_clearance, clearance);
      if (clearance >= spec.collider_clearance) continue;
      int leg = -1;
      for (int l = 0; l < n_legs && leg < 0; ++l) {
        for (int j : model.legs()[l].joints) {
          if (j + 1 == c.body) leg = l;
        }
      }
      add(leg, "link '" + c.link + "' collider clearance above the ground", clearance,
          ">=", spec.collider_clearance, "m",
          "only the skates may touch the ground at the nominal stance");
    }
  }

  // Joint limits and reach.
  for (int l = 0; l < n_legs; ++l) {
    const RobotLeg& leg = model.legs()[l];
    for (int j : leg.joints) {
      const RobotJoint& joint = model.joints()[j];
      if (!(joint.lower > -1e8 && joint.upper < 1e8)) continue;
      const double inside = std::min(q[j] - joint.lower, joint.upper - q[j]);
      lowest(&report.min_joint_limit_distance, inside);
      if (inside < spec.joint_limit_margin) {
        char range[96];
        std::snprintf(range, sizeof(range), "nominal %.4g rad, limits [%.4g, %.4g] rad", q[j],
                      joint.lower, joint.upper);
        add(l, "joint '" + joint.name + "' distance to its limit", inside,
            ">=", spec.joint_limit_margin, "rad", range);
      }
    }
    const int body = model.frames()[leg.foot_frame].body;
    Eigen::MatrixXd J(3, model.num_velocities());
    model.PointJacobian(data, body, X_BF[l].translation(), J);
    Eigen::MatrixXd J_leg(3, static_cast<Eigen::Index>(leg.joints.size()));
    for (size_t i = 0; i < leg.joints.size(); ++i)
      J_leg.col(static_cast<Eigen::Index>(i)) = J.col(6 + leg.joints[i]);
    const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(J_leg).singularValues();
    const double ratio = sigma.size() >= 3 && sigma[0] > 0.0 ? sigma[2] / sigma[0] : 0.0;
    lowest(&report.min_reach_ratio, ratio);
    if (ratio < spec.min_reach_ratio) {
      add(l, "foot reach ratio (σ_min / σ_max of its position Jacobian)", ratio,
          ">=", spec.min_reach_ratio, "",
          "the nominal stance is near a singularity (a straight or folded leg, or fewer than "
          "three joints)");
    }
  }

  // Torques: standing, then a push (each leg in turn with its standing normal force and the
  // largest horizontal force along the glide, forward or backward, that the skate's push rows
  // allow with it).
  if (standing) {
    std::vector<Eigen::Vector3d> p_BWi_B;
    for (const LegPlace& p : place) {
      p_BWi_B.push_back(p.has_rolling ? p.p_BWi_B : Eigen::Vector3d(0, 0, ground));
    }
    const std::vector<Eigen::Vector3d> standing_f =
        StandingForces(model, data, p_BWi_B, {0, 0, -9.81});
    // Leg l's joints against `bound` of their effort; `doing` says what the torques are for.
    auto check_effort = [&](int l, const Eigen::VectorXd& tau, const char* quantity, double bound,
                            double* worst, const std::string& doing) {
      for (int j : model.legs()[l].joints) {
        const RobotJoint& joint = model.joints()[j];
        const double fraction = std::abs(tau[j]) / joint.effort;
        highest(worst, fraction);
        if (fraction <= bound) continue;
        char detail[160];
        std::snprintf(detail, sizeof(detail), "%.4g of %.4g N·m %s", std::abs(tau[j]), joint.effort,
                      doing.c_str());
        add(l, "joint '" + joint.name + "' " + quantity + " / effort limit", fraction, "<=", bound,
            "", detail);
      }
    };
    const Eigen::VectorXd tau_stand = JointTorquesForForces(model, q, p_BWi_B, standing_f);
    for (int l = 0; l < n_legs; ++l) {
      check_effort(l, tau_stand, "standing torque", spec.standing_effort_fraction,
                   &report.max_standing_effort_fraction, "to stand");
    }
    ContactConstraintRows rows;
    skate.ComputeConstraintRows(LegPhase::kPush, Eigen::Matrix3d::Identity(), &rows);
    for (int l = 0; l < n_legs; ++l) {
      const double f_n = standing_f[l].z();
      for (double sign : {1.0, -1.0}) {
        // The largest f_t with G (sign f_t, 0, f_n) <= h.
        double f_t = std::numeric_limits<double>::infinity();
        for (int r = 0; r < rows.num_inequalities; ++r) {
          const double g_t = sign * rows.G(r, 0);
          if (g_t > 1e-12) f_t = std::min(f_t, (rows.h[r] - rows.G(r, 2) * f_n) / g_t);
        }
        if (!std::isfinite(f_t) || f_t <= 0.0) continue;  // no push along the glide
        std::vector<Eigen::Vector3d> f = standing_f;
        f[l].x() = sign * f_t;
        char doing[96];
        std::snprintf(doing, sizeof(doing), "to push with %.4g N %s at %.4g N on the claw", f_t,
                      sign > 0 ? "forward" : "backward", f_n);
        check_effort(l, JointTorquesForForces(model, q, p_BWi_B, f), "push torque",
                     spec.push_effort_fraction, &report.max_push_effort_fraction, doing);
      }
    }
  }
  return report;
}

void RequirePhysicalSetup(const ConfiguredRobot& robot) {
  const std::vector<SetupFinding> findings =
      CheckPhysicalSetup(robot.config, *robot.model, *robot.skate).findings;
  if (findings.empty()) return;
  std::string what = "the physical set-up fails " + std::to_string(findings.size()) +
                     " check(s) at the nominal stance (skate check lists them):";
  for (const SetupFinding& f : findings) what += "\n  " + f.ToString();
  throw ConfigError(robot.config.file, findings.front().line, "", what);
}

}  // namespace skate
