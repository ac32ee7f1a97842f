#pragma once
// The virtual model of the paper's eq. (1): a PID + feed-forward on the torso pose, with the
// gravity of every body compensated, giving the desired wrench on the torso in C:
//   f_d = Kp (p_d - p) + Ki ∫(p_d - p) + Kd (v_d - v) + m a_d - Σ_k f_g,k
//   t_d = Kp_t (q_d ⊟ q) + Ki_t ∫(q_d ⊟ q) + Kd_t (ω_d - ω) - Σ_k p_BSk × f_g,k
// Torque about the torso origin B (the contact Jacobian's lever arms are p_BWi).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace skate::plugins::vmc {

struct VirtualModelGains {
  Eigen::Vector3d kp_force{300.0, 800.0, 4000.0};  // N/m
  Eigen::Vector3d ki_force{0.0, 50.0, 400.0};      // N/(m·s)
  Eigen::Vector3d kd_force{150.0, 150.0, 300.0};   // N·s/m
  Eigen::Vector3d kp_torque{400.0, 500.0, 200.0};  // N·m/rad
  Eigen::Vector3d ki_torque{0.0, 0.0, 0.0};        // N·m/(rad·s)
  Eigen::Vector3d kd_torque{40.0, 50.0, 30.0};     // N·m·s/rad
  double integral_limit{0.05};                     // m or rad: anti-windup bound per axis
};

// Everything eq. (1) needs, expressed in C.
struct TorsoState {
  Eigen::Vector3d p_IB_C, v_IB_C, w_IB_C;
  Eigen::Quaterniond q_CB;
};
struct TorsoReference {
  Eigen::Vector3d p_IB_C, v_IB_C, a_IB_C, w_IB_C;
  Eigen::Quaterniond q_CB;
};

class VirtualModel {
 public:
  void Configure(const VirtualModelGains& gains, double mass, double dt) {
    gains_ = gains;
    mass_ = mass;
    dt_ = dt;
    Reset();
  }
  void Reset() {
    position_integral_.setZero();
    orientation_integral_.setZero();
  }
  // f_gravity_C = Σ_k f_g,k, tau_gravity_B_C = Σ_k p_BSk × f_g,k (both in C).
  void ComputeWrench(const TorsoState& state, const TorsoReference& ref,
                     const Eigen::Vector3d& f_gravity_C, const Eigen::Vector3d& tau_gravity_B_C,
                     Eigen::Vector3d* f_d_C, Eigen::Vector3d* t_d_C);
  const Eigen::Vector3d& position_error() const { return position_error_; }
  const Eigen::Vector3d& orientation_error() const { return orientation_error_; }

 private:
  VirtualModelGains gains_;
  double mass_{1.0};
  double dt_{0.0025};
  Eigen::Vector3d position_integral_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d orientation_integral_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d position_error_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d orientation_error_{Eigen::Vector3d::Zero()};
};

}  // namespace skate::plugins::vmc
