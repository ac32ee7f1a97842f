#pragma once
// The robot model from URDF: a floating base plus a tree of revolute joints, with the skates'
// masses mounted on the foot frames. Model/Data split (as Pinocchio): RobotModel is immutable
// after construction; RobotData is the per-tick workspace, made once by MakeData().
//
// Generalized velocity u = [v_IB_I (3); w_IB_I (3); qd (n)]: base linear and angular velocity
// in the world frame I, then joint rates in model order (legs in config order, hip to foot).
// Jacobians map u to world-frame quantities: v_IP_I = J_P u.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "skate/export.h"
#include "skate/types.h"

namespace skate {

struct LegConfig;

// Mass added rigidly to a frame (e.g. a skate on a foot), with its COM S and inertia in F.
struct FrameMass {
  std::string frame;  // empty: the floating base B (the URDF's root link)
  double mass{0.0};
  Eigen::Vector3d p_FS_F{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d I_S_F{Eigen::Matrix3d::Zero()};  // about S, kg·m²
};

struct RobotJoint {
  std::string name;
  int body{0};    // the body this joint moves (body index = joint index + 1)
  int parent{0};  // parent body index (0 = base)
  Eigen::Isometry3d X_PJ{Eigen::Isometry3d::Identity()};  // joint frame in parent at q = 0
  Eigen::Vector3d axis_J{Eigen::Vector3d::UnitX()};       // unit axis in the joint frame
  double lower{-1e9}, upper{1e9};                         // rad
  double effort{0.0};                                     // N·m, |tau| limit
  double velocity{0.0};                                   // rad/s, |qd| limit
  double damping{0.0};                                    // N·m·s/rad
};

struct RobotBody {
  std::string link;  // URDF link (fixed children merged into it)
  double mass{0.0};
  Eigen::Vector3d p_BkS_Bk{Eigen::Vector3d::Zero()};  // COM in the body frame
  Eigen::Matrix3d I_S_Bk{Eigen::Matrix3d::Zero()};    // about the COM, in the body frame
};

struct RobotFrame {
  std::string name;
  int body{0};
  Eigen::Isometry3d X_BkF{Eigen::Isometry3d::Identity()};
};

struct RobotLeg {
  std::string name;
  std::vector<int> joints;  // model joint indices, hip to foot
  int foot_frame{0};        // index into frames()
  Eigen::VectorXd nominal_q;
};

// The per-tick workspace: poses and positions for the last UpdateKinematics call.
struct RobotData {
  Eigen::Isometry3d X_IB{Eigen::Isometry3d::Identity()};
  std::vector<Eigen::Isometry3d> X_IBk;  // per body (0 = base)
  std::vector<Eigen::Vector3d> p_ISk_I;  // COM of each body
  std::vector<Eigen::Vector3d> axis_I;   // per joint
  std::vector<Eigen::Vector3d> p_IJ_I;   // per joint origin
};

class SKATE_API RobotModel {
 public:
  // Parses the URDF (root link = floating base), merges fixed joints, orders joints by the legs
  // and mounts `extra_masses`. Throws ConfigError naming the file and what is wrong.
  static RobotModel FromUrdf(const std::string& urdf_file, const std::vector<LegConfig>& legs,
                             const std::vector<FrameMass>& extra_masses = {});

  int num_joints() const { return static_cast<int>(joints_.size()); }
  int num_velocities() const { return 6 + num_joints(); }
  int num_legs() const { return static_cast<int>(legs_.size()); }
  int num_bodies() const { return static_cast<int>(bodies_.size()); }
  const std::vector<RobotJoint>& joints() const { return joints_; }
  const std::vector<RobotBody>& bodies() const { return bodies_; }
  const std::vector<RobotFrame>& frames() const { return frames_; }
  const std::vector<RobotLeg>& legs() const { return legs_; }
  const std::string& name() const { return name_; }
  // -1 when absent.
  int FrameIndex(const std::string& name) const;
  int JointIndex(const std::string& name) const;
  double total_mass() const { return total_mass_; }
  // The nominal joint vector of all legs.
  Eigen::VectorXd NominalJointPositions() const;

  RobotData MakeData() const;

  // Forward kinematics for base pose X_IB and joint positions q. Real-time safe.
  void UpdateKinematics(const Eigen::Isometry3d& X_IB, const Eigen::Ref<const Eigen::VectorXd>& q,
                        RobotData* data) const;
  Eigen::Isometry3d FramePose(const RobotData& data, int frame) const;  // X_IF
  // 3 × (6 + n) Jacobian of a point P fixed to body `body`, at p_IP_I. Real-time safe.
  void PointJacobian(const RobotData& data, int body, const Eigen::Vector3d& p_IP_I,
                     Eigen::Ref<Eigen::MatrixXd> J) const;
  // The columns of leg `leg`'s joints (hip to foot) of the Jacobian of a point P fixed to the
  // leg's foot body, at p_IP_I (in I, m/rad): the leg's part of PointJacobian, without the
  // base's columns or the other legs' zeros. Real-time safe.
  void LegJacobian(const RobotData& data, int leg, const Eigen::Vector3d& p_IP_I,
                   Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxLegJoints>* J_leg_I) const;
  // Σ_k J_Skᵀ m_k g_I: the generalized force of gravity on every body (6 + n).
  void GravityGeneralizedForce(const RobotData& data, const Eigen::Vector3d& g_I,
                               Eigen::Ref<Eigen::VectorXd> out) const;
  Eigen::Vector3d CenterOfMass(const RobotData& data) const;  // p_ICom_I

  // Foot-frame origin of `leg` in the base frame for that leg's joint positions.
  Eigen::Vector3d FootPositionInBase(int leg, const Eigen::Ref<const Eigen::VectorXd>& q_leg) const;
  // Damped-least-squares IK: leg joint positions that put the foot frame origin at p_BF_B,
  // starting from q_leg (updated in place). Returns the final position error norm (m).
  // Joint limits are respected by clamping. Real-time safe.
  double SolveLegIk(int leg, const Eigen::Vector3d& p_BF_B, Eigen::Ref<Eigen::VectorXd> q_leg,
                    int max_iterations = 50, double tolerance = 1e-6, double damping = 1e-3) const;

 private:
  RobotModel() = default;
  void LegChainJacobian(int leg, const Eigen::Ref<const Eigen::VectorXd>& q_leg,
                        Eigen::Vector3d* p_BF_B,
                        Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxLegJoints>* J) const;

  std::string name_;
  std::vector<RobotJoint> joints_;
  std::vector<RobotBody> bodies_;
  std::vector<RobotFrame> frames_;
  std::vector<RobotLeg> legs_;
  double total_mass_{0.0};
};

}  // namespace skate
