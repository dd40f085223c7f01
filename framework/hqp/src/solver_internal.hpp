// Internal steps of stride::hqp::Solver::solve() (not installed).
#pragma once

#include "solver_workspace.hpp"

namespace stride::hqp::detail {

/// y ← (I − τ u uᵀ) y with u = [1; v] (v of length len) for one column y of length len + 1, in one pass
/// over y (the block version of Eigen makes a product pass and an update pass over the whole block). Two
/// partial sums let the dot product use both lanes of a vector register.
inline void reflect(const double* v, int len, double tau, double* y) {
  double d0 = y[0], d1 = 0.0;
  int i = 0;
  for (; i + 1 < len; i += 2) {
    d0 += v[i] * y[1 + i];
    d1 += v[i + 1] * y[2 + i];
  }
  if (i < len) d0 += v[i] * y[1 + i];
  const double d = tau * (d0 + d1);
  if (d == 0.0) return;
  y[0] -= d;
  for (i = 0; i < len; ++i) y[1 + i] -= d * v[i];
}

/// Checks sizes, finiteness and lb ≤ ub; formats the first problem into w.message. Allocation-free.
bool validate(SolverWorkspace& w, const Hierarchy& h, const Eigen::Ref<const Eigen::VectorXd>& x, bool warm,
              const SolverSettings& settings);

/// Cold: statuses = Equality where lb == ub, else Inactive. Warm: keeps the guess, repairs inconsistent
/// entries (lb == ub → Equality; Equality on lb < ub → Lower).
void initialWorkingSet(Hierarchy& h, bool warm);

/// Builds the free/fixed variable partition from the active simple bounds, sets fixed x_j to their bound
/// and clamps free x_j into their bounds.
void setupVariables(SolverWorkspace& w, const Hierarchy& h);

/// Bound row `bound` was just activated (x of its variable set to the bound): moves the variable out of
/// the free positions, keeping the factors of the levels above the level that pivots on it (their
/// transformed right-hand sides absorb the fixed column). A variable of the last level is deleted from its
/// normal equations and, when possible, from its Cholesky factor by Givens rotations (w.updates counts
/// those). Returns the first level to refactorise (the level count when none).
int fixVariable(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& settings, int bound);

/// Factorises the working set from general level `from` (levels above are kept). Sets w.valid_levels.
void factorize(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& settings, int from);

/// Refactorises only the last level from its kept normal equations (after fixVariable returned L).
void refactorLastLevel(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& settings);

/// x* (w.xs) of the factorised equality problem (free variables on which no level pivots keep their value in w.x).
void backSubstitute(SolverWorkspace& w, const Hierarchy& h);

/// Lexicographic multipliers level by level at x = w.x (fills w.lam_lex); returns the row to drop in
/// drop_level (-1: simple bound, ≥ 0: general level, -2: none) and drop_row.
void findWrongSign(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& settings, int& drop_level,
                   int& drop_row);

/// out = A_k y over the rows in use of general level k, from the row nonzero lists (inactive_only: only
/// the inactive rows are computed, the others are left untouched).
void rowProducts(const SolverWorkspace& w, const Hierarchy& h, int k, const Eigen::VectorXd& y,
                 Eigen::VectorXd& out, bool inactive_only);

/// Violations (from w.s, which must hold A x at the final x on every row in use), their norms and the
/// per-level multipliers for the accessors.
void computeOutputs(SolverWorkspace& w, const Hierarchy& h);

}  // namespace stride::hqp::detail
