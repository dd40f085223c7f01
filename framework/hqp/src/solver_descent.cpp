// The first-order test of each problem on the cone of the levels above, and the step it gives where the
// sign test cannot be trusted (docs/hqp-solver.md, "Degenerate optima").
//
// When rows were held on a wrong sign, the sign test cannot tell an optimum from a point where the hold
// stopped the descent: in a dependent working set its multipliers are one representation among many.
// Problem l's own first-order condition can: at x, the directions that keep every level above at its
// optimum form the polyhedral cone
//   T = { d : a_i·d = 0 (rows of levels < l violated at x, equality rows), σ_i a_i·d ≥ 0 (rows of levels < l
//         and simple bounds at a bound, σ_i = +1 at the lower, −1 at the upper) },
// and x is optimal for problem l iff g_l·d ≥ 0 on T, g_l = Σ_i w_i² v_i a_i (v the violation of level l's
// rows), i.e. iff g_l is in the dual cone: g_l = Σ_E a_i ν_i + Σ_C σ_i a_i μ_i with μ ≥ 0. The nearest such
// combination is a non-negative least-squares problem (equality generators enter as ±a_i); its residual r
// is zero at an optimum, else d = −r is in T (the NNLS optimality conditions) and descends: g_l·d = −‖r‖².
// The step goes along d to the minimum of level l's objective or to the first row of a level above that
// reaches a bound; the working set becomes the rows at or beyond a bound there, where every level's
// working-set objective equals its true one. The loop's next working-set optimum is then no worse than the
// jump's point, better than the best so far; when roundoff makes it not better, solve() undoes the jump.
#include "solver_internal.hpp"

#include <Eigen/Householder>
#include <Eigen/Jacobi>

#include <algorithm>
#include <cmath>
#include <limits>

namespace stride::hqp::detail {

namespace {

/// A row is at its bound (in the cone, and in the working set after the step) within this of the size of
/// the terms of its value, Σ_j |a_ij x_j| + |b|: a wider band than the roundoff, so that a row the loop left
/// at its bound to roundoff never blocks the step at a zero length.
constexpr double kAtBound = 1e-9;

/// The problem is stationary when the NNLS residual is below this of its gradient.
constexpr double kStationary = 1e-6;

/// A generator a is crossed by d when a·d < −kConeRoundoff ‖a‖ ‖d‖.
constexpr double kConeRoundoff = 1e-9;

/// Share of the progress test's roundoff on a level above that a descent may use.
constexpr double kKeptShare = 1e-3;

/// Columns of the non-negative least squares whose pivot is below this of the largest are dependent.
constexpr double kRank = 1e-12;

/// Keeps x and the working set (w.descent.saved_*) to come back to when a descent turns out roundoff's.
void saveWorkingSet(SolverWorkspace& w, const Hierarchy& h) {
  DescentWorkspace& c = w.descent;
  c.saved_x.head(h.n) = w.x.head(h.n);
  if (h.has_bounds) std::copy_n(h.bounds.status.begin(), h.bounds.count, c.saved_bounds.begin());
  for (std::size_t k = 0; k < h.levels.size(); ++k)
    std::copy_n(h.levels[k].status.begin(), h.levels[k].rows, c.saved_status[k].begin());
}

/// Where value s stands: Lower/Upper at or beyond that bound (within tol), Equality when lb == ub, else
/// Inactive.
RowStatus sideOf(double s, double lb, double ub, double tol) {
  if (lb == ub) return RowStatus::Equality;
  if (s <= lb + tol) return RowStatus::Lower;
  if (s >= ub - tol) return RowStatus::Upper;
  return RowStatus::Inactive;
}

/// Where a bound (k = −1) or row stands for the cone: its side within tol, or the side a retry forced.
RowStatus coneSide(const SolverWorkspace& w, int k, int i, double s, double lb, double ub, double tol) {
  const RowStatus side = sideOf(s, lb, ub, tol);
  if (side != RowStatus::Inactive) return side;
  return k < 0 ? w.descent.forced_b[i] : w.descent.forced[k][i];
}

/// Appends a column to the cone's generators: row i of general level k (or unit vector e_j when k < 0),
/// times sign.
void addGenerator(SolverWorkspace& w, const Hierarchy& h, int k, int i, double sign) {
  DescentWorkspace& c = w.descent;
  auto col = c.A.col(c.cols++).head(h.n);
  if (k < 0) {
    col.setZero();
    col[i] = sign;
  } else {
    col = sign * h.levels[k].A.row(i).head(h.n).transpose();
  }
}

/// The generators of T for problem l (columns of w.descent.A) at w.x, w.s.
void buildCone(SolverWorkspace& w, const Hierarchy& h, int l) {
  DescentWorkspace& c = w.descent;
  c.cols = 0;
  if (h.has_bounds) {
    const SimpleBounds& b = h.bounds;
    for (int i = 0; i < b.count; ++i) {
      const int j = b.index[i];
      const double tol = kAtBound * std::abs(w.x[j]);
      const RowStatus side = coneSide(w, -1, i, w.x[j], b.lb[i], b.ub[i], tol);
      if (side == RowStatus::Equality) {  // fixed for good: zero in every direction
        addGenerator(w, h, -1, j, 1.0);
        addGenerator(w, h, -1, j, -1.0);
      } else if (side != RowStatus::Inactive) {
        addGenerator(w, h, -1, j, side == RowStatus::Lower ? 1.0 : -1.0);
      }
    }
  }
  for (int k = 0; k < l; ++k) {
    const GeneralLevel& lev = h.levels[k];
    for (int i = 0; i < lev.rows; ++i) {
      const double s = w.s[k][i];
      const double b = std::clamp(s, lev.lb[i], lev.ub[i]);
      const double tol = kAtBound * rowTerms(w, k, i, b);
      const RowStatus side = coneSide(w, k, i, s, lev.lb[i], lev.ub[i], tol);
      if (side == RowStatus::Inactive) continue;
      const bool violated = s < lev.lb[i] - tol || s > lev.ub[i] + tol;
      if (violated || side == RowStatus::Equality) {  // kept: a_i·d = 0
        addGenerator(w, h, k, i, 1.0);
        addGenerator(w, h, k, i, -1.0);
      } else {
        addGenerator(w, h, k, i, side == RowStatus::Lower ? 1.0 : -1.0);
      }
    }
  }
}

/// g_l = Σ_i w_i² v_i a_i over level l's rows (w.descent.f), its violations at w.s.
void levelGradient(SolverWorkspace& w, const Hierarchy& h, int l) {
  const GeneralLevel& lev = h.levels[l];
  auto g = w.descent.f.head(h.n);
  g.setZero();
  for (int i = 0; i < lev.rows; ++i) {
    const double s = w.s[l][i];
    const double v = s - std::clamp(s, lev.lb[i], lev.ub[i]);
    if (v != 0.0) g += (lev.weight[i] * lev.weight[i] * v) * lev.A.row(i).head(h.n).transpose();
  }
}

}  // namespace

// The passive set's QR, kept up to date as generators enter and leave (Lawson and Hanson's method only
// ever appends one column or deletes some): A_P = Q R with Q explicit (c.qq, n × n), R upper triangular
// (c.qr, p columns in the order of c.list) and y = Qᵀ f (c.qrhs). An update costs O(n²), a new QR of the
// passive columns O(n p²) — that refactorisation at every step made the test cost 75 ms on a 81-variable
// walking problem after a push.

namespace {

/// Q = I, y = f, no passive column.
void startPassive(DescentWorkspace& c, int n) {
  c.qq.topLeftCorner(n, n).setIdentity();
  c.qrhs.head(n) = c.f.head(n);
}

/// Appends generator i as passive column p; false (nothing changed) when it depends on the passive ones
/// to kRank of its norm.
bool appendPassive(DescentWorkspace& c, int n, int p, int i) {
  if (p >= n) return false;
  auto v = c.qcol.head(n);
  v.noalias() = c.qq.topLeftCorner(n, n).transpose() * c.A.col(i).head(n);
  if (v.tail(n - p).norm() <= kRank * c.A.col(i).head(n).norm()) return false;
  double tau = 0.0, beta = 0.0;
  v.segment(p, n - p).makeHouseholderInPlace(tau, beta);
  const auto essential = v.segment(p + 1, n - p - 1);
  c.qrhs.segment(p, n - p).applyHouseholderOnTheLeft(essential, tau, c.qwork.data());
  c.qq.block(0, p, n, n - p).applyHouseholderOnTheRight(essential, tau, c.qwork.data());
  c.qr.col(p).head(p) = v.head(p);
  c.qr(p, p) = beta;
  c.qr.col(p).segment(p + 1, n - p - 1).setZero();
  c.list[p] = i;
  return true;
}

/// Deletes passive column q of p: the columns after it shift left and Givens rotations restore R's
/// triangle (and Q, y with it).
void deletePassive(DescentWorkspace& c, int n, int p, int q) {
  for (int j = q; j + 1 < p; ++j) {
    c.qr.col(j).head(j + 2) = c.qr.col(j + 1).head(j + 2);
    c.list[j] = c.list[j + 1];
  }
  for (int j = q; j + 1 < p; ++j) {
    Eigen::JacobiRotation<double> G;
    G.makeGivens(c.qr(j, j), c.qr(j + 1, j));
    c.qr.middleCols(j, p - 1 - j).applyOnTheLeft(j, j + 1, G.adjoint());
    c.qr(j + 1, j) = 0.0;
    c.qrhs.head(n).applyOnTheLeft(j, j + 1, G.adjoint());
    c.qq.topLeftCorner(n, n).applyOnTheRight(j, j + 1, G);
  }
  c.qr.col(p - 1).head(p).setZero();
}

/// z_P = argmin ‖A_P z − f‖ = R⁻¹ y (the first p entries) into c.z (the passive generators' entries).
void passiveLeastSquares(DescentWorkspace& c, int p) {
  for (int j = p - 1; j >= 0; --j) {
    double s = c.qrhs[j];
    for (int q = j + 1; q < p; ++q) s -= c.qr(j, q) * c.qz[q];
    c.qz[j] = s / c.qr(j, j);
  }
  for (int q = 0; q < p; ++q) c.z[c.list[q]] = c.qz[q];
}

}  // namespace

void reserveNonNegativeLeastSquares(DescentWorkspace& c, int nv, int generators) {
  c.A.setZero(std::max(nv, 1), generators);
  for (auto* v : {&c.f, &c.r, &c.qrhs, &c.qz, &c.qcol, &c.qwork}) v->setZero(nv + 1);
  for (auto* v : {&c.mu, &c.z, &c.wgrad}) v->setZero(generators);
  c.passive.assign(generators, 0);
  c.list.assign(nv + 1, 0);  // the passive set never exceeds the variables
  c.qq.setZero(std::max(nv, 1), std::max(nv, 1));
  c.qr.setZero(std::max(nv, 1), nv + 1);
}

void nonNegativeLeastSquares(DescentWorkspace& c, int n) {
  constexpr char kZero = 0, kPassive = 1, kDependent = 2;
  const int m = c.cols;
  auto mu = c.mu.head(m);
  mu.setZero();
  std::fill(c.passive.begin(), c.passive.begin() + m, kZero);
  startPassive(c, n);
  int p = 0;
  auto r = c.r.head(n);
  r = c.f.head(n);
  for (int outer = 0; outer < 3 * m + 10 && p < n; ++outer) {
    // The most positive gradient Aᵀ r among the zero multipliers enters.
    auto wgrad = c.wgrad.head(m);
    wgrad.noalias() = c.A.topLeftCorner(n, m).transpose() * r;
    const double wtol = 1e-12 * (1.0 + wgrad.cwiseAbs().maxCoeff());
    int enter = -1;
    for (int q = 0; q < m; ++q)
      if (c.passive[q] == kZero && wgrad[q] > wtol && (enter < 0 || wgrad[q] > wgrad[enter])) enter = q;
    if (enter < 0) break;
    if (!appendPassive(c, n, p, enter)) {
      c.passive[enter] = kDependent;
      continue;
    }
    c.passive[enter] = kPassive;
    ++p;
    for (int inner = 0; inner <= m; ++inner) {
      passiveLeastSquares(c, p);
      double alpha = 1.0;
      bool all_positive = true;
      for (int q = 0; q < p; ++q) {
        const int i = c.list[q];
        if (c.z[i] > 0.0) continue;
        all_positive = false;
        alpha = std::min(alpha, mu[i] / (mu[i] - c.z[i]));
      }
      if (all_positive) {
        for (int q = 0; q < p; ++q) mu[c.list[q]] = c.z[c.list[q]];
        break;
      }
      for (int q = 0; q < p; ++q) mu[c.list[q]] += alpha * (c.z[c.list[q]] - mu[c.list[q]]);
      for (int q = p - 1; q >= 0; --q) {  // from the back: the positions before q stay valid
        const int i = c.list[q];
        if (mu[i] > 1e-15) continue;
        mu[i] = 0.0;
        c.passive[i] = kZero;
        deletePassive(c, n, p--, q);
      }
      for (int q = 0; q < m; ++q)  // the span shrank: dependent generators may enter again
        if (c.passive[q] == kDependent) c.passive[q] = kZero;
      if (p == 0) break;
    }
    r = c.f.head(n);
    r.noalias() -= c.A.topLeftCorner(n, m) * mu;
  }
}

namespace {

/// Whether d = −r is in the cone: every generator's a·d ≥ 0, to the roundoff of the products (the NNLS's
/// optimality conditions, which its iteration limits could have cut short).
bool inCone(DescentWorkspace& c, int n) {
  const int m = c.cols;
  auto wgrad = c.wgrad.head(m);
  wgrad.noalias() = c.A.topLeftCorner(n, m).transpose() * c.d.head(n);
  const double scale = c.d.head(n).norm();
  for (int q = 0; q < m; ++q)
    if (wgrad[q] < -kConeRoundoff * scale * c.A.col(q).head(n).norm()) return false;
  return true;
}

/// Level l's objective φ(α) = Σ (w_i v_i(α))² along x + α d and its slope φ'(α) = 2 Σ w_i² v_i(α) t_i,
/// with t = A_l d (c.t) and v the violation.
struct AlongDirection {
  double value = 0.0, slope = 0.0;
};

AlongDirection along(const SolverWorkspace& w, const Hierarchy& h, int l, double alpha) {
  const GeneralLevel& lev = h.levels[l];
  AlongDirection r;
  for (int i = 0; i < lev.rows; ++i) {
    const double si = w.s[l][i] + alpha * w.descent.t[i];
    const double wv = lev.weight[i] * (si - std::clamp(si, lev.lb[i], lev.ub[i]));
    r.value += wv * wv;
    r.slope += 2.0 * lev.weight[i] * wv * w.descent.t[i];
  }
  return r;
}

/// Whether the levels above l keep their objective at x + α d (c.d), to the roundoff of the progress test:
/// the cone keeps them to first order, this checks what the roundoff of the NNLS and the cone's band leave.
bool levelsAboveKept(const SolverWorkspace& w, const Hierarchy& h, int l, double alpha) {
  for (int k = 0; k < l; ++k) {
    const GeneralLevel& lev = h.levels[k];
    double f0 = 0.0, f1 = 0.0;
    for (int i = 0; i < lev.rows; ++i) {
      const double s0 = w.s[k][i];
      const double s1 = s0 + alpha * lev.A.row(i).head(h.n).dot(w.descent.d.head(h.n));
      const double v0 = lev.weight[i] * (s0 - std::clamp(s0, lev.lb[i], lev.ub[i]));
      const double v1 = lev.weight[i] * (s1 - std::clamp(s1, lev.lb[i], lev.ub[i]));
      f0 += v0 * v0;
      f1 += v1 * v1;
    }
    // Within a small part of the roundoff the progress test allows (a step of length 1e8 along a direction
    // the NNLS's roundoff tilted by 1e-12 moved a level above by all of it, and the next optimum was
    // Worse); the few descents of a solve cannot add up to more than a small part of it either.
    if (f1 > f0 + kKeptShare * w.cur_eps[k]) return false;
  }
  return true;
}

/// Longest step along d (c.d) that keeps the bounds and the rows of levels < l within their bounds: ∞ when
/// none limits it.
/// The bound (level −1) or row that limits it is left in c.limit_*.
double longestStep(SolverWorkspace& w, const Hierarchy& h, int l) {
  DescentWorkspace& c = w.descent;
  double amax = std::numeric_limits<double>::infinity();
  c.limit_level = -2;
  auto limit = [&](int k, int i, double s, double t, double lb, double ub, double tol) {
    // A row of the cone moves along or away from the bound it is at, and may reach the other one.
    const RowStatus side = coneSide(w, k, i, s, lb, ub, tol);
    if (side == RowStatus::Equality || (side == RowStatus::Lower && t <= 0.0) || (side == RowStatus::Upper && t >= 0.0))
      return;
    if ((s < lb - tol || s > ub + tol)) return;  // violated: kept where it is (a·d = 0)
    const double a = t > 0.0 ? (ub - s) / t : t < 0.0 ? (lb - s) / t : amax;
    if (a >= amax) return;
    amax = a;
    c.limit_level = k;
    c.limit_row = i;
    c.limit_side = t > 0.0 ? RowStatus::Upper : RowStatus::Lower;
  };
  if (h.has_bounds)
    for (int i = 0; i < h.bounds.count; ++i) {
      const int j = h.bounds.index[i];
      limit(-1, i, w.x[j], c.d[j], h.bounds.lb[i], h.bounds.ub[i], kAtBound * std::abs(w.x[j]));
    }
  for (int k = 0; k < l; ++k) {
    const GeneralLevel& lev = h.levels[k];
    for (int i = 0; i < lev.rows; ++i) {
      const double s = w.s[k][i];
      const double t = lev.A.row(i).head(h.n).dot(c.d.head(h.n));
      limit(k, i, s, t, lev.lb[i], lev.ub[i], kAtBound * rowTerms(w, k, i, std::clamp(s, lev.lb[i], lev.ub[i])));
    }
  }
  return std::max(0.0, amax);
}

/// The minimiser of level l's convex piecewise-quadratic objective along d on [0, amax] (φ'(0) < 0): the
/// zero of the non-decreasing slope by bisection, ends doubled outwards first when amax is ∞.
double lineMinimum(const SolverWorkspace& w, const Hierarchy& h, int l, double amax) {
  double lo = 0.0, hi = amax;
  if (!std::isfinite(hi)) {
    hi = 1.0;
    for (int i = 0; i < 200 && along(w, h, l, hi).slope < 0.0; ++i) hi *= 2.0;
  }
  if (along(w, h, l, hi).slope <= 0.0) return hi;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (along(w, h, l, mid).slope < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

/// After x jumped: every bound and row takes the side it stands on (within kAtBound), the others are
/// inactive and strictly inside.
void workingSetAtPoint(SolverWorkspace& w, Hierarchy& h) {
  if (h.has_bounds) {
    SimpleBounds& b = h.bounds;
    for (int i = 0; i < b.count; ++i) {
      const double xj = w.x[b.index[i]];
      b.status[i] = sideOf(xj, b.lb[i], b.ub[i], kAtBound * std::abs(xj));
    }
  }
  for (int k = 0; k < static_cast<int>(h.levels.size()); ++k) {
    GeneralLevel& lev = h.levels[k];
    rowProducts(w, h, k, w.x, w.s[k], Rows::All);
    for (int i = 0; i < lev.rows; ++i) {
      const double s = w.s[k][i];
      lev.status[i] = sideOf(s, lev.lb[i], lev.ub[i], kAtBound * rowTerms(w, k, i, std::clamp(s, lev.lb[i], lev.ub[i])));
      w.vh[k][i] = 0.0;
    }
  }
}

/// How problem l's first-order test ended.
enum class Descent {
  Optimal,    ///< the NNLS residual is zero, or the slope along it is not negative: x is optimal for l
  Descended,  ///< x moved along the descent (the working set is the rows at their bounds there)
  Stuck,      ///< a descent exists, but every step along it is cut below the objective's roundoff
};

/// Problem l's first-order test and step. A row of a level above just inside its bound can cut the step to
/// nothing; it then joins the cone at that bound (the direction may no longer cross it) and the test is
/// repeated, a few times at most.
Descent descendProblem(SolverWorkspace& w, Hierarchy& h, int l) {
  constexpr int kRetries = 8;
  DescentWorkspace& c = w.descent;
  const int n = h.n;
  const GeneralLevel& lev = h.levels[l];
  std::fill(c.forced_b.begin(), c.forced_b.end(), RowStatus::Inactive);
  for (auto& f : c.forced) std::fill(f.begin(), f.end(), RowStatus::Inactive);
  levelGradient(w, h, l);
  const double f0 = along(w, h, l, 0.0).value;
  for (int attempt = 0; attempt <= kRetries; ++attempt) {
    buildCone(w, h, l);
    nonNegativeLeastSquares(c, n);
    c.d.head(n) = -c.r.head(n);
    // A residual at the NNLS's roundoff is no descent (8e-9 next to a gradient of 3e-2 pointed nowhere).
    if (c.r.head(n).norm() <= kStationary * c.f.head(n).norm()) return Descent::Optimal;
    if (!inCone(c, n)) return Descent::Stuck;  // the NNLS stopped short of its optimality conditions
    for (int i = 0; i < lev.rows; ++i) c.t[i] = lev.A.row(i).head(n).dot(c.d.head(n));
    if (along(w, h, l, 0.0).slope >= 0.0) return Descent::Optimal;
    const double amax = longestStep(w, h, l);
    const double alpha = lineMinimum(w, h, l, amax);
    // The decrease must stand out of the roundoff the progress test allows on this level's objective.
    if (alpha > 0.0 && f0 - along(w, h, l, alpha).value > w.cur_eps[l]) {
      if (!levelsAboveKept(w, h, l, alpha)) return Descent::Stuck;
      saveWorkingSet(w, h);
      w.x.head(n) += alpha * c.d.head(n);
      workingSetAtPoint(w, h);
      return Descent::Descended;
    }
    if (c.limit_level == -2) return Descent::Optimal;  // nothing cut the step: the descent is roundoff
    (c.limit_level < 0 ? c.forced_b[c.limit_row] : c.forced[c.limit_level][c.limit_row]) = c.limit_side;
  }
  return Descent::Stuck;
}

}  // namespace

void undoDescent(SolverWorkspace& w, Hierarchy& h) {
  const DescentWorkspace& c = w.descent;
  w.x.head(h.n) = c.saved_x.head(h.n);
  if (h.has_bounds) std::copy_n(c.saved_bounds.begin(), h.bounds.count, h.bounds.status.begin());
  for (std::size_t k = 0; k < h.levels.size(); ++k) {
    std::copy_n(c.saved_status[k].begin(), h.levels[k].rows, h.levels[k].status.begin());
    w.vh[k].head(h.levels[k].rows).setZero();
  }
  setupVariables(w, h);
  startHomotopy(w, h);
  w.valid_levels = 0;
  w.gram_valid = false;
  w.gram_only = false;
}

bool descendWhereNotOptimal(SolverWorkspace& w, Hierarchy& h) {
  bool stuck = false;
  // Every problem is tested, not only those where a row is held: the rows a problem above decided on a
  // correct sign stay active below it, and in a dependent working set that decision is itself one
  // representation's (0072 of the vertex family at seed 7001 ended there at a worse optimum).
  for (int l = 0; l < static_cast<int>(h.levels.size()); ++l) {
    if (w.level_satisfied[l]) continue;
    const Descent result = descendProblem(w, h, l);
    if (result == Descent::Stuck) stuck = true;
    if (result != Descent::Descended) continue;  // Optimal: the held rows' wrong sign was the representation's
    setupVariables(w, h);
    startHomotopy(w, h);
    w.valid_levels = 0;
    w.gram_valid = false;
    w.gram_only = false;
    return true;
  }
  if (!stuck) w.held_wrong_sign = 0;  // every problem with a held wrong sign is optimal to first order
  return false;
}

}  // namespace stride::hqp::detail
