#include "virtual_model.h"

#include "skate/math/so3.h"

namespace skate::plugins::vmc {

void VirtualModel::ComputeWrench(const TorsoState& s, const TorsoReference& r,
                                 const Eigen::Vector3d& f_gravity_C,
                                 const Eigen::Vector3d& tau_gravity_B_C, Eigen::Vector3d* f_d_C,
                                 Eigen::Vector3d* t_d_C) {
  const double limit = gains_.integral_limit;
  position_error_ = r.p_IB_C - s.p_IB_C;
  orientation_error_ = BoxMinus(r.q_CB, s.q_CB);
  position_integral_ =
      (position_integral_ + dt_ * position_error_).cwiseMax(-limit).cwiseMin(limit);
  orientation_integral_ =
      (orientation_integral_ + dt_ * orientation_error_).cwiseMax(-limit).cwiseMin(limit);
  *f_d_C = gains_.kp_force.cwiseProduct(position_error_) +
           gains_.ki_force.cwiseProduct(position_integral_) +
           gains_.kd_force.cwiseProduct(r.v_IB_C - s.v_IB_C) + mass_ * r.a_IB_C - f_gravity_C;
  *t_d_C = gains_.kp_torque.cwiseProduct(orientation_error_) +
           gains_.ki_torque.cwiseProduct(orientation_integral_) +
           gains_.kd_torque.cwiseProduct(r.w_IB_C - s.w_IB_C) - tau_gravity_B_C;
}

}  // namespace skate::plugins::vmc
