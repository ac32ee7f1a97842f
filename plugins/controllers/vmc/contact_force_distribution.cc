#include "contact_force_distribution.h"

#include "skate/math/so3.h"

namespace skate::plugins::vmc {

void ContactForceDistribution::Configure(const Eigen::Matrix<double, 6, 1>& wrench_weights,
                                         double force_weight) {
  wrench_weights_ = wrench_weights;
  force_weight_ = force_weight;
  solver_.ResetWarmStart();
}

bool ContactForceDistribution::AddContact(const Eigen::Vector3d& p_BWi_C,
                                          const ContactConstraintRows& rows) {
  if (num_contacts_ >= kMaxContacts) return false;
  p_BWi_C_[num_contacts_] = p_BWi_C;
  rows_[num_contacts_] = rows;
  ++num_contacts_;
  return true;
}

QpStatus ContactForceDistribution::Solve(const Eigen::Vector3d& f_d_C,
                                         const Eigen::Vector3d& t_d_C) {
  const int nc = num_contacts_;
  const int n = 3 * nc;
  int me = 0, mi = 0;
  for (int i = 0; i < nc; ++i) {
    me += rows_[i].num_equalities;
    mi += rows_[i].num_inequalities;
  }
  if (nc == 0 || !problem_.Resize(n, me, mi)) return QpStatus::kBadSize;
  for (int i = 0; i < nc; ++i) {
    A_.block<3, 3>(0, 3 * i).setIdentity();
    A_.block<3, 3>(3, 3 * i) = Skew(p_BWi_C_[i]);
  }
  Eigen::Matrix<double, 6, 1> b;
  b << f_d_C, t_d_C;
  const auto A = A_.leftCols(n);
  // (Aλ - b)ᵀS(Aλ - b) + λᵀWλ = ½ λᵀ [2(AᵀSA + W)] λ - 2 (AᵀSb)ᵀ λ + const.
  // Coefficient by coefficient (each a sum of 6): Eigen's general product of these small
  // dynamic-size blocks costs more to set up than it computes.
  WA_.leftCols(n) = (2.0 * wrench_weights_).asDiagonal() * A;
  problem_.G.noalias() = A.transpose().lazyProduct(WA_.leftCols(n));
  problem_.G.diagonal().array() += 2.0 * force_weight_;
  problem_.g.noalias() = -2.0 * A.transpose() * wrench_weights_.asDiagonal() * b;
  int e = 0, k = 0;
  for (int i = 0; i < nc; ++i) {
    const ContactConstraintRows& r = rows_[i];
    for (int j = 0; j < r.num_equalities; ++j, ++e) {
      problem_.A_eq.block<1, 3>(e, 3 * i) = r.E.row(j);
      problem_.b_eq[e] = r.e[j];
    }
    for (int j = 0; j < r.num_inequalities; ++j, ++k) {
      problem_.A_in.block<1, 3>(k, 3 * i) = r.G.row(j);
      problem_.b_in[k] = r.h[j];
    }
  }
  return solver_.Solve(problem_, &solution_);
}

}  // namespace skate::plugins::vmc
