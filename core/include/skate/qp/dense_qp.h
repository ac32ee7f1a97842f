#pragma once
// A dense active-set QP solver (Goldfarb-Idnani dual method) sized for contact-force
// distribution: a few dozen variables and constraints, allocation-free after construction.
//
//   minimize    ½ xᵀ G x + gᵀ x
//   subject to  A_eq x = b_eq,   A_in x ≤ b_in
//
// G must be symmetric positive definite. The dual method starts at the unconstrained minimum
// and adds violated constraints one at a time, dropping those whose multiplier would turn
// negative; every iterate is dual feasible, so the first primal-feasible one is optimal.
// Warm start: constraints active in the previous solve are tried first when violated, which
// cuts iterations when consecutive problems are alike; the result is the same optimum.

#include <cstdint>

#include <Eigen/Core>

#include "skate/export.h"

namespace skate {

inline constexpr int kQpMaxVariables = 24;
inline constexpr int kQpMaxEqualities = 24;
inline constexpr int kQpMaxInequalities = 96;

// The problem, stored at fixed maximum size (no heap). Fill G, g and the constraint rows, with
// num_variables, num_equalities, num_inequalities set.
struct QpProblem {
  template <int R, int C>
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, R, C>;
  template <int R>
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, R, 1>;

  Mat<kQpMaxVariables, kQpMaxVariables> G;
  Vec<kQpMaxVariables> g;
  Mat<kQpMaxEqualities, kQpMaxVariables> A_eq;
  Vec<kQpMaxEqualities> b_eq;
  Mat<kQpMaxInequalities, kQpMaxVariables> A_in;
  Vec<kQpMaxInequalities> b_in;

  // Sizes every block (contents zeroed). Returns false if a size exceeds the maximum.
  bool Resize(int num_variables, int num_equalities, int num_inequalities);
  int num_variables() const { return static_cast<int>(g.size()); }
  int num_equalities() const { return static_cast<int>(b_eq.size()); }
  int num_inequalities() const { return static_cast<int>(b_in.size()); }
};

enum class QpStatus : std::uint8_t {
  kOptimal = 0,
  kInfeasible = 1,           // the constraints admit no point
  kNotPositiveDefinite = 2,  // G failed its Cholesky factorisation
  kIterationLimit = 3,
  kBadSize = 4,
  kNotFinite = 5,  // the problem holds NaN or infinity
};
SKATE_API const char* ToString(QpStatus status);

struct QpSolution {
  QpProblem::Vec<kQpMaxVariables> x;
  QpProblem::Vec<kQpMaxEqualities> lambda_eq;  // multipliers: G x + g + A_eqᵀ λ + A_inᵀ μ = 0
  QpProblem::Vec<kQpMaxInequalities> mu_in;    // ≥ 0, zero for inactive rows
  double objective{0.0};
  int iterations{0};
  int num_active_inequalities{0};
  QpStatus status{QpStatus::kBadSize};
};

class SKATE_API DenseQpSolver {
 public:
  DenseQpSolver() = default;
  // Real-time safe: no allocation, no exceptions. `solution` must not alias `problem`.
  QpStatus Solve(const QpProblem& problem, QpSolution* solution);
  // Forget the warm-start active set.
  void ResetWarmStart() { num_previous_active_ = 0; }
  void set_max_iterations(int n) { max_iterations_ = n; }

 private:
  using MatN = QpProblem::Mat<kQpMaxVariables, kQpMaxVariables>;
  using VecN = QpProblem::Vec<kQpMaxVariables>;
  static constexpr int kMaxConstraints = kQpMaxEqualities + kQpMaxInequalities;

  // Constraint c in the solver's form nᵀx + b ≥ 0 (inequalities) or = 0 (equalities);
  // c < num_equalities are equalities.
  void ConstraintNormal(const QpProblem& p, int c, VecN* n) const;
  double ConstraintValue(const QpProblem& p, int c, const VecN& x) const;
  bool AddToActiveSet(const VecN& d_in);
  void DropFromActiveSet(int position);

  MatN J_;  // J = L⁻ᵀ Q, columns [0, q) span the active normals
  MatN R_;  // upper triangular, q × q
  VecN d_, z_, r_, n_p_, x_;
  Eigen::Matrix<double, kMaxConstraints, 1> u_;    // multipliers of the active set
  Eigen::Matrix<int, kMaxConstraints, 1> active_;  // constraint index per active position
  Eigen::Matrix<int, kQpMaxInequalities, 1> previous_active_;
  int num_previous_active_{0};
  int q_{0};
  int max_iterations_{200};
};

}  // namespace skate
