#pragma once
// The headless physics of skate-sim: one robot (a Bullet Featherstone btMultiBody built from
// the URDF and the skate model's geometry) in a static world.
//
// The physical world is honest: after t = 0 nothing moves the robot but gravity, contacts and
// the joint torques its drives produce. The simulator never sets a pose or velocity once
// stepping has started (SetInitialState refuses), applies no force to the base or a link, no
// torque to a wheel axle, and adds no constraint beyond joints, joint limits and contacts.
// The one modelled contact effect beyond Bullet's: a wheel's rolling resistance, the moment
// c_rr·N·r of the ground's normal force N acting ahead of the contact patch, applied to the
// wheel about its axle, opposing its rolling (see Simulator::Step). It is a contact force,
// it changes no linear momentum, and its reaction goes to the ground.
// The one constraint beyond joints, limits and contacts (the design's one exception, for a
// reconfigurable skate): a wheel lock the skate model declares (SkatePrimitive::lock_torque).
// It is a brake on the axle, Coulomb friction between wheel and foot: a velocity constraint to
// zero rate whose impulse per step is bounded by the holding torque times dt, so it only ever
// resists the rotation, never drives it, and slips beyond its bound; its holding torque rises
// linearly from zero to the bound over lock_engage_time once asked (JointCommand::wheel_lock,
// through the drives' bus latency like the rest of the command) and falls
// as fast when let go. Its reaction acts on the foot, inside the robot.
//
// Model/Data split: the robot description is fixed at construction, every per-step buffer is
// allocated there too; Step() does not allocate (Bullet's own pools aside, which stop growing
// once the contact set has been seen).
//
// Deterministic: the same description, options, initial state and command sequence give
// bit-identical results (single thread, no randomised solver order, seeded sensor noise).

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "skate/config/robot_config.h"
#include "skate/config/sensor_spec.h"
#include "skate/model/robot_model.h"
#include "skate/plugin/skate_model.h"
#include "skate/sim/actuator.h"
#include "skate/sim/sensor_model.h"
#include "skate/sim/world_description.h"
#include "skate/types.h"

namespace skate::sim {

// What the simulator needs to know about the robot: the same URDF, legs and skate model
// (geometry) the controller side uses.
struct SimRobotDescription {
  std::string urdf_file;
  std::vector<LegConfig> legs;
  SkateGeometry skate;
  // Where the skate is declared (the robot config's <skate>), for errors about it.
  std::string config_file;
  int skate_line{0};
  // The payload the robot config declares (<payload>): on the base body, known to the
  // controller (mass 0: none).
  PayloadSpec payload;
  static SimRobotDescription FromConfig(const RobotConfig& config, const SkateGeometry& skate);
};

// A mass the controller does not know about, rigidly on the torso (model-mismatch trials).
struct Payload {
  double mass{0.0};                                 // kg; 0: none
  Eigen::Vector3d p_BP_B{Eigen::Vector3d::Zero()};  // its centre of mass in B, m
};

struct SimOptions {
  double physics_hz{1200.0};
  std::uint64_t seed{0};
  // The robot's sensors and drives (the robot config's <sensors> and <actuators>;
  // skate/sim/sensor_model.h says what is modelled). Their `ideal` switches are for debugging.
  SensorSpec sensors;
  ActuatorSpec actuators;
  // Model mismatch: every link's mass and inertia scaled (the controller keeps the URDF's), and
  // an unmodelled payload on the torso.
  double link_mass_scale{1.0};
  Payload payload;
  // Drive torque-speed curve knee (see ActuatorLimits); torque and speed limits come from the
  // URDF's <limit effort velocity>.
  double actuator_knee_fraction{0.75};
  // Bullet clamps every generalized velocity to this (default 100, which a 4 cm wheel reaches
  // at 4 m/s; bullet3 #1890). Raised far above anything physical; velocity_monitor() checks it
  // never binds.
  double max_coordinate_velocity{1000.0};
  // Friction of the robot's own links (base, legs) when they touch the ground.
  double body_friction{0.8};
  // Multiplies the coefficient of every contact (ground and skate parts alike): a randomised
  // trial's "friction ×1.10" (may take a coefficient past the frozen defaults by the factor).
  double friction_scale{1.0};
  // A leg or skate primitive is "in contact" when its normal force exceeds this.
  double contact_force_threshold{1.0};  // N
  // Below this rolling rate a wheel's rolling-resistance moment fades linearly to zero, so it
  // never chatters through zero (≈ 2 cm/s on a 4 cm wheel).
  double rolling_resistance_smoothing{0.5};  // rad/s
  // Legs hitting each other: off (a leg never reaches another in the gaits we run, and
  // adjacent links overlap at their joints).
  bool self_collision{false};
};

// The robot's state at t = 0. Joint vectors in RobotModel order (legs in config order, hip to
// foot). With roll_wheels, every passive wheel starts spinning so that it rolls without
// slipping on a horizontal ground for the given base velocity.
struct InitialState {
  Eigen::Vector3d p_IB_I{0.0, 0.0, 0.6};
  Eigen::Quaterniond q_IB{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d v_IB_I{Eigen::Vector3d::Zero()};
  Eigen::Vector3d w_IB_I{Eigen::Vector3d::Zero()};
  Eigen::VectorXd q;   // empty = the nominal stance
  Eigen::VectorXd qd;  // empty = zero
  bool roll_wheels{true};
};

// Contact of one skate primitive (wheel, blade, claw, sphere) with the world, over the last
// physics step. Forces act on the robot.
struct PrimitiveContact {
  SkatePrimitive::Kind kind{SkatePrimitive::Kind::kSphere};
  bool in_contact{false};
  Eigen::Vector3d f_I{Eigen::Vector3d::Zero()};   // total contact force, N
  double f_normal{0.0};                           // N, along the contact normals
  Eigen::Vector3d n_I{Eigen::Vector3d::UnitZ()};  // normal-force-weighted contact normal
  Eigen::Vector3d p_I{Eigen::Vector3d::Zero()};   // centre of pressure
};

struct LegGroundTruth {
  bool in_contact{false};
  Eigen::Vector3d f_I{Eigen::Vector3d::Zero()};  // sum over the leg's skate primitives
  std::vector<PrimitiveContact> primitives;      // the skate geometry's order (kMount: empty)
};

// The truth after the last physics step (for metrics and reports; the host never reads it in
// regression).
struct GroundTruth {
  std::int64_t step{0};  // physics steps taken
  double time{0.0};      // s
  Eigen::Vector3d p_IB_I{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond q_IB{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d v_IB_I{Eigen::Vector3d::Zero()};  // velocity of the base frame origin
  Eigen::Vector3d w_IB_I{Eigen::Vector3d::Zero()};
  Eigen::Vector3d a_IB_I{Eigen::Vector3d::Zero()};  // over the last step
  Eigen::Vector3d p_ICom_I{Eigen::Vector3d::Zero()};
  Eigen::Vector3d L_I{Eigen::Vector3d::Zero()};  // total linear momentum, kg·m/s
  Eigen::VectorXd q, qd;                         // joints, model order
  Eigen::VectorXd tau_commanded;                 // what the drive loop asked for, N·m
  Eigen::VectorXd tau_applied;                   // after the drive's saturation, N·m
  // Per leg, the angle of the wheel carrying its encoder (SkateGeometry::EncoderWheel; 0 if
  // none or the robot declares no wheel encoders), rad.
  Eigen::VectorXd wheel_q;
  // Per leg, the rate of the wheel carrying the most load this step (its only wheel on a
  // one-wheel skate; of several, the one on the ground: a lifted wheel spins freely and says
  // nothing about rolling), rad/s; 0 if none.
  Eigen::VectorXd wheel_qd;
  // Per leg, the holding torque its wheel locks may apply now (the largest of its wheels), N·m:
  // 0 released or no lock, the skate's lock_torque once engaged (JointCommand::wheel_lock).
  Eigen::VectorXd wheel_lock;
  std::vector<LegGroundTruth> legs;
  // Every contact force on the robot (skates and any other link), N.
  Eigen::Vector3d f_contact_I{Eigen::Vector3d::Zero()};
  // Σ max(τ q̇, 0) dt over all joints and steps so far (cost of transport numerator), J.
  double positive_work{0.0};
  // The terrain straight below the base origin: its height (NaN when none) and normal. Lets a
  // report measure height and attitude against the ground on ramps and rough terrain.
  double terrain_z{0.0};
  Eigen::Vector3d n_terrain_I{Eigen::Vector3d::UnitZ()};
};

// Bullet's generalized-velocity clamp (max coordinate velocity) must never act.
struct VelocityMonitor {
  double limit{0.0};
  double max_abs_seen{0.0};          // largest |u_i| at the end of any step
  std::int64_t near_limit_steps{0};  // steps with some |u_i| above half the limit
  bool NeverBound() const { return near_limit_steps == 0 && max_abs_seen < 0.5 * limit; }
};

class Simulator {
 public:
  // Builds the Bullet world. Throws ConfigError for an unusable URDF, skate or world.
  Simulator(const SimRobotDescription& robot, const WorldDescription& world,
            const SimOptions& options);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // The kinematic model the controller side uses (skate masses on the feet). Joint order of
  // every vector here.
  const RobotModel& model() const { return *model_; }
  int num_joints() const { return model_->num_joints(); }
  int num_legs() const { return model_->num_legs(); }
  double dt() const { return dt_; }
  double time() const { return ground_truth_.time; }
  std::int64_t step() const { return ground_truth_.step; }
  // Σ of the multibody's link masses (robot + skates), kg.
  double total_mass() const;

  // The base height at which the lowest point of every collider (skate primitives, claws
  // included, and the URDF's link colliders) of the stance q touches z = 0 on a horizontal
  // robot (for placing it at t = 0: it never starts in penetration).
  double StandingBaseHeight(const Eigen::VectorXd& q) const;
  // The lowest point of the robot's colliders now, in I (m): from Bullet's own shapes (their
  // support points, margins included), independent of StandingBaseHeight's geometry.
  double LowestColliderZ() const;
  // The nominal stance at (x, y) heading `yaw` (rad about I's z), standing on the terrain there
  // (clearance m above it): level, or on a slope (the base and every foot above one tilted
  // plane) aligned with it, its height along the plane's normal.
  InitialState NominalStance(double clearance = 0.0, const Eigen::Vector2d& xy = {0.0, 0.0},
                             double yaw = 0.0) const;
  // The highest terrain surface below (x, y) (a vertical ray against the static world only):
  // false when there is none; else its height and normal.
  bool TerrainBelow(const Eigen::Vector2d& xy, double* z, Eigen::Vector3d* n_I) const;

  // Only before the first Step(); throws std::logic_error afterwards.
  void SetInitialState(const InitialState& state);
  // Held until the next call (zero-order hold); sizes must match num_joints(), else
  // std::invalid_argument. Its wheel_lock bits ask leg i's wheel locks to engage or let go:
  // each one's holding torque then moves linearly to its bound or to zero over the skate's
  // lock_engage_time (SkatePrimitive::lock_torque); a leg without a lock ignores its bit.
  void SetCommand(const JointCommand& command);
  // One physics step of dt().
  void Step();

  // What the robot's sensors read now (skate/sim/sensor_model.h: noisy, biased, quantised,
  // `latency_steps` old); `control_step` is the lockstep step k. `frame` should be sized for
  // num_joints() (SizeFor); it is resized otherwise.
  void FillSensorFrame(std::int64_t control_step, SensorFrame* frame);
  // The true base state now, for an in-process debugging estimator (never a sensor).
  void FillBaseGroundTruth(std::int64_t control_step, BaseGroundTruth* truth) const;

  const GroundTruth& ground_truth() const { return ground_truth_; }
  // Pose in I of a skate primitive's collider (leg, index into the skate geometry), as Bullet
  // has it; throws std::out_of_range for a kMount or unknown primitive.
  Eigen::Isometry3d PrimitivePose(int leg, int primitive) const;
  const VelocityMonitor& velocity_monitor() const { return velocity_monitor_; }
  // The combined friction coefficient of every pair of surfaces that can touch, after the
  // friction scale: "floor 0.80: wheel 0.800 (rolling 0.0150), claw 0.800, body 0.800; ...".
  std::string DescribeFriction() const;
  const SensorModel& sensors() const { return *sensors_; }
  // Drive faults: non-finite torques replaced by zero.
  std::int64_t non_finite_commands() const { return non_finite_commands_; }

 private:
  struct Impl;
  void UpdateGroundTruth();
  void ReadContacts();

  std::unique_ptr<RobotModel> model_;
  std::vector<SkatePrimitive> skate_primitives_;
  SimOptions options_;
  double dt_{0.0};
  std::unique_ptr<Impl> impl_;

  JointCommand command_;
  GroundTruth ground_truth_;
  VelocityMonitor velocity_monitor_;
  std::int64_t non_finite_commands_{0};
  bool started_{false};

  std::unique_ptr<SensorModel> sensors_;
  SensorTruth sensor_truth_;  // workspace
  void RecordSensorTruth();
};

}  // namespace skate::sim
