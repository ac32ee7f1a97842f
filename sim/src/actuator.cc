#include "skate/sim/actuator.h"

#include <algorithm>
#include <cmath>

namespace skate::sim {

double SaturateTorque(double tau, double qd, const ActuatorLimits& limits) {
  if (!std::isfinite(tau)) return 0.0;
  double available = limits.torque_max;
  if (tau * qd > 0.0) {
    const double knee = limits.knee_fraction * limits.velocity_max;
    const double speed = std::abs(qd);
    if (speed >= limits.velocity_max) {
      available = 0.0;
    } else if (speed > knee) {
      available = limits.torque_max * (limits.velocity_max - speed) / (limits.velocity_max - knee);
    }
  }
  return std::clamp(tau, -available, available);
}

double CommandedTorque(JointMode mode, double tau_ff, double q_d, double qd_d, double kp, double kd,
                       double q, double qd) {
  double tau = 0.0;
  switch (mode) {
    case JointMode::kOff:
      tau = 0.0;
      break;
    case JointMode::kTorque:
      tau = tau_ff;
      break;
    case JointMode::kPositionVelocity:
      tau = tau_ff + kp * (q_d - q) + kd * (qd_d - qd);
      break;
    case JointMode::kDamping:
      tau = -kd * qd;
      break;
  }
  return std::isfinite(tau) ? tau : 0.0;
}

}  // namespace skate::sim
