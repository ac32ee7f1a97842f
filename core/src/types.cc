#include "skate/types.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "skate/plugin/motion_controller.h"
#include "skate/plugin/motion_planner.h"
#include "skate/plugin/skate_model.h"
#include "skate/plugin/state_estimator.h"

namespace skate {

const char* ToString(LegPhase phase) {
  switch (phase) {
    case LegPhase::kStance:
      return "stance";
    case LegPhase::kPush:
      return "push";
    case LegPhase::kSwing:
      return "swing";
  }
  return "unknown";
}

void SensorFrame::SizeFor(int n) {
  q = Eigen::VectorXd::Zero(n);
  qd = Eigen::VectorXd::Zero(n);
  tau = Eigen::VectorXd::Zero(n);
}

void RobotState::SizeFor(int n, int num_legs) {
  q = Eigen::VectorXd::Zero(n);
  qd = Eigen::VectorXd::Zero(n);
  in_contact.assign(static_cast<size_t>(num_legs), 0);
  f_Wi_I.assign(static_cast<size_t>(num_legs), Eigen::Vector3d::Zero());
}

void MotionPlan::SizeFor(int num_legs) {
  legs.assign(static_cast<size_t>(num_legs), LegReference{});
}

void JointCommand::SizeFor(int n) {
  mode.assign(static_cast<size_t>(n), JointMode::kOff);
  tau_ff = Eigen::VectorXd::Zero(n);
  q_d = Eigen::VectorXd::Zero(n);
  qd_d = Eigen::VectorXd::Zero(n);
  kp = Eigen::VectorXd::Zero(n);
  kd = Eigen::VectorXd::Zero(n);
  wheel_lock = 0;
}

void JointCommand::SetDamping(double damping_kd) {
  std::fill(mode.begin(), mode.end(), JointMode::kDamping);
  tau_ff.setZero();
  kp.setZero();
  qd_d.setZero();
  kd.setConstant(damping_kd);
}

bool ContactConstraintRows::AddInequality(const Eigen::Vector3d& g, double h_value) {
  if (num_inequalities >= kMaxInequalities) return false;
  G.row(num_inequalities) = g.transpose();
  h[num_inequalities] = h_value;
  ++num_inequalities;
  return true;
}

bool ContactConstraintRows::AddEquality(const Eigen::Vector3d& g, double e_value) {
  if (num_equalities >= kMaxEqualities) return false;
  E.row(num_equalities) = g.transpose();
  e[num_equalities] = e_value;
  ++num_equalities;
  return true;
}

double SkatePrimitive::LowestZ(const Eigen::Isometry3d& X_IP) const {
  const double z = X_IP.translation().z();
  switch (kind) {
    case Kind::kWheel:
    case Kind::kBlade: {
      // A circle about P's y axis: its lowest point is r·|y_P × z| below the centre.
      const double a_z = X_IP.linear().col(1).z();
      return z - radius * std::sqrt(std::max(0.0, 1.0 - a_z * a_z));
    }
    case Kind::kClaw:
    case Kind::kSphere:
      return z - radius;
    case Kind::kMount:
      break;
  }
  return z;
}

double SkateGeometry::TotalMass() const {
  double m = 0.0;
  for (const SkatePrimitive& p : primitives) m += p.mass;
  return m;
}

int SkateGeometry::EncoderWheel(const Eigen::Vector3d& p_BF_B, const std::string& leg_name) const {
  int wheels = 0, only = -1, marked = -1, num_marked = 0;
  bool any_mark = false;
  for (size_t i = 0; i < primitives.size(); ++i) {
    const SkatePrimitive& p = primitives[i];
    if (p.kind != SkatePrimitive::Kind::kWheel) continue;
    any_mark = any_mark || p.encoder != SkatePrimitive::Encoder::kNone;
    if (!p.CarriedBy(p_BF_B.x())) continue;
    ++wheels;
    only = static_cast<int>(i);
    if (p.CarriesEncoderOf(p_BF_B.y())) {
      marked = static_cast<int>(i);
      ++num_marked;
    }
  }
  const std::string where = "skate model " + model_name + ": leg " + leg_name + " carries " +
                            std::to_string(wheels) + " wheels and ";
  // No marks anywhere: a single wheel carries the encoder.
  if (!any_mark && wheels > 1) {
    throw std::invalid_argument(where +
                                "none is marked as carrying its wheel encoder "
                                "(SkatePrimitive::encoder): mark one for each side's legs, or "
                                "take <wheel_encoders> out of the robot config");
  }
  if (!any_mark) return only;
  if (num_marked > 1) {
    throw std::invalid_argument(where + std::to_string(num_marked) +
                                " of them are marked as carrying its wheel encoder: mark one");
  }
  return marked;  // the marks say which; none for this leg: it has no encoder
}

// Out-of-line destructors anchor each interface's vtable and type info in skate::core.
Plugin::~Plugin() = default;
SkateModel::~SkateModel() = default;
StateEstimator::~StateEstimator() = default;
MotionPlanner::~MotionPlanner() = default;
MotionController::~MotionController() = default;

}  // namespace skate
