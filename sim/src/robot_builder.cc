#include "robot_builder.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "skate/config/config_error.h"

namespace skate::sim::internal {

Eigen::Isometry3d ToEigen(const btTransform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btMatrix3x3& R = X.getBasis();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = R[r][c];
  }
  out.translation() = ToEigen(X.getOrigin());
  return out;
}

btTransform ToBullet(const Eigen::Isometry3d& X) {
  btMatrix3x3 R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R[r][c] = btScalar(X.linear()(r, c));
  }
  return btTransform(R, ToBullet(Eigen::Vector3d(X.translation())));
}

btQuaternion ToBullet(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w()));
}

namespace {

// A Bullet link frame: the principal inertia frame K of a rigid body at its COM. Bullet takes
// a diagonal inertia only; the URDF's thigh and shank tensors have off-diagonal terms, so the
// frame is rotated onto the tensor's eigenvectors.
struct Principal {
  Eigen::Isometry3d X_BK{Eigen::Isometry3d::Identity()};  // in the body's own frame
  Eigen::Vector3d I_K{Eigen::Vector3d::Zero()};           // diagonal inertia in K
};

Principal Diagonalize(double mass, const Eigen::Vector3d& p_BS, const Eigen::Matrix3d& I_S_B) {
  Principal p;
  p.X_BK.translation() = p_BS;
  if (mass <= 0.0) return p;
  const Eigen::Matrix3d I = 0.5 * (I_S_B + I_S_B.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(I);
  Eigen::Matrix3d R = solver.eigenvectors();
  // Keep the eigenvector order Eigen gives (ascending), but make a proper rotation.
  if (R.determinant() < 0.0) R.col(2) = -R.col(2);
  // An already diagonal tensor keeps its own axes (a blade's x must stay along the blade for
  // the anisotropic friction, which Bullet applies in the collider = link frame).
  const double off = I(0, 1) * I(0, 1) + I(0, 2) * I(0, 2) + I(1, 2) * I(1, 2);
  if (off <= 1e-24 * (I.squaredNorm() + 1e-300)) {
    p.I_K = I.diagonal();
  } else {
    p.X_BK.linear() = R;
    p.I_K = solver.eigenvalues();
  }
  p.I_K = p.I_K.cwiseMax(0.0);
  return p;
}

std::unique_ptr<btCollisionShape> MakeLinkShape(const LinkCollider& c) {
  const Eigen::Vector3d& h = c.half_extents;
  switch (c.kind) {
    case LinkCollider::Kind::kBox:
      return std::make_unique<btBoxShape>(
          btVector3(btScalar(h.x()), btScalar(h.y()), btScalar(h.z())));
    case LinkCollider::Kind::kCylinder:  // URDF cylinders lie along z
      return std::make_unique<btCylinderShapeZ>(
          btVector3(btScalar(h.x()), btScalar(h.y()), btScalar(h.z())));
    case LinkCollider::Kind::kSphere:
      break;
  }
  return std::make_unique<btSphereShape>(btScalar(h.x()));
}

// The blade: the circular segment of its arc (radius R about P's y axis, centre at P's origin)
// below the chord at the blade's height, as a convex hull. The hull's margin lies outside its
// points, so the points sit a margin inside the true surface.
std::unique_ptr<btCollisionShape> MakeBladeShape(const SkatePrimitive& p) {
  constexpr double kBladeHeight = 0.03;  // m, as the blade's inertia in the skate plugin
  constexpr double kMargin = 0.001;
  constexpr int kArcPoints = 41;  // odd: a vertex at the lowest point
  const double R = p.radius;
  const double h = std::min(kBladeHeight, R);
  const double phi_height = std::acos(1.0 - h / R);
  const double phi_length = p.length > 0.0 ? std::asin(std::min(1.0, 0.5 * p.length / R)) : 0.0;
  const double phi_max = std::min(phi_height, phi_length > 0.0 ? phi_length : phi_height);
  const double half_w = std::max(0.5 * p.width - kMargin, 0.25 * p.width);
  const double r = R - kMargin;
  auto hull = std::make_unique<btConvexHullShape>();
  for (int i = 0; i < kArcPoints; ++i) {
    const double phi = -phi_max + 2.0 * phi_max * i / (kArcPoints - 1);
    for (double y : {-half_w, half_w}) {
      hull->addPoint(
          btVector3(btScalar(r * std::sin(phi)), btScalar(y), btScalar(-r * std::cos(phi))), false);
    }
  }
  const double z_top = -R + h - kMargin;
  const double x_top = r * std::sin(phi_max);
  for (double x : {-x_top, x_top}) {
    for (double y : {-half_w, half_w}) {
      hull->addPoint(btVector3(btScalar(x), btScalar(y), btScalar(z_top)), false);
    }
  }
  hull->recalcLocalAabb();
  hull->setMargin(btScalar(kMargin));
  return hull;
}

std::unique_ptr<btCollisionShape> MakeSkateShape(const SkatePrimitive& p) {
  switch (p.kind) {
    case SkatePrimitive::Kind::kWheel: {
      auto wheel = std::make_unique<btCylinderShape>(
          btVector3(btScalar(p.radius), btScalar(p.width / 2), btScalar(p.radius)));
      // Bullet's cylinder keeps its outer size and rounds its edges by the margin; a small one
      // keeps the narrow wheel's rim flat.
      wheel->setMargin(btScalar(std::min(0.001, 0.25 * p.width)));
      return wheel;
    }
    case SkatePrimitive::Kind::kBlade:
      return MakeBladeShape(p);
    case SkatePrimitive::Kind::kClaw:
    case SkatePrimitive::Kind::kSphere:
      return std::make_unique<btSphereShape>(btScalar(p.radius));
    case SkatePrimitive::Kind::kMount:
      break;
  }
  return nullptr;
}

void CheckPrimitive(const std::string& urdf_file, const SkatePrimitive& p) {
  const std::string what = "skate primitive '" + p.name + "'";
  auto fail = [&](const std::string& why) {
    throw ConfigError(urdf_file, 0, "<skate>", what + ": " + why);
  };
  if (!(p.mass >= 0.0) || !std::isfinite(p.mass)) fail("expected a mass >= 0");
  if (!(p.lock_torque >= 0.0) || !std::isfinite(p.lock_torque)) fail("expected lock_torque >= 0");
  if (p.lock_torque > 0.0 && p.kind != SkatePrimitive::Kind::kWheel) {
    fail("expected a lock only on a wheel (a brake on its axle)");
  }
  if (p.lock_torque > 0.0 && !(p.lock_engage_time > 0.0 && std::isfinite(p.lock_engage_time))) {
    fail("expected lock_engage_time > 0 for a lock");
  }
  if (p.kind == SkatePrimitive::Kind::kMount) return;
  if (!(p.radius > 0.0)) fail("expected a radius > 0");
  if (p.kind == SkatePrimitive::Kind::kWheel && !(p.width > 0.0)) fail("expected a width > 0");
  if (p.kind == SkatePrimitive::Kind::kBlade && !(p.width > 0.0)) fail("expected a thickness > 0");
  if (!(p.friction >= 0.0)) fail("expected friction >= 0");
  if ((p.anisotropic_friction.array() < 0.0).any() || (p.anisotropic_friction.array() > 1.0).any())
    fail("expected anisotropic friction scales in [0, 1]");
}

}  // namespace

BuiltRobot BuildRobot(const RobotModel& model, const SimRobotDescription& robot,
                      const SimOptions& options) {
  // The URDF is valid: `model` was built from it (LoadLinkColliders reads its collisions).
  const std::string& file = robot.urdf_file;
  for (const SkatePrimitive& p : robot.skate.primitives) CheckPrimitive(file, p);

  BuiltRobot out;
  const int num_joints = model.num_joints();
  std::vector<const SkatePrimitive*> collider_primitives;
  std::vector<int> collider_primitive_index;
  for (size_t i = 0; i < robot.skate.primitives.size(); ++i) {
    if (robot.skate.primitives[i].kind != SkatePrimitive::Kind::kMount) {
      collider_primitives.push_back(&robot.skate.primitives[i]);
      collider_primitive_index.push_back(static_cast<int>(i));
    }
  }
  const int per_leg = static_cast<int>(collider_primitives.size());
  const bool payload = options.payload.mass > 0.0;
  const int num_links = num_joints + per_leg * model.num_legs() + (payload ? 1 : 0);
  if (!(options.link_mass_scale > 0.0) || !std::isfinite(options.link_mass_scale) ||
      !(options.payload.mass >= 0.0) || !options.payload.p_BP_B.allFinite()) {
    throw std::invalid_argument(
        "SimOptions: expected link_mass_scale > 0 and a finite payload mass >= 0");
  }

  // Model mismatch: every rigid body (skate mounts included) heavier or lighter than the URDF
  // says; the controller's model keeps the URDF's.
  const double scale = options.link_mass_scale;
  std::vector<Principal> principal(model.bodies().size());
  std::vector<double> body_mass(model.bodies().size());
  for (size_t k = 0; k < model.bodies().size(); ++k) {
    const RobotBody& b = model.bodies()[k];
    body_mass[k] = scale * b.mass;
    principal[k] = Diagonalize(body_mass[k], b.p_BkS_Bk, scale * b.I_S_Bk);
  }
  out.X_BK0 = principal[0].X_BK;

  out.body = std::make_unique<btMultiBody>(num_links, btScalar(body_mass[0]),
                                           ToBullet(principal[0].I_K), /*fixedBase=*/false,
                                           /*canSleep=*/false);
  btMultiBody& mb = *out.body;
  out.total_mass = body_mass[0];

  // Joints: Bullet link j = model joint j = body j + 1; parents come first in the model order.
  for (int j = 0; j < num_joints; ++j) {
    const RobotJoint& joint = model.joints()[j];
    const Principal& parent = principal[joint.parent];
    const Principal& child = principal[joint.body];
    const Eigen::Isometry3d X_KpJ = parent.X_BK.inverse() * joint.X_PJ;
    const Eigen::Matrix3d& R_JK = child.X_BK.linear();
    const Eigen::Matrix3d R_KKp = (X_KpJ.linear() * R_JK).transpose();
    const Eigen::Vector3d axis_K = R_JK.transpose() * joint.axis_J;
    const Eigen::Vector3d p_JK_K = R_JK.transpose() * child.X_BK.translation();
    const double mass = body_mass[joint.body];
    mb.setupRevolute(j, btScalar(mass), ToBullet(child.I_K), joint.parent - 1, ToBullet(R_KKp),
                     ToBullet(axis_K), ToBullet(Eigen::Vector3d(X_KpJ.translation())),
                     ToBullet(p_JK_K), /*disableParentCollision=*/true);
    out.total_mass += mass;
  }

  // Skate primitives: each a link of its own on the foot's body, frame = P (the primitive's
  // principal axes, as the plugin gives its inertia in P).
  out.wheels_of_leg.assign(model.num_legs(), {});
  int link = num_joints;
  for (int l = 0; l < model.num_legs(); ++l) {
    const RobotFrame& foot = model.frames()[model.legs()[l].foot_frame];
    const Principal& parent = principal[foot.body];
    for (int c = 0; c < per_leg; ++c, ++link) {
      const SkatePrimitive& p = *collider_primitives[c];
      const Eigen::Isometry3d X_KpP = parent.X_BK.inverse() * foot.X_BkF * p.X_FP;
      const Eigen::Matrix3d R_PKp = X_KpP.linear().transpose();
      const btVector3 inertia = ToBullet(Eigen::Vector3d(p.I_P_P.cwiseMax(0.0)));
      if (p.kind == SkatePrimitive::Kind::kWheel) {
        mb.setupRevolute(link, btScalar(p.mass), inertia, foot.body - 1, ToBullet(R_PKp),
                         btVector3(0, 1, 0), ToBullet(Eigen::Vector3d(X_KpP.translation())),
                         btVector3(0, 0, 0), /*disableParentCollision=*/true);
        out.wheels_of_leg[l].push_back(static_cast<int>(out.skate_links.size()));
      } else {
        mb.setupFixed(link, btScalar(p.mass), inertia, foot.body - 1, ToBullet(R_PKp),
                      ToBullet(Eigen::Vector3d(X_KpP.translation())), btVector3(0, 0, 0));
      }
      out.total_mass += p.mass;
      SkateLink s;
      s.leg = l;
      s.primitive = collider_primitive_index[c];
      s.kind = p.kind;
      s.link = link;
      s.radius = p.radius;
      s.rolling_resistance = p.rolling_resistance;
      s.lock_torque = p.lock_torque;  // only a wheel has one (CheckPrimitive)
      s.lock_engage_time = p.lock_engage_time;
      out.skate_links.push_back(s);
    }
  }
  if (payload) {
    // A solid 0.2 m cube on the torso, centred at p_BP_B: the last link, fixed to the base.
    const double m = options.payload.mass;
    const double i = m * (0.2 * 0.2 + 0.2 * 0.2) / 12.0;
    const Eigen::Vector3d p_K0P_K0 =
        out.X_BK0.linear().transpose() * (options.payload.p_BP_B - out.X_BK0.translation());
    mb.setupFixed(num_links - 1, btScalar(m), btVector3(btScalar(i), btScalar(i), btScalar(i)), -1,
                  btQuaternion::getIdentity(), ToBullet(p_K0P_K0), btVector3(0, 0, 0));
    out.total_mass += m;
  }
  mb.finalizeMultiDof();
  // Bullet's defaults would add drag (0.04) and clamp every coordinate velocity at 100.
  mb.setLinearDamping(0);
  mb.setAngularDamping(0);
  mb.setMaxCoordinateVelocity(btScalar(options.max_coordinate_velocity));
  mb.setHasSelfCollision(options.self_collision);
  mb.setUseGyroTerm(true);

  // Robot link colliders from the URDF's collision primitives, foot links excepted (the skate
  // replaces the foot sphere).
  std::set<std::string> foot_links;
  for (const LegConfig& leg : robot.legs) foot_links.insert(leg.foot_frame);
  out.link_colliders = LoadLinkColliders(file, model, foot_links);
  std::vector<std::unique_ptr<btCompoundShape>> compounds(model.bodies().size());
  for (const LinkCollider& c : out.link_colliders) {
    auto& compound = compounds[c.body];
    if (!compound) compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
    const Eigen::Isometry3d X_KC = principal[c.body].X_BK.inverse() * c.X_BkL * c.X_LC;
    out.shapes.push_back(MakeLinkShape(c));
    compound->addChildShape(ToBullet(X_KC), out.shapes.back().get());
  }
  for (size_t k = 0; k < compounds.size(); ++k) {
    if (!compounds[k]) continue;
    const int link_index = static_cast<int>(k) - 1;
    auto collider = std::make_unique<btMultiBodyLinkCollider>(&mb, link_index);
    collider->setCollisionShape(compounds[k].get());
    collider->setFriction(btScalar(options.body_friction));
    collider->setRestitution(0);
    collider->setUserIndex(-1);
    collider->setUserIndex2(kRobotColliderTag);
    if (link_index < 0) {
      mb.setBaseCollider(collider.get());
    } else {
      mb.getLink(link_index).m_collider = collider.get();
    }
    out.colliders.push_back(std::move(collider));
    out.shapes.push_back(std::move(compounds[k]));
  }
  // Each leg's nominal foot x in B (primitives on one end only: SkatePrimitive::CarriedBy), and
  // the wheel carrying its encoder.
  std::vector<double> foot_x(static_cast<size_t>(model.num_legs()), 0.0);
  out.encoder_wheel_of_leg.assign(static_cast<size_t>(model.num_legs()), -1);
  {
    RobotData data = model.MakeData();
    model.UpdateKinematics(Eigen::Isometry3d::Identity(), model.NominalJointPositions(), &data);
    for (int l = 0; l < model.num_legs(); ++l) {
      const Eigen::Vector3d p_BF_B =
          model.FramePose(data, model.legs()[l].foot_frame).translation();
      foot_x[static_cast<size_t>(l)] = p_BF_B.x();
      if (!options.sensors.wheel_encoders.present) continue;
      int primitive = -1;
      try {
        primitive = robot.skate.EncoderWheel(p_BF_B, model.legs()[l].name);
      } catch (const std::invalid_argument& e) {
        throw ConfigError(robot.config_file.empty() ? robot.urdf_file : robot.config_file,
                          robot.skate_line, "<skate>", e.what());
      }
      for (int s : out.wheels_of_leg[static_cast<size_t>(l)]) {
        if (out.skate_links[static_cast<size_t>(s)].primitive == primitive) {
          out.encoder_wheel_of_leg[static_cast<size_t>(l)] = s;
        }
      }
    }
  }
  for (size_t s = 0; s < out.skate_links.size(); ++s) {
    SkateLink& sl = out.skate_links[s];
    const SkatePrimitive& p = robot.skate.primitives[sl.primitive];
    // Not on this leg's end: the link stays (every leg has the same links), without collider.
    if (!p.CarriedBy(foot_x[static_cast<size_t>(sl.leg)])) continue;
    out.shapes.push_back(MakeSkateShape(p));
    auto collider = std::make_unique<btMultiBodyLinkCollider>(&mb, sl.link);
    collider->setCollisionShape(out.shapes.back().get());
    collider->setFriction(btScalar(p.friction));
    collider->setRestitution(0);
    // The friction frame of its contacts (ContactFrictionSolver), in the collider frame = P.
    auto friction = std::make_unique<ColliderFriction>();
    friction->factors = p.anisotropic_friction;
    friction->frame = p.kind == SkatePrimitive::Kind::kWheel ? ColliderFriction::Frame::kWheel
                      : p.anisotropic_friction != Eigen::Vector3d::Ones()
                          ? ColliderFriction::Frame::kBlade
                          : ColliderFriction::Frame::kIsotropic;
    collider->setUserPointer(friction.get());
    out.friction.push_back(std::move(friction));
    collider->setUserIndex(static_cast<int>(s));
    collider->setUserIndex2(kRobotColliderTag);
    mb.getLink(sl.link).m_collider = collider.get();
    sl.collider = collider.get();
    out.colliders.push_back(std::move(collider));
  }

  // Joint limits: one constraint per limited joint (Bullet has no limits otherwise).
  for (int j = 0; j < num_joints; ++j) {
    const RobotJoint& joint = model.joints()[j];
    if (joint.lower > -1e8 && joint.upper < 1e8) {
      out.limits.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(
          &mb, j, btScalar(joint.lower), btScalar(joint.upper)));
    }
  }
  // Wheel locks (after finalizeMultiDof: a constraint sizes its Jacobians from the body's DOFs),
  // released at start: no impulse until asked to lock.
  for (SkateLink& s : out.skate_links) {
    if (s.lock_torque <= 0.0) continue;
    out.locks.push_back(
        std::make_unique<btMultiBodyJointMotor>(&mb, s.link, btScalar(0), btScalar(0)));
    s.lock = out.locks.back().get();
  }
  return out;
}

}  // namespace skate::sim::internal
