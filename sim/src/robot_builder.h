#pragma once
// URDF + skate geometry -> btMultiBody with colliders (there is no URDF importer in Debian's
// Bullet; this follows the path of bullet3's URDF2Bullet.cpp).

#include <memory>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "contact_friction.h"
#include "skate/model/link_collider.h"
#include "skate/model/robot_model.h"
#include "skate/sim/simulator.h"

namespace skate::sim::internal {

// btCollisionObject::getUserIndex2() of every robot collider, to tell them from terrain.
inline constexpr int kRobotColliderTag = 0x5ca7e;

// A skate primitive with a collider, as its own link on the foot's body.
struct SkateLink {
  int leg{0};
  int primitive{0};  // index into SkateGeometry::primitives
  SkatePrimitive::Kind kind{SkatePrimitive::Kind::kSphere};
  int link{0};  // Bullet link index
  double radius{0.0};
  double rolling_resistance{0.0};
  btMultiBodyLinkCollider* collider{nullptr};
  // A lockable wheel's brake (SkatePrimitive::lock_torque > 0): a velocity motor with target 0
  // whose impulse bound is the holding torque times dt, so it only resists the rotation
  // (Coulomb friction on the axle); nullptr when the wheel has no lock.
  btMultiBodyJointMotor* lock{nullptr};
  double lock_torque{0.0};       // N·m
  double lock_engage_time{0.0};  // s
  double lock_level{0.0};        // holding torque / lock_torque now, 0..1
};

struct BuiltRobot {
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> locks;  // lockable wheels' brakes
  // Pose of each Bullet link frame (the body's principal inertia frame K at its COM) in the
  // robot-model body frame it belongs to: index 0 = base, i + 1 = link i. Skate links: in F.
  Eigen::Isometry3d X_BK0{Eigen::Isometry3d::Identity()};
  std::vector<SkateLink> skate_links;
  // The friction frame of each skate collider (its user pointer; contact_friction.h).
  std::vector<std::unique_ptr<ColliderFriction>> friction;
  std::vector<LinkCollider> link_colliders;  // the URDF link colliders (not the skates')
  // Every wheel of each leg (indices into skate_links), in the geometry's order.
  std::vector<std::vector<int>> wheels_of_leg;
  // The wheel carrying each leg's encoder (index into skate_links; SkateGeometry::EncoderWheel),
  // -1 when the leg has none or the robot declares no wheel encoders.
  std::vector<int> encoder_wheel_of_leg;
  double total_mass{0.0};
};

// `rigid_model` is the robot model with only the skates' rigid, collider-free masses (kMount)
// mounted: every primitive with a collider becomes a link of its own (a wheel on its passive
// axle, a blade or claw rigid on the foot) carrying its own mass. Joint i of the model is
// Bullet link i. The URDF collision of each leg's foot-frame link is replaced by the skate's
// colliders. Throws ConfigError.
BuiltRobot BuildRobot(const RobotModel& rigid_model, const SimRobotDescription& robot,
                      const SimOptions& options);

Eigen::Isometry3d ToEigen(const btTransform& X);
btTransform ToBullet(const Eigen::Isometry3d& X);
inline btVector3 ToBullet(const Eigen::Vector3d& v) {
  return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z()));
}
inline Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btQuaternion ToBullet(const Eigen::Matrix3d& R);

}  // namespace skate::sim::internal
