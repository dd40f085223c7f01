// Parametric warm start (docs/hqp-solver.md, "Parametric warm start").
//
// A control loop solves a sequence of hierarchies whose data move from one cycle to the next, and starts
// each from the previous working set W₀ and point x₀. The primal loop walks the straight line from x₀ to
// the optimum of W₀ for the new data and lets every row it crosses enter — after a push, dozens of rows
// at step lengths of 1e-4 that leave again one by one once the line's end is reached. Read instead as a
// path in the data, from the previous cycle's (where x₀, W₀ were optimal with the multipliers λ₀) to this
// one's: for a fixed working set both the optimum and the multipliers are affine along it, so the same
// line x₀ → xs carries the multipliers linearly from λ₀ to those of W at xs, λ₁. A row whose multiplier
// reaches zero on the way leaves there, before the rows the line would cross after that point block it;
// a row that blocks enters with multiplier zero. This is the online active-set strategy of qpOASES
// (Ferreau, Bock, Diehl 2008) carried over to the lexicographic multipliers: each row is judged in the
// first problem where its multiplier at xs is significant, as the sign test does.
//
// The path only orders the changes: it ends at the first full step, and the loop goes on from there with
// its own sign test and anti-cycling rule, so the result is the loop's optimum whatever the path did.
// Rows added on the path are not dropped by it (a bound that enters at a zero step with a multiplier
// heading the wrong way would otherwise leave and enter forever): each row of the guess leaves at most
// once, and the path ends after finitely many changes.
#include "solver_internal.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace stride::hqp::detail {

namespace {

/// Rows in use of hierarchy level q (0: the bounds when present).
int rowsOf(const Hierarchy& h, int q) {
  const int hb = h.has_bounds ? 1 : 0;
  return hb && q == 0 ? h.bounds.count : h.levels[q - hb].rows;
}

/// Status of row i of hierarchy level q.
RowStatus statusOf(const Hierarchy& h, int q, int i) {
  const int hb = h.has_bounds ? 1 : 0;
  return hb && q == 0 ? h.bounds.status[i] : h.levels[q - hb].status[i];
}

}  // namespace

void reservePath(SolverWorkspace& w, const Hierarchy& shape) {
  PathWorkspace& p = w.path;
  const int P = w.levels_out;
  const int hb = shape.has_bounds ? 1 : 0;
  p.lam.assign(P, Eigen::MatrixXd());
  p.lam_prev.assign(P, Eigen::MatrixXd());
  p.status_prev.assign(P, std::vector<RowStatus>());
  p.from_guess.assign(P, std::vector<char>());
  for (int q = 0; q < P; ++q) {
    const int cap = hb && q == 0 ? w.bounds_cap : w.level_cap[q - hb];
    p.lam[q].setZero(cap, P);
    p.lam_prev[q].setZero(cap, P);
    p.status_prev[q].assign(cap, RowStatus::Inactive);
    p.from_guess[q].assign(cap, 0);
  }
  p.rows_prev.assign(P, 0);
  p.scale.setZero(P);
  p.have_prev = false;
  p.on = false;
}

bool startPath(SolverWorkspace& w, const Hierarchy& h) {
  PathWorkspace& p = w.path;
  p.signs_ready = false;
  if (!p.have_prev || p.n_prev != h.n) return false;
  for (int q = 0; q < w.levels_out; ++q)
    if (rowsOf(h, q) != p.rows_prev[q]) return false;
  // A change of the equality rows (a contact made or broken) moves the problem too far for the last
  // optimum to start a path from: on ODE's touch-down after Test 2's second push the path cost 164 changes
  // where the plain start takes 144.
  for (int q = 0; q < w.levels_out; ++q)
    for (int i = 0; i < rowsOf(h, q); ++i)
      if ((statusOf(h, q, i) == RowStatus::Equality) != (p.status_prev[q][i] == RowStatus::Equality)) return false;
  for (int q = 0; q < w.levels_out; ++q) {
    const int m = rowsOf(h, q);
    p.lam[q].topRows(m).setZero();
    for (int i = 0; i < m; ++i) {
      const RowStatus s = statusOf(h, q, i);
      p.from_guess[q][i] = isActive(s) ? 1 : 0;
      if (isActive(s) && s == p.status_prev[q][i]) p.lam[q].row(i) = p.lam_prev[q].row(i);
    }
  }
  return true;
}

Crossing findCrossing(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& st) {
  PathWorkspace& p = w.path;
  const int L = static_cast<int>(h.levels.size());
  const int hb = h.has_bounds ? 1 : 0;
  // The sign test at xs, as the full step would run it (the residuals' roundoff reads x). The ratio test
  // left A dx on the inactive rows.
  std::swap(w.x, w.xs);
  for (int k = 0; k < L; ++k) {
    const int m = h.levels[k].rows;
    for (int i = 0; i < m; ++i)
      if (!isActive(h.levels[k].status[i])) w.s[k][i] += w.ds[k][i];
    rowProducts(w, h, k, w.x, w.s[k], Rows::Active);
  }
  levelObjectives(w, h);
  findWrongSign(w, h, st, p.drop_level, p.drop_row, /*every_problem=*/true);
  std::swap(w.x, w.xs);
  p.signs_ready = true;
  Crossing first;
  // Without a wrong sign at xs no multiplier turns wrong on the way (each is judged where the test reads it).
  if (p.drop_level == -2) return first;

  // Each candidate is judged in the first problem where its multiplier at xs stands out of that
  // problem's roundoff (findWrongSign's kDecided), like the sign test.
  const int candidates = w.sign_end[L - 1];
  p.scale.setZero();
  for (int c = 0; c < candidates; ++c)
    for (int l = 0; l < L; ++l)
      p.scale[l] = std::max(p.scale[l], std::abs(w.lam_lex[w.sign_level[c]](w.sign_row[c], l + hb)));
  constexpr double kSignificant = 1e-8;
  for (int c = 0; c < candidates; ++c) {
    const int q = w.sign_level[c], i = w.sign_row[c];
    if (!p.from_guess[q][i]) continue;  // entered on the path: the loop after it decides
    const double sign = w.sign_upper[c] ? 1.0 : -1.0;  // signed multipliers are ≥ 0 when correct
    for (int l = std::max(0, q - hb); l < L; ++l) {
      if (w.level_satisfied[l]) continue;
      const double at_xs = sign * w.lam_lex[q](i, l + hb);
      if (std::abs(at_xs) <= std::max(st.multiplier_tolerance, kSignificant * p.scale[l])) continue;
      if (at_xs < 0.0) {
        const double now = sign * p.lam[q](i, l + hb);
        // A multiplier the path holds at zero or on the wrong side says nothing about where it turns (a row
        // weakly active at the last optimum, or one whose first significant problem changed on the way):
        // the loop after the path judges it. Dropping those at once (t = 0) cost up to 3.5 times the plain
        // start's changes on ODE cycles after a push (a touch-down: 161 against 45).
        if (now > 0.0) {
          const double t = now / (now - at_xs);
          if (t < first.t) first = Crossing{t, q, i};
        }
      }
      break;
    }
  }
  return first;
}

void advancePath(SolverWorkspace& w, const Hierarchy& h, double t) {
  PathWorkspace& p = w.path;
  for (int q = 0; q < w.levels_out; ++q) {
    const int m = rowsOf(h, q);
    p.lam[q].topRows(m) += t * (w.lam_lex[q].topRows(m) - p.lam[q].topRows(m));
  }
}

void leavePath(SolverWorkspace& w, const Hierarchy& h, const Crossing& cross) {
  PathWorkspace& p = w.path;
  advancePath(w, h, cross.t);
  p.lam[cross.level].row(cross.row).setZero();
  p.from_guess[cross.level][cross.row] = 0;
  p.signs_ready = false;
}

void rememberPathEnd(SolverWorkspace& w, const Hierarchy& h, bool solved) {
  PathWorkspace& p = w.path;
  p.on = false;
  p.signs_ready = false;
  p.have_prev = solved;
  if (!solved) return;
  p.n_prev = h.n;
  for (int q = 0; q < w.levels_out; ++q) {
    const int m = rowsOf(h, q);
    p.rows_prev[q] = m;
    p.lam_prev[q].topRows(m) = w.lam_lex[q].topRows(m);
    for (int i = 0; i < m; ++i) p.status_prev[q][i] = statusOf(h, q, i);
  }
}

}  // namespace stride::hqp::detail
