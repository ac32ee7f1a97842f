#pragma once
// ALGLIB's active-set QP (BLEIC) on a skate::QpProblem: the reference the dense solver is
// checked and benchmarked against. ALGLIB's free edition is GPL: only tests and benchmarks
// include this, nothing that is installed.

#include <libalglib/optimization.h>

#include <Eigen/Core>

#include "skate/qp/dense_qp.h"

namespace skate::test {

// Returns the minimiser and ALGLIB's termination type (> 0 on success).
inline Eigen::VectorXd SolveWithAlglib(const QpProblem& p, int* termination = nullptr) {
  const int n = p.num_variables(), me = p.num_equalities(), mi = p.num_inequalities();
  alglib::real_2d_array a, c;
  alglib::real_1d_array b, x, scale;
  alglib::integer_1d_array ct;
  a.setlength(n, n);
  b.setlength(n);
  scale.setlength(n);
  for (int i = 0; i < n; ++i) {
    b[i] = p.g[i];
    scale[i] = 1.0;
    for (int j = 0; j < n; ++j) a[i][j] = p.G(i, j);
  }
  c.setlength(me + mi, n + 1);
  ct.setlength(me + mi);
  for (int r = 0; r < me + mi; ++r) {
    for (int j = 0; j < n; ++j) c[r][j] = r < me ? p.A_eq(r, j) : p.A_in(r - me, j);
    c[r][n] = r < me ? p.b_eq[r] : p.b_in[r - me];
    ct[r] = r < me ? 0 : -1;  // equality, or row·x <= bound
  }
  alglib::minqpstate state;
  alglib::minqpreport rep;
  alglib::minqpcreate(n, state);
  alglib::minqpsetquadraticterm(state, a);
  alglib::minqpsetlinearterm(state, b);
  alglib::minqpsetlc(state, c, ct);
  alglib::minqpsetscale(state, scale);
  // BLEIC is ALGLIB's active-set method: it reaches the vertex exactly where IPM stops short.
  alglib::minqpsetalgobleic(state, 0.0, 0.0, 1e-13, 0);
  alglib::minqpoptimize(state);
  alglib::minqpresults(state, x, rep);
  if (termination != nullptr) *termination = static_cast<int>(rep.terminationtype);
  return Eigen::Map<const Eigen::VectorXd>(x.getcontent(), n);
}

}  // namespace skate::test
