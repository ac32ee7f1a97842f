// RobotModel's kinematics and dynamics: frame poses, Jacobians, gravity, COM, leg IK (all
// real-time safe on a RobotData made by MakeData). Building from a URDF: robot_model_urdf.cc.
#include "skate/model/robot_model.h"

#include <algorithm>
#include <cmath>

#include "skate/math/so3.h"

namespace skate {

int RobotModel::FrameIndex(const std::string& name) const {
  for (size_t i = 0; i < frames_.size(); ++i) {
    if (frames_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::JointIndex(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

Eigen::VectorXd RobotModel::NominalJointPositions() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(num_joints());
  for (const RobotLeg& leg : legs_) {
    for (size_t i = 0; i < leg.joints.size(); ++i)
      q[leg.joints[i]] = leg.nominal_q[static_cast<Eigen::Index>(i)];
  }
  return q;
}

RobotData RobotModel::MakeData() const {
  RobotData d;
  d.X_IBk.assign(bodies_.size(), Eigen::Isometry3d::Identity());
  d.p_ISk_I.assign(bodies_.size(), Eigen::Vector3d::Zero());
  d.axis_I.assign(joints_.size(), Eigen::Vector3d::Zero());
  d.p_IJ_I.assign(joints_.size(), Eigen::Vector3d::Zero());
  return d;
}

void RobotModel::UpdateKinematics(const Eigen::Isometry3d& X_IB,
                                  const Eigen::Ref<const Eigen::VectorXd>& q, RobotData* d) const {
  d->X_IB = X_IB;
  d->X_IBk[0] = X_IB;
  // Rotations and translations multiplied apart: Eigen's product of two Isometry3d is a full
  // 4 × 4 one, and this loop runs several times per control tick.
  for (size_t j = 0; j < joints_.size(); ++j) {
    const RobotJoint& joint = joints_[j];
    const Eigen::Isometry3d& X_IP = d->X_IBk[joint.parent];
    const Eigen::Matrix3d R_IJ = X_IP.linear() * joint.X_PJ.linear();
    const Eigen::Vector3d p_IJ_I = X_IP.translation() + X_IP.linear() * joint.X_PJ.translation();
    Eigen::Isometry3d& X_IBk = d->X_IBk[joint.body];
    X_IBk.linear() =
        R_IJ * Eigen::AngleAxisd(q[static_cast<Eigen::Index>(j)], joint.axis_J).toRotationMatrix();
    X_IBk.translation() = p_IJ_I;
    d->axis_I[j] = R_IJ * joint.axis_J;
    d->p_IJ_I[j] = p_IJ_I;
  }
  for (size_t k = 0; k < bodies_.size(); ++k) d->p_ISk_I[k] = d->X_IBk[k] * bodies_[k].p_BkS_Bk;
}

Eigen::Isometry3d RobotModel::FramePose(const RobotData& d, int frame) const {
  return d.X_IBk[frames_[frame].body] * frames_[frame].X_BkF;
}

void RobotModel::PointJacobian(const RobotData& d, int body, const Eigen::Vector3d& p_IP_I,
                               Eigen::Ref<Eigen::MatrixXd> J) const {
  J.setZero();
  J.block<3, 3>(0, 0).setIdentity();
  J.block<3, 3>(0, 3) = -Skew(p_IP_I - d.X_IB.translation());
  for (int b = body; b != 0; b = joints_[b - 1].parent) {
    const int j = b - 1;
    J.col(6 + j) = d.axis_I[j].cross(p_IP_I - d.p_IJ_I[j]);
  }
}

void RobotModel::LegJacobian(
    const RobotData& d, int leg, const Eigen::Vector3d& p_IP_I,
    Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxLegJoints>* J_leg_I) const {
  const std::vector<int>& joints = legs_[leg].joints;
  J_leg_I->resize(3, static_cast<Eigen::Index>(joints.size()));
  for (size_t k = 0; k < joints.size(); ++k) {
    const int j = joints[k];
    J_leg_I->col(static_cast<Eigen::Index>(k)) = d.axis_I[j].cross(p_IP_I - d.p_IJ_I[j]);
  }
}

void RobotModel::GravityGeneralizedForce(const RobotData& d, const Eigen::Vector3d& g_I,
                                         Eigen::Ref<Eigen::VectorXd> out) const {
  out.setZero();
  for (size_t k = 0; k < bodies_.size(); ++k) {
    const Eigen::Vector3d f = bodies_[k].mass * g_I;
    const Eigen::Vector3d& p = d.p_ISk_I[k];
    out.head<3>() += f;
    out.segment<3>(3) += (p - d.X_IB.translation()).cross(f);
    for (int b = static_cast<int>(k); b != 0; b = joints_[b - 1].parent) {
      const int j = b - 1;
      out[6 + j] += d.axis_I[j].dot((p - d.p_IJ_I[j]).cross(f));
    }
  }
}

Eigen::Vector3d RobotModel::CenterOfMass(const RobotData& d) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < bodies_.size(); ++k) sum += bodies_[k].mass * d.p_ISk_I[k];
  return sum / total_mass_;
}

void RobotModel::LegChainJacobian(
    int leg_index, const Eigen::Ref<const Eigen::VectorXd>& q_leg, Eigen::Vector3d* p_BF_B,
    Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxLegJoints>* J) const {
  const RobotLeg& leg = legs_[leg_index];
  const int n = static_cast<int>(leg.joints.size());
  Eigen::Vector3d axes[kMaxLegJoints];
  Eigen::Vector3d origins[kMaxLegJoints];
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    const RobotJoint& joint = joints_[leg.joints[i]];
    const Eigen::Isometry3d X_BJ = X * joint.X_PJ;
    axes[i] = X_BJ.linear() * joint.axis_J;
    origins[i] = X_BJ.translation();
    X = X_BJ * Eigen::AngleAxisd(q_leg[i], joint.axis_J);
  }
  *p_BF_B = X * frames_[leg.foot_frame].X_BkF.translation();
  if (J != nullptr) {
    J->resize(3, n);
    for (int i = 0; i < n; ++i) J->col(i) = axes[i].cross(*p_BF_B - origins[i]);
  }
}

Eigen::Vector3d RobotModel::FootPositionInBase(
    int leg, const Eigen::Ref<const Eigen::VectorXd>& q_leg) const {
  Eigen::Vector3d p;
  LegChainJacobian(leg, q_leg, &p, nullptr);
  return p;
}

double RobotModel::SolveLegIk(int leg_index, const Eigen::Vector3d& p_BF_B,
                              Eigen::Ref<Eigen::VectorXd> q_leg, int max_iterations,
                              double tolerance, double damping) const {
  const RobotLeg& leg = legs_[leg_index];
  const int n = static_cast<int>(leg.joints.size());
  Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxLegJoints> J(3, n);
  Eigen::Vector3d p;
  double error = 0.0;
  for (int it = 0; it <= max_iterations; ++it) {
    LegChainJacobian(leg_index, q_leg, &p, &J);
    const Eigen::Vector3d e = p_BF_B - p;
    error = e.norm();
    if (error < tolerance || it == max_iterations) break;
    const Eigen::Matrix3d JJt = J * J.transpose() + damping * damping * Eigen::Matrix3d::Identity();
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLegJoints, 1> dq =
        J.transpose() * JJt.ldlt().solve(e);
    for (int i = 0; i < n; ++i) {
      const RobotJoint& joint = joints_[leg.joints[i]];
      q_leg[i] = std::clamp(q_leg[i] + dq[i], joint.lower, joint.upper);
    }
  }
  return error;
}

}  // namespace skate
