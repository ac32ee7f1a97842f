// The simulator's step, contacts, sensors and ground truth (skate/sim/simulator.h). Over 500
// lines by choice: one class whose Bullet set-up, stepping and contact read-out share the
// world's state; robot building and terrain are their own files (robot_builder.cc, terrain.cc).
#include "skate/sim/simulator.h"

#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "robot_builder.h"
#include "skate/config/config_error.h"
#include "skate/robot_setup.h"
#include "terrain.h"

namespace skate::sim {

SimRobotDescription SimRobotDescription::FromConfig(const RobotConfig& config,
                                                    const SkateGeometry& skate) {
  return SimRobotDescription{config.urdf_file,           config.legs,   skate, config.file,
                             config.skate.params.line(), config.payload};
}

namespace {

using internal::ToBullet;
using internal::ToEigen;

// The friction of a contact pair is the lesser of the two surfaces' coefficients: each names
// the most its material supports (a skate's claw 0.8 on a 0.8 floor is 0.8, a blade's 0.3
// sideways stays 0.3, any skate on a μ 0.15 floor gets 0.15). Bullet's default multiplies them,
// which would turn the frozen 0.8 / 0.8 pair into 0.64.
btScalar MinFriction(const btCollisionObject* a, const btCollisionObject* b) {
  return std::min(a->getFriction(), b->getFriction());
}
btScalar ZeroRestitution(const btCollisionObject*, const btCollisionObject*) { return 0; }

// The skate's rigid mounts only: its other primitives are links of their own in Bullet.
SkateGeometry RigidMounts(const SkateGeometry& skate) {
  SkateGeometry mounts;
  for (const SkatePrimitive& p : skate.primitives) {
    if (p.kind == SkatePrimitive::Kind::kMount) mounts.primitives.push_back(p);
  }
  return mounts;
}

}  // namespace

struct Simulator::Impl {
  Impl()
      : dispatcher(&collision_configuration),
        world(&dispatcher, &broadphase, &solver, &collision_configuration) {}
  ~Impl() {
    // Bullet's world touches its objects when it dies: take them out first.
    for (auto& c : robot.limits) world.removeMultiBodyConstraint(c.get());
    for (auto& c : robot.locks) world.removeMultiBodyConstraint(c.get());
    if (robot.body) world.removeMultiBody(robot.body.get());
    for (auto& c : robot.colliders) world.removeCollisionObject(c.get());
    for (auto& o : terrain.objects) world.removeCollisionObject(o.get());
  }

  btDefaultCollisionConfiguration collision_configuration;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  internal::ContactFrictionSolver solver;  // friction in each contact's own frame
  btMultiBodyDynamicsWorld world;
  internal::BuiltRobot robot;
  internal::BuiltTerrain terrain;
  Eigen::Vector3d g_I{0.0, 0.0, -9.81};

  // Per-step workspace, sized once.
  btAlignedObjectArray<btQuaternion> world_to_local;  // per link + 1 (0 = base)
  btAlignedObjectArray<btVector3> local_origin;       // link COM in I
  std::vector<btVector3> omega_local, vel_local;      // per link + 1, in the link frame
  std::vector<double> link_mass;                      // per link + 1
  std::vector<ActuatorLimits> limits;                 // per joint
  std::vector<double> damping;                        // per joint
  std::vector<double> skate_normal_force;             // per skate link, last step
  // The drives: commands in flight (the bus latency) and each drive's output torque (its lag).
  std::vector<JointCommand> commands;      // ring, sized once
  std::vector<std::int64_t> command_step;  // the physics step each was set at, -1: empty
  int newest_command{-1};
  Eigen::VectorXd tau_drive;  // N·m, per joint
  double drive_lag{1.0};      // the torque loop's first-order step response over one step
  Eigen::Vector3d v_IB_I_previous{Eigen::Vector3d::Zero()};

  btMultiBody& mb() { return *robot.body; }
  const btMultiBody& mb() const { return *robot.body; }
  Eigen::Matrix3d R_IK(int index) const {  // index 0 = base, i + 1 = link i
    const btQuaternion q = world_to_local[index].inverse();
    return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  }
  Eigen::Vector3d WorldAngularVelocity(int index) const {
    return ToEigen(quatRotate(world_to_local[index].inverse(), omega_local[index]));
  }
  Eigen::Vector3d WorldComVelocity(int index) const {
    return ToEigen(quatRotate(world_to_local[index].inverse(), vel_local[index]));
  }
  void UpdateKinematics() {
    mb().forwardKinematics(world_to_local, local_origin);
    mb().compTreeLinkVelocities(omega_local.data(), vel_local.data());
  }
};

Simulator::Simulator(const SimRobotDescription& robot, const WorldDescription& world,
                     const SimOptions& options)
    : options_(options), impl_(std::make_unique<Impl>()) {
  if (!(options.physics_hz > 0.0) || !std::isfinite(options.physics_hz)) {
    throw std::invalid_argument("SimOptions::physics_hz must be positive");
  }
  dt_ = 1.0 / options.physics_hz;
  model_ = std::make_unique<RobotModel>(RobotModel::FromUrdf(
      robot.urdf_file, robot.legs, ModelMasses(robot.skate, robot.legs, robot.payload)));
  const RobotModel rigid_model =
      RobotModel::FromUrdf(robot.urdf_file, robot.legs,
                           ModelMasses(RigidMounts(robot.skate), robot.legs, robot.payload));

  gCalculateCombinedFrictionCallback = &MinFriction;
  gCalculateCombinedRestitutionCallback = &ZeroRestitution;

  skate_primitives_ = robot.skate.primitives;
  Impl& m = *impl_;
  m.robot = internal::BuildRobot(rigid_model, robot, options);
  m.terrain = internal::BuildTerrain(world);
  m.g_I = world.g_I;

  btMultiBodyDynamicsWorld& w = m.world;
  w.setGravity(ToBullet(world.g_I));
  btContactSolverInfo& si = w.getSolverInfo();
  si.m_numIterations = world.solver.iterations;
  si.m_erp2 = btScalar(world.solver.contact_erp);
  si.m_erp = btScalar(world.solver.joint_erp);
  si.m_frictionERP = btScalar(world.solver.friction_erp);
  si.m_globalCfm = btScalar(world.solver.cfm);
  si.m_restitution = 0;
  si.m_timeStep = btScalar(dt_);
  // Two independent friction rows per contact, in the contact's own frame (the robot's contacts
  // are ContactFrictionSolver's: along/across a wheel's rim or a blade, the slip direction of
  // a sphere or claw). The implicit cone would let a gliding blade's tiny along-row take the
  // whole friction budget (measured: a blade sliding sideways kept 1.15 of 2 m/s after 1 s).
  si.m_solverMode = SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_DISABLE_IMPLICIT_CONE_FRICTION |
                    SOLVER_SIMD | (world.solver.warmstart ? SOLVER_USE_WARMSTARTING : 0);
  m.solver.Configure(internal::kRobotColliderTag, options.friction_scale);

  for (auto& o : m.terrain.objects) {
    w.addCollisionObject(o.get(), btBroadphaseProxy::StaticFilter,
                         btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  }
  // Robot colliders with the default filter against everything: the collision-object defaults
  // would let a link fall through a static plane.
  for (auto& c : m.robot.colliders) {
    w.addCollisionObject(c.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
  }
  w.addMultiBody(m.robot.body.get());
  for (auto& c : m.robot.limits) w.addMultiBodyConstraint(c.get());
  for (auto& c : m.robot.locks) w.addMultiBodyConstraint(c.get());

  const int n_links = m.mb().getNumLinks();
  m.omega_local.assign(n_links + 1, btVector3(0, 0, 0));
  m.vel_local.assign(n_links + 1, btVector3(0, 0, 0));
  m.world_to_local.resize(n_links + 1);
  m.local_origin.resize(n_links + 1);
  m.link_mass.resize(n_links + 1);
  m.link_mass[0] = m.mb().getBaseMass();
  for (int i = 0; i < n_links; ++i) m.link_mass[i + 1] = m.mb().getLinkMass(i);
  for (const RobotJoint& j : model_->joints()) {
    m.limits.push_back({j.effort, j.velocity, options.actuator_knee_fraction});
    m.damping.push_back(j.damping);
  }
  m.skate_normal_force.assign(m.robot.skate_links.size(), 0.0);

  const int n = model_->num_joints();
  command_.SizeFor(n);
  for (JointMode& mode : command_.mode) mode = JointMode::kOff;
  GroundTruth& gt = ground_truth_;
  gt.q.setZero(n);
  gt.qd.setZero(n);
  gt.tau_commanded.setZero(n);
  gt.tau_applied.setZero(n);
  gt.wheel_qd.setZero(model_->num_legs());
  gt.legs.resize(model_->num_legs());
  for (LegGroundTruth& leg : gt.legs) {
    leg.primitives.resize(robot.skate.primitives.size());
    for (size_t p = 0; p < robot.skate.primitives.size(); ++p) {
      leg.primitives[p].kind = robot.skate.primitives[p].kind;
    }
  }
  velocity_monitor_.limit = options.max_coordinate_velocity;

  // The drives: a latency of L steps needs the commands of the last L + 1 steps at most.
  const int in_flight = (options.actuators.ideal ? 0 : options.actuators.command_latency_steps) + 2;
  m.commands.assign(static_cast<size_t>(in_flight), command_);
  m.command_step.assign(static_cast<size_t>(in_flight), -1);
  m.tau_drive.setZero(n);
  const ActuatorSpec& drive = options.actuators;
  m.drive_lag = drive.ideal || drive.torque_time_constant <= 0.0
                    ? 1.0
                    : 1.0 - std::exp(-dt_ / drive.torque_time_constant);
  gt.wheel_q.setZero(model_->num_legs());
  gt.wheel_lock.setZero(model_->num_legs());
  sensor_truth_.q.setZero(n);
  sensor_truth_.tau.setZero(n);

  SetInitialState(NominalStance(0.0));
}

Simulator::~Simulator() = default;

double Simulator::total_mass() const { return impl_->robot.total_mass; }

double Simulator::StandingBaseHeight(const Eigen::VectorXd& q) const {
  RobotData data = model_->MakeData();
  model_->UpdateKinematics(Eigen::Isometry3d::Identity(), q, &data);
  // The lowest point of every collider on a horizontal ground: each skate primitive (claws
  // included: a claw set below its wheel starts on the ground, not in it) and each URDF link
  // collider (a torso or knee lower than the skates starts on the ground too).
  double lowest = 0.0;
  bool any = false;
  auto take = [&](double z) {
    lowest = any ? std::min(lowest, z) : z;
    any = true;
  };
  for (const internal::SkateLink& s : impl_->robot.skate_links) {
    if (s.collider == nullptr) continue;  // a primitive on the other end of this leg
    const SkatePrimitive& p = skate_primitives_[s.primitive];
    const Eigen::Isometry3d X_BP =
        model_->FramePose(data, model_->legs()[s.leg].foot_frame) * p.X_FP;
    take(p.LowestZ(X_BP));
  }
  for (const LinkCollider& shape : impl_->robot.link_colliders) {
    take(shape.LowestZ(data.X_IBk[static_cast<size_t>(shape.body)]));
  }
  return any ? -lowest : 0.0;
}

namespace {

// The lowest world z of a collision shape at X_IS (compounds: of their children).
double LowestPoint(const btCollisionShape& shape, const btTransform& X_IS) {
  if (shape.isCompound()) {
    const auto& compound = static_cast<const btCompoundShape&>(shape);
    double lowest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < compound.getNumChildShapes(); ++i) {
      lowest = std::min(
          lowest, LowestPoint(*compound.getChildShape(i), X_IS * compound.getChildTransform(i)));
    }
    return lowest;
  }
  if (!shape.isConvex()) return std::numeric_limits<double>::infinity();
  const btVector3 down_S = X_IS.getBasis().transpose() * btVector3(0, 0, -1);
  const btVector3 p_S = static_cast<const btConvexShape&>(shape).localGetSupportingVertex(down_S);
  return (X_IS * p_S).z();
}

}  // namespace

double Simulator::LowestColliderZ() const {
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& c : impl_->robot.colliders) {
    lowest = std::min(lowest, LowestPoint(*c->getCollisionShape(), c->getWorldTransform()));
  }
  return lowest;
}

InitialState Simulator::NominalStance(double clearance, const Eigen::Vector2d& xy,
                                      double yaw) const {
  InitialState s;
  s.q = model_->NominalJointPositions();
  const Eigen::Matrix3d R_yaw = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  double ground = 0.0;
  Eigen::Vector3d n_I = Eigen::Vector3d::UnitZ();
  if (!TerrainBelow(xy, &ground, &n_I)) {
    ground = 0.0;
    n_I = Eigen::Vector3d::UnitZ();
  }
  // On a slope: when the base and every foot are above one tilted plane, the robot stands on
  // it, its torso aligned with the plane (StandingBaseHeight along the normal), as a robot set
  // down on a hillside does. Anywhere else (flat ground, a step, bumps) it stands level.
  const double h = StandingBaseHeight(s.q) + clearance;
  bool on_slope = n_I.z() < 1.0 - 1e-9;
  if (on_slope) {
    RobotData data = model_->MakeData();
    model_->UpdateKinematics(Eigen::Isometry3d::Identity(), s.q, &data);
    const Eigen::Vector3d p_ground_I(xy.x(), xy.y(), ground);
    for (const RobotLeg& leg : model_->legs()) {
      const Eigen::Vector3d p_BF_I = R_yaw * model_->FramePose(data, leg.foot_frame).translation();
      double z = 0.0;
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      const Eigen::Vector2d foot_xy = xy + p_BF_I.head<2>();
      // Within 1 mm and 1 mrad: the ray test's hit is single precision over its 2 km.
      if (!TerrainBelow(foot_xy, &z, &n) || (n - n_I).norm() > 1e-3 ||
          std::abs(n_I.dot(Eigen::Vector3d(foot_xy.x(), foot_xy.y(), z) - p_ground_I)) > 1e-3) {
        on_slope = false;
        break;
      }
    }
  }
  if (on_slope) {
    const Eigen::Matrix3d R_tilt =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), n_I).toRotationMatrix();
    s.q_IB = Eigen::Quaterniond(R_tilt * R_yaw);
    s.p_IB_I = Eigen::Vector3d(xy.x(), xy.y(), ground) + h * n_I;
  } else {
    s.q_IB = Eigen::Quaterniond(R_yaw);
    s.p_IB_I = Eigen::Vector3d(xy.x(), xy.y(), ground + h);
  }
  return s;
}

bool Simulator::TerrainBelow(const Eigen::Vector2d& xy, double* z, Eigen::Vector3d* n_I) const {
  const btVector3 from(btScalar(xy.x()), btScalar(xy.y()), btScalar(1e3));
  const btVector3 to(btScalar(xy.x()), btScalar(xy.y()), btScalar(-1e3));
  btCollisionWorld::ClosestRayResultCallback ray(from, to);
  // Static terrain only: the robot's colliders are in the default group.
  ray.m_collisionFilterGroup = btBroadphaseProxy::DefaultFilter;
  ray.m_collisionFilterMask = btBroadphaseProxy::StaticFilter;
  impl_->world.rayTest(from, to, ray);
  if (!ray.hasHit()) return false;
  *z = ray.m_hitPointWorld.z();
  *n_I = ToEigen(ray.m_hitNormalWorld).normalized();
  return true;
}

void Simulator::SetInitialState(const InitialState& state) {
  if (started_) {
    throw std::logic_error(
        "Simulator::SetInitialState after the first Step: nothing but gravity, contacts and "
        "joint torques may move the robot once it runs");
  }
  Impl& m = *impl_;
  btMultiBody& mb = m.mb();
  const int n = model_->num_joints();
  const Eigen::VectorXd q = state.q.size() == 0 ? model_->NominalJointPositions() : state.q;
  const Eigen::VectorXd qd = state.qd.size() == 0 ? Eigen::VectorXd::Zero(n) : state.qd;
  if (q.size() != n || qd.size() != n) {
    throw std::invalid_argument("InitialState: q and qd must have num_joints() entries");
  }
  Eigen::Isometry3d X_IB = Eigen::Isometry3d::Identity();
  X_IB.linear() = state.q_IB.normalized().toRotationMatrix();
  X_IB.translation() = state.p_IB_I;
  const Eigen::Isometry3d X_IK0 = X_IB * m.robot.X_BK0;
  mb.setBasePos(ToBullet(Eigen::Vector3d(X_IK0.translation())));
  mb.setWorldToBaseRot(ToBullet(Eigen::Matrix3d(X_IK0.linear().transpose())));
  const Eigen::Vector3d p_BK0_I = X_IK0.translation() - X_IB.translation();
  mb.setBaseVel(ToBullet(Eigen::Vector3d(state.v_IB_I + state.w_IB_I.cross(p_BK0_I))));
  mb.setBaseOmega(ToBullet(state.w_IB_I));
  for (int j = 0; j < n; ++j) {
    mb.setJointPos(j, btScalar(q[j]));
    mb.setJointVel(j, btScalar(qd[j]));
  }
  for (const internal::SkateLink& s : m.robot.skate_links) {
    if (s.kind == SkatePrimitive::Kind::kWheel) {
      mb.setJointPos(s.link, 0);
      mb.setJointVel(s.link, 0);
    }
  }
  m.UpdateKinematics();
  if (state.roll_wheels) {
    // Spin each wheel so that its lowest point (on horizontal ground) does not slide along the
    // rolling direction t = a × d (a the axle, d the up-direction in the wheel plane).
    for (const internal::SkateLink& s : m.robot.skate_links) {
      if (s.kind != SkatePrimitive::Kind::kWheel) continue;
      const Eigen::Vector3d a = m.R_IK(s.link + 1).col(1);
      const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
      Eigen::Vector3d d = up - up.dot(a) * a;
      if (d.norm() < 1e-6) continue;
      d.normalize();
      const Eigen::Vector3d t = a.cross(d);
      const Eigen::Vector3d v_c = m.WorldComVelocity(s.link + 1);
      const Eigen::Vector3d w_c = m.WorldAngularVelocity(s.link + 1);
      mb.setJointVel(s.link, btScalar(t.dot(v_c - s.radius * w_c.cross(d)) / s.radius));
    }
    m.UpdateKinematics();
  }
  btAlignedObjectArray<btQuaternion> w2l;
  btAlignedObjectArray<btVector3> origin;
  mb.updateCollisionObjectWorldTransforms(w2l, origin);
  std::fill(m.skate_normal_force.begin(), m.skate_normal_force.end(), 0.0);
  UpdateGroundTruth();
  m.v_IB_I_previous = ground_truth_.v_IB_I;
  ground_truth_.a_IB_I.setZero();
  // The sensors start with this state (the same seed gives the same per-run draws).
  std::uint32_t wheel_legs = 0;
  for (int l = 0; l < model_->num_legs(); ++l) {
    if (m.robot.encoder_wheel_of_leg[l] >= 0) wheel_legs |= 1u << l;
  }
  sensors_ = std::make_unique<SensorModel>(options_.sensors, n, model_->num_legs(), wheel_legs, dt_,
                                           options_.seed);
  RecordSensorTruth();
}

void Simulator::RecordSensorTruth() {
  const GroundTruth& gt = ground_truth_;
  SensorTruth& t = sensor_truth_;
  const Eigen::Matrix3d R_BI = gt.q_IB.toRotationMatrix().transpose();
  t.time = gt.time;
  t.q_IB = gt.q_IB;
  t.w_IB_B = R_BI * gt.w_IB_I;
  t.f_B = R_BI * (gt.a_IB_I - impl_->g_I);
  t.q.head(gt.q.size()) = gt.q;
  t.tau.head(gt.tau_applied.size()) = gt.tau_applied;
  for (int l = 0; l < gt.wheel_q.size(); ++l) t.wheel_q[static_cast<size_t>(l)] = gt.wheel_q[l];
  sensors_->Record(t);
}

void Simulator::SetCommand(const JointCommand& command) {
  const auto n = static_cast<size_t>(model_->num_joints());
  if (command.mode.size() != n || static_cast<size_t>(command.tau_ff.size()) != n ||
      static_cast<size_t>(command.q_d.size()) != n ||
      static_cast<size_t>(command.qd_d.size()) != n ||
      static_cast<size_t>(command.kp.size()) != n || static_cast<size_t>(command.kd.size()) != n) {
    throw std::invalid_argument(
        "Simulator::SetCommand: every vector must have num_joints() entries");
  }
  // Into the bus: the drives see it `command_latency_steps` physics steps from now.
  Impl& m = *impl_;
  const int slot = (m.newest_command + 1) % static_cast<int>(m.commands.size());
  JointCommand& c = m.commands[static_cast<size_t>(slot)];
  c.step = command.step;
  std::copy(command.mode.begin(), command.mode.end(), c.mode.begin());
  c.tau_ff = command.tau_ff;
  c.q_d = command.q_d;
  c.qd_d = command.qd_d;
  c.kp = command.kp;
  c.kd = command.kd;
  c.wheel_lock = command.wheel_lock;
  m.command_step[static_cast<size_t>(slot)] = ground_truth_.step;
  m.newest_command = slot;
}

void Simulator::Step() {
  started_ = true;
  Impl& m = *impl_;
  btMultiBody& mb = m.mb();
  GroundTruth& gt = ground_truth_;
  const int n = model_->num_joints();

  // The drives (skate/config/sensor_spec.h, ActuatorSpec): the newest command that has crossed
  // the bus, PD at physics rate on it, the torque loop's first-order lag, then the torque-speed
  // curve. The joint's own losses — viscous damping (URDF <dynamics damping>) and Coulomb
  // friction — act at the joint, outside the drive's output torque.
  const ActuatorSpec& drive = options_.actuators;
  const int latency = drive.ideal ? 0 : drive.command_latency_steps;
  const JointCommand* held = &command_;  // kOff everywhere until a command arrives
  for (size_t k = 0; k < m.commands.size(); ++k) {
    const int slot =
        (m.newest_command - static_cast<int>(k) + static_cast<int>(m.commands.size())) %
        static_cast<int>(m.commands.size());
    if (m.newest_command < 0 || m.command_step[static_cast<size_t>(slot)] < 0) break;
    if (m.command_step[static_cast<size_t>(slot)] + latency <= gt.step) {
      held = &m.commands[static_cast<size_t>(slot)];
      break;
    }
  }
  const double lag = m.drive_lag;
  const double coulomb = drive.ideal ? 0.0 : drive.coulomb_friction;
  for (int j = 0; j < n; ++j) {
    const double q = mb.getJointPos(j);
    const double qd = mb.getJointVel(j);
    const double tau = CommandedTorque(held->mode[j], held->tau_ff[j], held->q_d[j], held->qd_d[j],
                                       held->kp[j], held->kd[j], q, qd);
    if (!std::isfinite(held->tau_ff[j] + held->q_d[j] + held->qd_d[j] + held->kp[j] +
                       held->kd[j]) &&
        held->mode[j] != JointMode::kOff) {
      ++non_finite_commands_;
    }
    m.tau_drive[j] += lag * (tau - m.tau_drive[j]);
    const double tau_applied = SaturateTorque(m.tau_drive[j], qd, m.limits[j]);
    m.tau_drive[j] = tau_applied;  // a saturated drive does not wind up
    gt.tau_commanded[j] = tau;
    gt.tau_applied[j] = tau_applied;
    gt.positive_work += std::max(tau_applied * qd, 0.0) * dt_;
    const double friction = -coulomb * std::clamp(qd / drive.friction_velocity, -1.0, 1.0);
    mb.addJointTorque(j, btScalar(tau_applied - m.damping[j] * qd + friction));
  }

  // Rolling resistance: the ground's normal force N acts c_rr·r ahead of a rolling wheel's
  // lowest point, a moment c_rr·N·r about the axle against the rolling. N is last step's
  // contact normal force on the wheel (one step lag, 0.8 ms); below the smoothing rate the
  // moment fades linearly so it never reverses a wheel.
  for (size_t s = 0; s < m.robot.skate_links.size(); ++s) {
    const internal::SkateLink& sl = m.robot.skate_links[s];
    if (sl.kind != SkatePrimitive::Kind::kWheel || sl.rolling_resistance <= 0.0) continue;
    const double normal = m.skate_normal_force[s];
    if (normal <= 0.0) continue;
    const Eigen::Vector3d a = m.R_IK(sl.link + 1).col(1);
    const double w_roll = m.WorldAngularVelocity(sl.link + 1).dot(a);
    const double fade = std::clamp(w_roll / options_.rolling_resistance_smoothing, -1.0, 1.0);
    const double moment = -sl.rolling_resistance * normal * sl.radius * fade;
    mb.addLinkTorque(sl.link, ToBullet(Eigen::Vector3d(moment * a)));
  }

  // Wheel locks, asked by the held command like the drives (the same bus latency): each lock's
  // holding torque moves towards its bound (locked) or zero at the rate its engage time gives;
  // its motor may apply at most that torque for this step, against the wheel's rotation only
  // (target rate 0).
  for (internal::SkateLink& sl : m.robot.skate_links) {
    if (sl.lock == nullptr) continue;
    const double target = ((held->wheel_lock >> sl.leg) & 1u) != 0 ? 1.0 : 0.0;
    const double rate = dt_ / sl.lock_engage_time;
    sl.lock_level += std::clamp(target - sl.lock_level, -rate, rate);
    sl.lock->setMaxAppliedImpulse(btScalar(sl.lock_level * sl.lock_torque * dt_));
  }

  // Exactly one internal step of dt (maxSubSteps = 0): fixed-step accumulation could take 0
  // or 2 substeps.
  m.world.stepSimulation(btScalar(dt_), 0);

  m.UpdateKinematics();
  ++gt.step;
  gt.time = static_cast<double>(gt.step) * dt_;
  ReadContacts();
  UpdateGroundTruth();
  gt.a_IB_I = (gt.v_IB_I - m.v_IB_I_previous) / dt_;
  m.v_IB_I_previous = gt.v_IB_I;
  RecordSensorTruth();

  const btScalar* u = mb.getVelocityVector();
  double max_u = 0.0;
  for (int i = 0; i < 6 + mb.getNumDofs(); ++i) max_u = std::max(max_u, double(std::abs(u[i])));
  velocity_monitor_.max_abs_seen = std::max(velocity_monitor_.max_abs_seen, max_u);
  if (max_u > 0.5 * velocity_monitor_.limit) ++velocity_monitor_.near_limit_steps;
}

void Simulator::ReadContacts() {
  Impl& m = *impl_;
  GroundTruth& gt = ground_truth_;
  gt.f_contact_I.setZero();
  for (LegGroundTruth& leg : gt.legs) {
    leg.in_contact = false;
    leg.f_I.setZero();
    for (PrimitiveContact& p : leg.primitives) {
      p.in_contact = false;
      p.f_I.setZero();
      p.f_normal = 0.0;
      p.n_I = Eigen::Vector3d::UnitZ();
      p.p_I.setZero();
    }
  }
  std::fill(m.skate_normal_force.begin(), m.skate_normal_force.end(), 0.0);
  // Accumulate n·N and p·N in the outputs, normalised below.
  const double inv_dt = 1.0 / dt_;
  const int num_manifolds = m.dispatcher.getNumManifolds();
  for (int i = 0; i < num_manifolds; ++i) {
    const btPersistentManifold* manifold = m.dispatcher.getManifoldByIndexInternal(i);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    const bool a_robot = a->getUserIndex2() == internal::kRobotColliderTag;
    const bool b_robot = b->getUserIndex2() == internal::kRobotColliderTag;
    if (a_robot == b_robot) continue;  // terrain-terrain, or self contact (off)
    const btCollisionObject* robot_object = a_robot ? a : b;
    // The solver pushes body 0 along +normal (the normal on B points towards A) and along
    // +friction directions; body 1 gets the opposite.
    const double sign = a_robot ? 1.0 : -1.0;
    const int skate = robot_object->getUserIndex();
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& cp = manifold->getContactPoint(c);
      const Eigen::Vector3d n_I = ToEigen(cp.m_normalWorldOnB);
      const Eigen::Vector3d f_I = sign * inv_dt *
                                  (cp.m_appliedImpulse * n_I +
                                   cp.m_appliedImpulseLateral1 * ToEigen(cp.m_lateralFrictionDir1) +
                                   cp.m_appliedImpulseLateral2 * ToEigen(cp.m_lateralFrictionDir2));
      gt.f_contact_I += f_I;
      if (skate < 0) continue;
      const internal::SkateLink& sl = m.robot.skate_links[skate];
      const double normal = cp.m_appliedImpulse * inv_dt;
      m.skate_normal_force[skate] += normal;
      PrimitiveContact& p = gt.legs[sl.leg].primitives[sl.primitive];
      if (p.f_normal == 0.0) p.n_I.setZero();
      p.f_I += f_I;
      p.f_normal += normal;
      p.n_I += normal * sign * n_I;
      p.p_I += normal * ToEigen(cp.getPositionWorldOnB());
    }
  }
  for (LegGroundTruth& leg : gt.legs) {
    for (PrimitiveContact& p : leg.primitives) {
      if (p.f_normal > 0.0) {
        p.p_I /= p.f_normal;
        if (p.n_I.norm() > 0.0) p.n_I.normalize();
      } else {
        p.n_I = Eigen::Vector3d::UnitZ();
      }
      p.in_contact = p.f_normal > options_.contact_force_threshold;
      leg.f_I += p.f_I;
      leg.in_contact = leg.in_contact || p.in_contact;
    }
  }
}

void Simulator::UpdateGroundTruth() {
  Impl& m = *impl_;
  const btMultiBody& mb = m.mb();
  GroundTruth& gt = ground_truth_;
  Eigen::Isometry3d X_IK0 = Eigen::Isometry3d::Identity();
  X_IK0.linear() = m.R_IK(0);
  X_IK0.translation() = ToEigen(mb.getBasePos());
  const Eigen::Isometry3d X_IB = X_IK0 * m.robot.X_BK0.inverse();
  gt.p_IB_I = X_IB.translation();
  gt.q_IB = Eigen::Quaterniond(X_IB.linear()).normalized();
  gt.w_IB_I = ToEigen(mb.getBaseOmega());
  gt.v_IB_I = ToEigen(mb.getBaseVel()) + gt.w_IB_I.cross(gt.p_IB_I - X_IK0.translation());
  const int n = model_->num_joints();
  for (int j = 0; j < n; ++j) {
    gt.q[j] = mb.getJointPos(j);
    gt.qd[j] = mb.getJointVel(j);
  }
  for (int l = 0; l < model_->num_legs(); ++l) {
    const std::vector<int>& wheels = m.robot.wheels_of_leg[l];
    const int w = m.robot.encoder_wheel_of_leg[l];  // the encoder's
    gt.wheel_q[l] = w < 0 ? 0.0 : mb.getJointPos(m.robot.skate_links[w].link);
    gt.wheel_lock[l] = 0.0;
    for (int s : wheels) {
      const internal::SkateLink& sl = m.robot.skate_links[static_cast<size_t>(s)];
      gt.wheel_lock[l] = std::max(gt.wheel_lock[l], sl.lock_level * sl.lock_torque);
    }
    // The loaded wheel: of several, the one with the largest normal force (ties, all in the
    // air: the encoder's, else the first).
    int loaded = w >= 0 ? w : wheels.empty() ? -1 : wheels.front();
    for (int s : wheels) {
      if (m.skate_normal_force[s] > m.skate_normal_force[loaded]) loaded = s;
    }
    gt.wheel_qd[l] = loaded < 0 ? 0.0 : mb.getJointVel(m.robot.skate_links[loaded].link);
  }
  Eigen::Vector3d mp = Eigen::Vector3d::Zero();
  Eigen::Vector3d L = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (size_t i = 0; i < m.link_mass.size(); ++i) {
    const double mi = m.link_mass[i];
    mass += mi;
    mp += mi * ToEigen(m.local_origin[static_cast<int>(i)]);
    L += mi * m.WorldComVelocity(static_cast<int>(i));
  }
  gt.p_ICom_I = mp / mass;
  gt.L_I = L;
  if (!TerrainBelow(gt.p_IB_I.head<2>(), &gt.terrain_z, &gt.n_terrain_I)) {
    gt.terrain_z = std::numeric_limits<double>::quiet_NaN();
    gt.n_terrain_I = Eigen::Vector3d::UnitZ();
  }
}

Eigen::Isometry3d Simulator::PrimitivePose(int leg, int primitive) const {
  for (const internal::SkateLink& s : impl_->robot.skate_links) {
    if (s.leg == leg && s.primitive == primitive) {
      Eigen::Isometry3d X_IP = Eigen::Isometry3d::Identity();
      X_IP.linear() = impl_->R_IK(s.link + 1);
      X_IP.translation() = ToEigen(impl_->local_origin[s.link + 1]);
      return X_IP;
    }
  }
  throw std::out_of_range("Simulator::PrimitivePose: no collider for that leg and primitive");
}

void Simulator::FillSensorFrame(std::int64_t control_step, SensorFrame* frame) {
  const int n = model_->num_joints();
  if (frame->q.size() != n) frame->SizeFor(n);
  sensors_->Read(control_step, frame);
}

std::string Simulator::DescribeFriction() const {
  std::vector<double> grounds;
  for (const auto& o : impl_->terrain.objects) {
    const double f = o->getFriction();
    if (std::find(grounds.begin(), grounds.end(), f) == grounds.end()) grounds.push_back(f);
  }
  const double scale = options_.friction_scale;
  std::string out;
  char text[160];
  for (double ground : grounds) {
    std::snprintf(text, sizeof text, "%sground %.3f:", out.empty() ? "" : "; ", ground);
    out += text;
    for (const SkatePrimitive& p : skate_primitives_) {
      if (p.kind == SkatePrimitive::Kind::kMount) continue;
      const double mu = std::min(p.friction, ground) * scale;
      if (p.kind == SkatePrimitive::Kind::kWheel) {
        std::snprintf(text, sizeof text, " %s %.4f (rolling %.4f),", p.name.c_str(), mu,
                      p.rolling_resistance);
      } else if (p.anisotropic_friction != Eigen::Vector3d::Ones()) {
        std::snprintf(text, sizeof text, " %s %.4f along, %.4f across,", p.name.c_str(),
                      mu * p.anisotropic_friction.x(), mu * p.anisotropic_friction.y());
      } else {
        std::snprintf(text, sizeof text, " %s %.4f,", p.name.c_str(), mu);
      }
      out += text;
    }
    std::snprintf(text, sizeof text, " body %.4f",
                  std::min(options_.body_friction, ground) * scale);
    out += text;
  }
  return out;
}

void Simulator::FillBaseGroundTruth(std::int64_t control_step, BaseGroundTruth* truth) const {
  const GroundTruth& gt = ground_truth_;
  truth->step = control_step;
  truth->time = gt.time;
  truth->p_IB_I = gt.p_IB_I;
  truth->q_IB = gt.q_IB;
  truth->v_IB_I = gt.v_IB_I;
  truth->w_IB_I = gt.w_IB_I;
}

}  // namespace skate::sim
