#pragma once
// The contact-force distribution of the paper's eq. (2):
//   minimize (A λ - b)ᵀ S (A λ - b) + λᵀ W λ,   A = [I … I; [p_BWi]× …],   b = [f_d; t_d]
// subject to each contact's rows from its skate model (friction triangle while gliding,
// pyramid while pushing, normal-force bounds). Everything in C. Allocation-free after
// Configure.

#include <Eigen/Core>

#include "skate/qp/dense_qp.h"
#include "skate/types.h"

namespace skate::plugins::vmc {

class ContactForceDistribution {
 public:
  static constexpr int kMaxContacts = kQpMaxVariables / 3;

  // wrench_weights = diag(S) (force x y z, torque x y z); force_weight = W's diagonal.
  void Configure(const Eigen::Matrix<double, 6, 1>& wrench_weights, double force_weight);
  // Starts a new problem.
  void Clear() { num_contacts_ = 0; }
  // Adds contact i at p_BWi_C with its constraint rows; false when full.
  bool AddContact(const Eigen::Vector3d& p_BWi_C, const ContactConstraintRows& rows);
  // Solves for the stacked forces (3 per contact, in C, acting on the robot).
  QpStatus Solve(const Eigen::Vector3d& f_d_C, const Eigen::Vector3d& t_d_C);
  Eigen::Vector3d force(int contact) const { return solution_.x.segment<3>(3 * contact); }
  int num_contacts() const { return num_contacts_; }
  const QpSolution& solution() const { return solution_; }

 private:
  Eigen::Matrix<double, 6, 1> wrench_weights_{Eigen::Matrix<double, 6, 1>::Ones()};
  double force_weight_{1e-4};
  int num_contacts_{0};
  Eigen::Vector3d p_BWi_C_[kMaxContacts];
  ContactConstraintRows rows_[kMaxContacts];
  Eigen::Matrix<double, 6, kQpMaxVariables> A_;
  Eigen::Matrix<double, 6, kQpMaxVariables> WA_;  // 2 S A, the weighted wrench map
  QpProblem problem_;
  QpSolution solution_;
  DenseQpSolver solver_;
};

}  // namespace skate::plugins::vmc
