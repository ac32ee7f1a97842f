#include "skate/qp/dense_qp.h"

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

namespace skate {

const char* ToString(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal:
      return "optimal";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kNotPositiveDefinite:
      return "Hessian not positive definite";
    case QpStatus::kIterationLimit:
      return "iteration limit";
    case QpStatus::kBadSize:
      return "bad problem size";
    case QpStatus::kNotFinite:
      return "problem not finite";
  }
  return "unknown";
}

bool QpProblem::Resize(int n, int me, int mi) {
  if (n < 1 || n > kQpMaxVariables || me < 0 || me > kQpMaxEqualities || mi < 0 ||
      mi > kQpMaxInequalities) {
    return false;
  }
  G.setZero(n, n);
  g.setZero(n);
  A_eq.setZero(me, n);
  b_eq.setZero(me);
  A_in.setZero(mi, n);
  b_in.setZero(mi);
  return true;
}

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Rotates (a, b) to (h, 0); returns false when b is already zero. sqrt(a² + b²), not
// std::hypot: the entries are the factors of a well-scaled Hessian, far from overflow, and
// glibc's hypot (scaled against it) was 4 % of a control tick.
inline bool Givens(double a, double b, double* c, double* s, double* h) {
  if (b == 0.0) return false;
  *h = std::sqrt(a * a + b * b);
  *c = a / *h;
  *s = b / *h;
  return true;
}
}  // namespace

void DenseQpSolver::ConstraintNormal(const QpProblem& p, int c, VecN* n) const {
  const int me = p.num_equalities();
  if (c < me) {
    *n = p.A_eq.row(c).transpose();
  } else {
    *n = -p.A_in.row(c - me).transpose();
  }
}

double DenseQpSolver::ConstraintValue(const QpProblem& p, int c, const VecN& x) const {
  const int me = p.num_equalities();
  if (c < me) return p.A_eq.row(c).dot(x) - p.b_eq[c];
  return p.b_in[c - me] - p.A_in.row(c - me).dot(x);
}

bool DenseQpSolver::AddToActiveSet(const VecN& d_in) {
  const int n = static_cast<int>(J_.rows());
  d_ = d_in;
  double c, s, h;
  for (int j = n - 1; j > q_; --j) {
    if (!Givens(d_[j - 1], d_[j], &c, &s, &h)) continue;
    d_[j - 1] = h;
    d_[j] = 0.0;
    for (int i = 0; i < n; ++i) {
      const double a = J_(i, j - 1), b = J_(i, j);
      J_(i, j - 1) = c * a + s * b;
      J_(i, j) = -s * a + c * b;
    }
  }
  // A normal in the span of the active ones cannot be added.
  if (std::abs(d_[q_]) <= 1e-12 * std::max(1.0, d_.head(q_ + 1).norm())) return false;
  for (int i = 0; i <= q_; ++i) R_(i, q_) = d_[i];
  ++q_;
  return true;
}

void DenseQpSolver::DropFromActiveSet(int k) {
  const int n = static_cast<int>(J_.rows());
  // Shift out column k of R, the constraint index and the multiplier (u_ holds the
  // candidate's multiplier at position q_, which moves down too).
  for (int j = k; j < q_ - 1; ++j) {
    for (int i = 0; i <= j + 1; ++i) R_(i, j) = R_(i, j + 1);
    active_[j] = active_[j + 1];
  }
  for (int j = k; j < q_; ++j) u_[j] = u_[j + 1];
  --q_;
  // R is now upper Hessenberg from column k: rotate rows (j, j+1) to clear the subdiagonal.
  double c, s, h;
  for (int j = k; j < q_; ++j) {
    if (!Givens(R_(j, j), R_(j + 1, j), &c, &s, &h)) continue;
    R_(j, j) = h;
    R_(j + 1, j) = 0.0;
    for (int col = j + 1; col < q_; ++col) {
      const double a = R_(j, col), b = R_(j + 1, col);
      R_(j, col) = c * a + s * b;
      R_(j + 1, col) = -s * a + c * b;
    }
    for (int i = 0; i < n; ++i) {
      const double a = J_(i, j), b = J_(i, j + 1);
      J_(i, j) = c * a + s * b;
      J_(i, j + 1) = -s * a + c * b;
    }
  }
}

QpStatus DenseQpSolver::Solve(const QpProblem& p, QpSolution* out) {
  const int n = p.num_variables();
  const int me = p.num_equalities();
  const int mi = p.num_inequalities();
  out->iterations = 0;
  out->num_active_inequalities = 0;
  auto finish = [&](QpStatus status) {
    out->status = status;
    if (status != QpStatus::kOptimal) num_previous_active_ = 0;
    return status;
  };
  if (n < 1 || p.G.rows() != n || p.G.cols() != n || p.A_eq.rows() != me || p.A_in.rows() != mi ||
      (me > 0 && p.A_eq.cols() != n) || (mi > 0 && p.A_in.cols() != n)) {
    return finish(QpStatus::kBadSize);
  }
  if (!p.G.allFinite() || !p.g.allFinite() || !p.A_eq.allFinite() || !p.b_eq.allFinite() ||
      !p.A_in.allFinite() || !p.b_in.allFinite()) {
    return finish(QpStatus::kNotFinite);
  }
  out->x.setZero(n);
  out->lambda_eq.setZero(me);
  out->mu_in.setZero(mi);

  // G = L Lᵀ; J = L⁻ᵀ (so J Jᵀ = G⁻¹); x = -G⁻¹ g, the unconstrained minimum.
  Eigen::LLT<MatN> llt(p.G);
  if (llt.info() != Eigen::Success) return finish(QpStatus::kNotPositiveDefinite);
  J_.setIdentity(n, n);
  llt.matrixU().solveInPlace(J_);
  x_ = -p.g;
  llt.solveInPlace(x_);
  R_.setZero(n, n);
  d_.setZero(n);
  z_.setZero(n);
  r_.setZero(n);
  n_p_.setZero(n);
  q_ = 0;

  // Step direction for the candidate constraint with normal n_p_: z = J₂J₂ᵀ n_p (primal),
  // r = R⁻¹ J₁ᵀ n_p (minus the dual step of the active multipliers).
  auto directions = [&]() {
    d_.noalias() = J_.transpose() * n_p_;
    z_.setZero();
    for (int j = q_; j < n; ++j) z_ += J_.col(j) * d_[j];
    for (int i = q_ - 1; i >= 0; --i) {
      double sum = d_[i];
      for (int j = i + 1; j < q_; ++j) sum -= R_(i, j) * r_[j];
      r_[i] = sum / R_(i, i);
    }
  };
  const double z_tiny = 1e-24;

  // Equalities first: each joins the active set with a full step (its multiplier is free).
  for (int c = 0; c < me; ++c) {
    ConstraintNormal(p, c, &n_p_);
    directions();
    const double zn = z_.dot(n_p_);
    const double s = ConstraintValue(p, c, x_);
    if (z_.squaredNorm() <= z_tiny * (1.0 + n_p_.squaredNorm()) || std::abs(zn) < 1e-14) {
      // Dependent on earlier equalities: fine if already satisfied, else infeasible.
      if (std::abs(s) <= 1e-9 * std::max(1.0, std::abs(p.b_eq[c]))) continue;
      return finish(QpStatus::kInfeasible);
    }
    const double t = -s / zn;
    x_ += t * z_;
    for (int i = 0; i < q_; ++i) u_[i] -= t * r_[i];
    u_[q_] = t;
    active_[q_] = c;
    if (!AddToActiveSet(d_)) return finish(QpStatus::kInfeasible);
  }

  auto is_active = [&](int c) {
    for (int i = 0; i < q_; ++i) {
      if (active_[i] == c) return true;
    }
    return false;
  };
  auto violation_tolerance = [&](int c) { return 1e-10 * std::max(1.0, std::abs(p.b_in[c - me])); };

  int iterations = 0;
  while (true) {
    // Step 1: a violated inequality; the previous solve's active ones first (warm start).
    int cand = -1;
    for (int k = 0; k < num_previous_active_ && cand < 0; ++k) {
      const int c = me + previous_active_[k];
      if (c < me + mi && !is_active(c) && ConstraintValue(p, c, x_) < -violation_tolerance(c)) {
        cand = c;
      }
    }
    if (cand < 0) {
      double worst = 0.0;
      for (int c = me; c < me + mi; ++c) {
        const double s = ConstraintValue(p, c, x_);
        if (s < -violation_tolerance(c) && s < worst && !is_active(c)) {
          worst = s;
          cand = c;
        }
      }
    }
    if (cand < 0) break;  // primal feasible and dual feasible: optimal
    ConstraintNormal(p, cand, &n_p_);
    u_[q_] = 0.0;

    // Step 2: move until the candidate is satisfied, dropping blocking constraints.
    while (true) {
      if (++iterations > max_iterations_) return finish(QpStatus::kIterationLimit);
      directions();
      double t1 = kInf;  // largest dual step keeping active multipliers ≥ 0
      int block = -1;
      for (int j = 0; j < q_; ++j) {
        if (active_[j] >= me && r_[j] > 0.0 && u_[j] / r_[j] < t1) {
          t1 = u_[j] / r_[j];
          block = j;
        }
      }
      double t2 = kInf;  // primal step that satisfies the candidate
      const double zn = z_.dot(n_p_);
      if (z_.squaredNorm() > z_tiny * (1.0 + n_p_.squaredNorm()) && zn > 0.0) {
        t2 = -ConstraintValue(p, cand, x_) / zn;
      }
      const double t = std::min(t1, t2);
      if (t == kInf) return finish(QpStatus::kInfeasible);
      if (t2 == kInf) {  // dual step only
        for (int i = 0; i < q_; ++i) u_[i] -= t * r_[i];
        u_[q_] += t;
        DropFromActiveSet(block);
        continue;
      }
      x_ += t * z_;
      for (int i = 0; i < q_; ++i) u_[i] -= t * r_[i];
      u_[q_] += t;
      if (t == t2) {  // full step: the candidate joins the active set
        active_[q_] = cand;
        if (!AddToActiveSet(d_)) return finish(QpStatus::kInfeasible);
        break;
      }
      DropFromActiveSet(block);  // partial step
    }
  }

  out->x = x_;
  out->objective = 0.5 * x_.dot(p.G * x_) + p.g.dot(x_);
  num_previous_active_ = 0;
  for (int i = 0; i < q_; ++i) {
    const int c = active_[i];
    if (c < me) {
      out->lambda_eq[c] = -u_[i];
    } else {
      out->mu_in[c - me] = u_[i];
      previous_active_[num_previous_active_++] = c - me;
    }
  }
  out->num_active_inequalities = num_previous_active_;
  out->iterations = iterations;
  return finish(QpStatus::kOptimal);
}

}  // namespace skate
