// Anti-cycling of the active-set loop (docs/hqp-solver.md, "Anti-cycling"): the progress test on the
// lexicographic objective at the working-set optima, the rows it holds, and the reason reported at the cap.
//
// Termination: at each full step x is the optimum of the working set W, and F(W) — each level's objective
// there — depends on W only. The best F seen so far is kept; a full step that improves on it by more than
// the roundoff of F is progress and forgets every mark. Otherwise each row dropped since the last progress
// that is active again is held: the sign test no longer drops it until the next progress. Between two
// progress steps every row is thus dropped at most once (a drop needs it active and not held; being active
// again at a full step holds it), so at most R drops and R additions each follow; and F strictly decreases
// from one progress step to the next, so no working set is the optimum of two of them. Both counts are
// finite: the loop ends, at Solved, without relying on the iteration cap. A full step worse than the best
// (in exact arithmetic impossible; roundoff judged 1e-24 worse than 1e-25) is no progress, like an equal
// one: undoing the drop before it, as once done, moved x back to a bound and lost more than it saved.
#include "solver_internal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stride::hqp::detail {

namespace {

/// Relative roundoff allowed on each residual w (a x − b) when comparing level objectives: a few hundred
/// units in the last place of Σ_j |a_ij x_j| + |b| (dot products over up to ~100 variables).
constexpr double kResidualRoundoff = 1e-13;

/// Relative roundoff allowed on a level objective itself.
constexpr double kObjectiveRoundoff = 1e-10;

/// A level whose residuals are all within this of Σ_j |a_ij x_j| + |b| (root-sum-square) is satisfied:
/// its problem's multipliers, linear in those residuals, are zero but for roundoff.
constexpr double kSatisfied = 1e-10;

}  // namespace

void clearCyclingMarks(SolverWorkspace& w) {
  if (!w.any_dropped) return;
  for (std::size_t q = 0; q < w.dropped.size(); ++q) {
    std::fill(w.dropped[q].begin(), w.dropped[q].end(), 0);
    std::fill(w.held[q].begin(), w.held[q].end(), 0);
  }
  w.any_dropped = false;
}

void holdReturnedRows(SolverWorkspace& w, const Hierarchy& h) {
  if (!w.any_dropped) return;
  const int hb = h.has_bounds ? 1 : 0;
  auto hold = [&](int q, int i, RowStatus s) {
    if (w.dropped[q][i] && isActive(s)) w.held[q][i] = 1;
  };
  for (int i = 0; hb && i < h.bounds.count; ++i) hold(0, i, h.bounds.status[i]);
  for (int k = 0; k < static_cast<int>(h.levels.size()); ++k)
    for (int i = 0; i < h.levels[k].rows; ++i) hold(k + hb, i, h.levels[k].status[i]);
}

void levelObjectives(SolverWorkspace& w, const Hierarchy& h) {
  const int L = static_cast<int>(h.levels.size());
  for (int k = 0; k < L; ++k) {
    const GeneralLevel& lev = h.levels[k];
    double f = 0.0, e = 0.0, zero = 0.0;
    for (int i = 0; i < lev.rows; ++i) {
      const double si = w.s[k][i];
      const RowStatus st = lev.status[i];
      const double b = !isActive(st) ? std::clamp(si, lev.lb[i], lev.ub[i]) : st == RowStatus::Upper ? lev.ub[i] : lev.lb[i];
      const double r = lev.weight[i] * (si - b);
      // The residual's roundoff scales with the terms it sums, Σ_j |a_ij x_j| + |b|, not with |a x|: rows
      // that cancel to ~0 (1e-29 next to 3e-29 on the walking controller's orientation level) are noise.
      const double terms = rowTerms(w, k, i, b);
      const double d = kResidualRoundoff * lev.weight[i] * terms;
      const double z = kSatisfied * lev.weight[i] * terms;
      f += r * r;
      e += d * (2.0 * std::abs(r) + d);
      zero += z * z;
    }
    // Below a satisfied level's floor, objectives are roundoff (1e-26 next to 6e-26 between two working
    // sets of the same optimum).
    w.cur_f[k] = f;
    w.cur_eps[k] = std::max(e + kObjectiveRoundoff * f, zero);
    w.level_satisfied[k] = f <= zero ? 1 : 0;
  }
}

Progress compareWithBest(SolverWorkspace& w, const Hierarchy& h, bool objectives_ready) {
  const int L = static_cast<int>(h.levels.size());
  if (!objectives_ready) levelObjectives(w, h);
  bool better = !w.have_best;
  for (int k = 0; k < L && !better; ++k) {
    const double tol = w.cur_eps[k] + kObjectiveRoundoff * w.best_f[k];
    if (w.cur_f[k] < w.best_f[k] - tol) better = true;
    else if (w.cur_f[k] > w.best_f[k] + tol) return Progress::Worse;
  }
  if (!better) return Progress::Same;
  w.best_f.head(L) = w.cur_f.head(L);
  w.have_best = true;
  return Progress::Better;
}

void dropRow(SolverWorkspace& w, Hierarchy& h, int level, int row) {
  const int q = level + (h.has_bounds ? 1 : 0);
  w.dropped[q][row] = 1;
  ++w.drops[q][row];
  w.any_dropped = true;
  if (level == -1) {
    h.bounds.status[row] = RowStatus::Inactive;
    w.valid_levels = std::min(w.valid_levels, freeVariable(w, h, row));
    return;
  }
  const GeneralLevel& lev = h.levels[level];
  h.levels[level].status[row] = RowStatus::Inactive;
  const double si = w.s[level][row];
  w.vh[level][row] = si - std::clamp(si, lev.lb[row], lev.ub[row]);
  w.valid_levels = std::min(w.valid_levels, level);
}

void describeCap(SolverWorkspace& w, const Hierarchy& h, const char* limit) {
  const int hb = h.has_bounds ? 1 : 0;
  int best_q = -1, best_i = -1, most = 0, held = 0;
  for (std::size_t q = 0; q < w.drops.size(); ++q) {
    const int rows = hb && q == 0 ? h.bounds.count : h.levels[q - hb].rows;
    for (int i = 0; i < rows; ++i) {
      held += w.held[q][i];
      if (w.drops[q][i] > most) {
        most = w.drops[q][i];
        best_q = static_cast<int>(q);
        best_i = i;
      }
    }
  }
  if (best_q < 0) {
    std::snprintf(w.message, sizeof(w.message), "%s reached while adding rows (no row was dropped)", limit);
    return;
  }
  if (hb && best_q == 0) {
    std::snprintf(w.message, sizeof(w.message),
                  "%s reached; most dropped: simple bound %d (variable %d), %d times; %d rows held", limit, best_i, h.bounds.index[static_cast<std::size_t>(best_i)], most, held);
    return;
  }
  const GeneralLevel& lev = h.levels[best_q - hb];
  std::snprintf(w.message, sizeof(w.message),
                "%s reached; most dropped: level %d%s%s%s, row %d, %d times; %d rows held", limit, best_q,
                lev.name.empty() ? "" : " (", lev.name.c_str(), lev.name.empty() ? "" : ")", best_i, most, held);
}

}  // namespace stride::hqp::detail
