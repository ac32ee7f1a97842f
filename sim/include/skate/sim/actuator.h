#pragma once
// The simulated joint drive: what a joint command turns into at physics rate.
// Like a real drive's inner loop, position/velocity PD is evaluated here at the physics rate
// from the latest command (zero-order hold), then saturated by the drive's torque-speed curve.

#include "skate/types.h"

namespace skate::sim {

struct ActuatorLimits {
  double torque_max{40.0};    // N·m, |τ| limit (URDF effort)
  double velocity_max{12.0};  // rad/s, no-load speed (URDF velocity)
  // Fraction of velocity_max up to which the full torque is available when motoring.
  double knee_fraction{0.75};
};

// Torque-speed saturation of a drive. Motoring (τ·q̇ > 0): the full torque_max is available up
// to knee_fraction·velocity_max, then it falls linearly to zero at velocity_max (a DC motor's
// back-EMF line) and stays zero beyond. Braking (τ·q̇ ≤ 0): the full torque_max. So a joint can
// never be driven faster than velocity_max, but it can always be stopped.
double SaturateTorque(double tau, double qd, const ActuatorLimits& limits);

// The torque a joint's drive wants for its command, before saturation. A non-finite result is
// replaced by zero (a drive never outputs NaN); the caller counts it as a fault.
double CommandedTorque(JointMode mode, double tau_ff, double q_d, double qd_d, double kp, double kd,
                       double q, double qd);

}  // namespace skate::sim
