// Internal steps of stride::hqp::Solver::solve() (not installed).
#pragma once

#include "solver_workspace.hpp"

#include <algorithm>
#include <cmath>

namespace stride::hqp::detail {

/// Whether a row or bound is in the working set.
inline bool isActive(RowStatus s) { return s != RowStatus::Inactive; }

/// Σ_j |a_ij x_j| + |b| of row i of general level k at w.x: the size of the terms its residual a_i x − b
/// sums, which sets that residual's roundoff.
inline double rowTerms(const SolverWorkspace& w, int k, int i, double b) {
  const std::size_t e0 = (w.row_base[k] + i) * static_cast<std::size_t>(w.nv_cap);
  double t = std::abs(b);
  for (int e = 0; e < w.nz_count[w.row_base[k] + i]; ++e) t += std::abs(w.nz_val[e0 + e] * w.x[w.nz_var[e0 + e]]);
  return t;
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

/// Bound row `bound` was just dropped (x of its variable keeps its value): moves the variable into the free
/// positions, keeping the factors of the levels above the first whose active rows involve it (their blocks
/// are zero on its column). Returns the first level to refactorise.
int freeVariable(SolverWorkspace& w, const Hierarchy& h, int bound);

/// Factorises the working set from general level `from` (levels above are kept). Sets w.valid_levels.
void factorize(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& settings, int from);

/// How factorLastLevelByBlocks left the last level.
enum class LastLevelBlocks {
  NotUsed,          ///< blocks do not apply or would not save work: the dense path factorises it
  Solved,           ///< solved by blocks: w.blk_x holds its x_N (w.blocks_used)
  NormalEquations,  ///< a block was not safely positive definite: w.gram, w.gram_g hold N, g for the
                    ///< pivoted Cholesky
};

/// The last level k by blocks (solver_blocks.cpp), after gather and the pivot map.
LastLevelBlocks factorLastLevelByBlocks(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& settings,
                                        int k);

/// Damping μ of the last level (0 when none is set).
inline double lastLevelDamping(const Hierarchy& h, const SolverSettings& st) {
  const std::size_t levels = h.levels.size();
  return levels > 0 && st.regularization.size() >= levels ? std::max(0.0, st.regularization[levels - 1]) : 0.0;
}

/// Adds the last level's untouched rows (rows [touched, m) of level k: no entry on a higher pivot) as
/// sparse outer products to the lower triangle of A and to g: for each pair of entries on the level's
/// positions, A(ι(a), ι(b)) += w² a_a a_b and g(ι(a)) += w a_a b̃, where ι maps a local index p − col0.
template <class IndexMap>
void accumulateUntouchedRows(const SolverWorkspace& w, const Hierarchy& h, int k, IndexMap index, Eigen::MatrixXd& A,
                             Eigen::VectorXd& g) {
  const LevelFactor& F = w.lf[k];
  const GeneralLevel& lev = h.levels[k];
  const int base = w.row_base[k], c0 = F.col0, nr = w.nf - c0;
  for (int q = F.touched; q < F.m; ++q) {
    const int i = w.rowmap[F.row0 + q];
    const double wt = lev.weight[i];
    const double bq = w.rhs[F.row0 + q];
    const std::size_t e0 = (base + i) * static_cast<std::size_t>(w.nv_cap);
    const int cnt = w.nz_count[base + i];
    for (int a = 0; a < cnt; ++a) {
      const int pa = w.pos_of[w.nz_var[e0 + a]] - c0;
      if (pa >= nr) continue;  // fixed variable
      const double va = wt * w.nz_val[e0 + a];
      const int ia = index(pa);
      g[ia] += va * bq;
      for (int b = 0; b <= a; ++b) {
        const int pb = w.pos_of[w.nz_var[e0 + b]] - c0;
        if (pb >= nr) continue;
        const int ib = index(pb);
        A(std::max(ia, ib), std::min(ia, ib)) += va * wt * w.nz_val[e0 + b];
      }
    }
  }
}

/// Pivot map x_P = p − Ŝ x_N of the levels above the last level k (w.St, w.sp).
void pivotMap(SolverWorkspace& w, int k);

/// Refactorises only the last level from its kept normal equations (after fixVariable returned L).
void refactorLastLevel(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& settings);

/// x* (w.xs) of the factorised equality problem (free variables on which no level pivots keep their value in w.x).
void backSubstitute(SolverWorkspace& w, const Hierarchy& h);

/// Lexicographic multipliers level by level at x = w.x (fills w.lam_lex); returns the row to drop in
/// drop_level (-1: simple bound, ≥ 0: general level, -2: none) and drop_row. every_problem: w.lam_lex
/// holds every problem's multipliers also when a drop is found early.
void findWrongSign(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& settings, int& drop_level,
                   int& drop_row, bool every_problem = false);

/// Which rows of a level rowProducts computes (the others are left untouched).
enum class Rows { All, Inactive, Active };

/// out = A_k y over the rows in use of general level k (those of `which`), from the row nonzero lists.
void rowProducts(const SolverWorkspace& w, const Hierarchy& h, int k, const Eigen::VectorXd& y,
                 Eigen::VectorXd& out, Rows which);

/// A x on the inactive rows (the active rows' values are first read after a full step, which recomputes
/// them) and the homotopy violation of those x violates: the point is feasible for the relaxed rows
/// lb ≤ A x − v_h ≤ ub, v_h shrinking to 0 along the steps (no phase 1). At a start, and after x jumps.
void startHomotopy(SolverWorkspace& w, const Hierarchy& h);

/// Anti-cycling (solver_cycling.cpp). Forgets every mark (after progress).
void clearCyclingMarks(SolverWorkspace& w);

/// Holds every row dropped since the last progress that is active again.
void holdReturnedRows(SolverWorkspace& w, const Hierarchy& h);

/// How a working-set optimum compares with the best one so far (lexicographically, beyond roundoff).
enum class Progress { Better, Same, Worse };

/// At a full step (w.s = A x on every row): compares the working-set optimum with the best one so far, by
/// more than the roundoff of the level objectives (Better: it becomes the best). Also marks the levels
/// satisfied to roundoff (w.level_satisfied), whose problems the sign test skips (objectives_ready: they
/// are already there, levelObjectives ran at this point).
Progress compareWithBest(SolverWorkspace& w, const Hierarchy& h, bool objectives_ready = false);

/// The level objectives at w.s (w.cur_f, w.cur_eps) and the levels satisfied to roundoff
/// (w.level_satisfied), without comparing them with the best.
void levelObjectives(SolverWorkspace& w, const Hierarchy& h);

/// Drops row `row` of general level `level` (−1: simple bound `row`) from the working set, marks it dropped
/// for the anti-cycling rule. A dropped row keeps its current violation as homotopy violation.
void dropRow(SolverWorkspace& w, Hierarchy& h, int level, int row);

/// At a working-set optimum where the sign test found no row to drop but held rows of wrong sign: the
/// first problem whose first-order condition on the cone of the levels above fails is descended along
/// the nearest direction that condition gives (solver_descent.cpp): x jumps and the working set becomes the
/// rows at their bounds there. Returns false when every problem is optimal to first order (then
/// w.held_wrong_sign = 0) or no step beyond roundoff exists (w.held_wrong_sign kept).
bool descendWhereNotOptimal(SolverWorkspace& w, Hierarchy& h);

/// min ‖A μ − f‖ over μ ≥ 0 for the c.cols columns of c.A (n rows) and c.f, by Lawson and Hanson's
/// active-set method on a QR of the passive columns that is updated, not refactored, as they change; μ in
/// c.mu, the residual f − A μ in c.r. No allocation once sized by reserveNonNegativeLeastSquares.
void nonNegativeLeastSquares(DescentWorkspace& c, int n);
/// Sizes the non-negative least squares of `c` for up to nv rows and `generators` columns.
void reserveNonNegativeLeastSquares(DescentWorkspace& c, int nv, int generators);

/// Back to x and the working set before the last descent.
void undoDescent(SolverWorkspace& w, Hierarchy& h);

/// Parametric warm start (solver_parametric.cpp, docs/hqp-solver.md "Parametric warm start").
/// Sizes w.path for the reserved capacities (allocates).
void reservePath(SolverWorkspace& w, const Hierarchy& shape);

/// At a warm start: whether the previous solve left multipliers for this hierarchy's shape and equality
/// rows; if so the path starts at them for the rows whose status the guess keeps (0 for the others).
bool startPath(SolverWorkspace& w, const Hierarchy& h);

/// A row of the guess whose multiplier turns to the wrong sign at step t of the current step.
struct Crossing {
  double t = 2.0;      ///< fraction of the step x → xs (≥ 1: none before the full step)
  int level = -2;      ///< hierarchy level (0: the bounds when present), −2: none
  int row = -1;
};

/// On the path, after the ratio test: the working set's multipliers at its optimum xs for this solve's
/// data (w.lam_lex; w.s becomes A xs on every row), and the first row from the guess whose multiplier,
/// moving linearly from the path's towards them, turns wrong along the step. Leaves findWrongSign's
/// answer at xs in w.path for the full step.
Crossing findCrossing(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& settings);

/// The crossing row leaves at its step t: the path's multipliers move there, the row's is 0 and no longer
/// the guess's, and the sign test at xs no longer holds for the full step.
void leavePath(SolverWorkspace& w, const Hierarchy& h, const Crossing& cross);

/// Moves the path's multipliers the fraction t of the step towards the working set's at xs.
void advancePath(SolverWorkspace& w, const Hierarchy& h, double t);

/// At the end of a solve: keeps the final statuses and multipliers for the next warm start when solved.
void rememberPathEnd(SolverWorkspace& w, const Hierarchy& h, bool solved);

/// Formats why a solve stopped at `limit` ("iteration cap", "time budget") into w.message: the row
/// dropped most often and the number of rows held.
void describeCap(SolverWorkspace& w, const Hierarchy& h, const char* limit);

/// Violations (from w.s, which must hold A x at the final x on every row in use), their norms and the
/// per-level multipliers for the accessors.
void computeOutputs(SolverWorkspace& w, const Hierarchy& h);

}  // namespace stride::hqp::detail
