// Lexicographic multipliers from the staircase factorisation, the wrong-sign test, the reported outputs.
//
// Problem ℓ (general level ℓ with the levels above frozen at their optimum) has the stationarity condition
//   Ã_ℓᵀ r_ℓ + Σ_{j<ℓ} Ã_jᵀ λ_j^{(ℓ)} + Σ_bounds e_f λ_f^{(ℓ)} = 0,  r_ℓ = Ã_ℓ x − b̃_ℓ (active rows).
// On the free positions, Ã_ℓ = M_ℓ + Σ_{i<ℓ} G_{ℓ,i} E_i (E_i = [R_i T_i], level i's pivot equations) and
// M_ℓᵀ r_ℓ = 0, so the gradient is Σ_i E_iᵀ μ_i with μ_i = G_{ℓ,i}ᵀ r_ℓ. Each E_i = Q_{i,top}ᵀ M_i with
// M_i = Ã_i − Σ_{l<i} G_{i,l} E_l, hence going up from i = ℓ−1: y_i = Q_i [μ_i; 0], λ_i = −y_i, and
// μ_l −= G_{i,l}ᵀ y_i for l < i. The bound multipliers close the condition on the fixed columns.
#include "solver_internal.hpp"
#include "solver_householder.hpp"

#include <Eigen/Householder>

#include <algorithm>

#include <cmath>

namespace stride::hqp::detail {

namespace {

// The blocks below are small (a few rows to a few tens): plain loops over contiguous columns beat the call
// overhead of Eigen's general matrix-vector and triangular kernels at these sizes.

/// Σ_{i<n} a_i b_i with two partial sums (both lanes of a vector register).
inline double dot(const double* a, const double* b, int n) {
  double s0 = 0.0, s1 = 0.0;
  int i = 0;
  for (; i + 1 < n; i += 2) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
  }
  if (i < n) s0 += a[i] * b[i];
  return s0 + s1;
}

/// y_c = Σ_r B(r, c) x_r (or y_c −= it when subtract), c < cols, for the column-major block B of `rows`
/// rows starting at b with leading dimension ld.
inline void productTransposed(const double* b, Eigen::Index ld, int rows, int cols, const double* x, double* y,
                              bool subtract) {
  for (int c = 0; c < cols; ++c) {
    const double d = dot(b + c * ld, x, rows);
    y[c] = subtract ? y[c] - d : d;
  }
}

/// Solves Rᵀ μ = g in place (μ holds g on entry) for the upper triangular R (r × r, column-major from r0,
/// leading dimension ld): μ_c = (g_c − R(0:c, c)ᵀ μ(0:c)) / R(c, c), one contiguous column per entry.
inline void solveUpperTransposed(const double* r0, Eigen::Index ld, int r, double* mu) {
  for (int c = 0; c < r; ++c) mu[c] = (mu[c] - dot(r0 + c * ld, mu, c)) / r0[c + c * ld];
}

/// μ_i = G_{l,i}ᵀ r_l for the last level l, whose elimination multipliers G are not formed (its rows are
/// reduced through the pivot map). Since Ã_l = M_l + Σ_{i<l} G_{l,i} E_i with M_l zero on the pivot
/// positions P of the levels above, the gradient g = Ã_lᵀ r_l satisfies g_P = Σ_i E_i[:, P]ᵀ μ_i: a forward
/// substitution down the staircase, R_iᵀ μ_i = g_{P_i} − Σ_{j<i} E_j[:, P_i]ᵀ μ_j.
void lastLevelPivotMultipliers(SolverWorkspace& w, const Hierarchy& h, int l, const double* lam, double* mu_col) {
  const LevelFactor& F = w.lf[l];
  const int c0 = F.col0;
  if (c0 == 0) return;
  auto g = w.gpos.head(c0);
  g.setZero();
  const GeneralLevel& lev = h.levels[l];
  const int base = w.row_base[l];
  const std::size_t nv = static_cast<std::size_t>(w.nv_cap);
  for (int q = F.row0; q < F.row0 + F.touched; ++q) {  // untouched rows are zero on P
    const int i = w.rowmap[q];
    const double c = lev.weight[i] * lam[q];
    if (c == 0.0) continue;
    const std::size_t e0 = (base + i) * nv;
    for (int e = 0; e < w.nz_count[base + i]; ++e) {
      const int p = w.pos_of[w.nz_var[e0 + e]];
      if (p < c0) g[p] += c * w.nz_val[e0 + e];
    }
  }
  for (int i = 0; i < l; ++i) {
    const LevelFactor& Fi = w.lf[i];
    const int r = Fi.rank;
    if (r == 0) continue;
    double* mu = mu_col + Fi.row0;
    for (int c = 0; c < r; ++c) mu[c] = g[Fi.col0 + c];
    solveUpperTransposed(&w.M(Fi.row0, Fi.col0), w.M.outerStride(), r, mu);
    const int rest = c0 - Fi.col0 - r;
    if (rest > 0)
      productTransposed(&w.M(Fi.row0, Fi.col0 + r), w.M.outerStride(), r, rest, mu, &g[Fi.col0 + r], true);
  }
}

/// Start of problem l (multipliers by M row in lam, pivot-equation multipliers in mu, columns l of
/// w.lam_all, w.mu_all): its own rows' weighted residuals and the μ_i of the levels i above.
void startProblem(SolverWorkspace& w, const Hierarchy& h, int l) {
  const LevelFactor& F = w.lf[l];
  const GeneralLevel& lev = h.levels[l];
  double* lam = w.lam_all.col(l).data();
  double* mu = w.mu_all.col(l).data();
  for (int q = F.row0; q < F.row0 + F.m; ++q) {
    const int i = w.rowmap[q];
    const double b = lev.status[i] == RowStatus::Upper ? lev.ub[i] : lev.lb[i];
    lam[q] = lev.weight[i] * (w.s[l][i] - b);
  }
  if (l + 1 < static_cast<int>(h.levels.size())) {
    for (int i = 0; i < l; ++i) {
      const LevelFactor& Fi = w.lf[i];
      if (Fi.rank == 0) continue;
      if (F.touched > 0)
        productTransposed(&w.M(F.row0, Fi.col0), w.M.outerStride(), F.touched, Fi.rank, lam + F.row0,
                          mu + Fi.row0, false);
      else
        for (int c = 0; c < Fi.rank; ++c) mu[Fi.row0 + c] = 0.0;
    }
  } else {
    lastLevelPivotMultipliers(w, h, l, lam, mu);
  }
}

/// Multipliers of every problem (columns of w.lam_all) for the active rows of the levels ≤ its level. Going
/// up from the second-to-last level j: for every problem l > j, y_j = Q_j [μ_j; 0], μ_i −= G_{j,i}ᵀ y_j
/// (i < j), λ_j = −y_j. The reflectors of level j are applied to the columns of all those problems in
/// turn: the chains of dot products of different problems are independent, so they overlap (level 0's
/// reflectors serve L − 1 problems).
void allMultipliers(SolverWorkspace& w, const Hierarchy& h) {
  const int L = static_cast<int>(h.levels.size());
  for (int l = 0; l < L; ++l) startProblem(w, h, l);
  for (int j = L - 2; j >= 0; --j) {
    const LevelFactor& Fj = w.lf[j];
    if (Fj.m == 0) continue;
    for (int l = j + 1; l < L; ++l) {
      double* y = &w.lam_all(Fj.row0, l);
      const double* mu = &w.mu_all(Fj.row0, l);
      for (int q = 0; q < Fj.m; ++q) y[q] = q < Fj.rank ? mu[q] : 0.0;
    }
    for (int jj = Fj.rank - 1; jj >= 0; --jj) {
      const double* v = &w.M(Fj.row0 + jj + 1, Fj.col0 + jj);
      const int len = Fj.m - jj - 1;
      const double tau = w.tau[Fj.row0 + jj];
      inGroupsOf4(L - j - 1, [&]<int G>(int k) {  // the problems' columns, sharing the loads of v
        double* ys[G];
        for (int q = 0; q < G; ++q) ys[q] = &w.lam_all(Fj.row0 + jj, j + 1 + k + q);
        reflectColumns<G>(v, len, tau, ys);
      });
    }
    for (int l = j + 1; l < L; ++l) {
      double* y = &w.lam_all(Fj.row0, l);
      if (Fj.touched > 0) {
        for (int i = 0; i < j; ++i) {
          const LevelFactor& Fi = w.lf[i];
          if (Fi.rank == 0) continue;
          productTransposed(&w.M(Fj.row0, Fi.col0), w.M.outerStride(), Fj.touched, Fi.rank, y,
                            &w.mu_all(Fi.row0, l), true);
        }
      }
      for (int q = 0; q < Fj.m; ++q) y[q] = -y[q];
    }
  }
}

/// Stores problem l's multipliers (column l of w.lam_all) into the per-level tables, computes the bound
/// multipliers.
void storeMultipliers(SolverWorkspace& w, const Hierarchy& h, int l) {
  const int hb = h.has_bounds ? 1 : 0;
  const int col = l + hb;
  for (int j = 0; j <= l; ++j) {
    const LevelFactor& Fj = w.lf[j];
    auto lam = w.lam_lex[j + hb].col(col);
    lam.head(h.levels[j].rows).setZero();
    for (int q = Fj.row0; q < Fj.row0 + Fj.m; ++q) lam[w.rowmap[q]] = w.lam_all(q, l);
  }
  if (!hb) return;
  auto lamb = w.lam_lex[0].col(col);
  lamb.head(h.bounds.count).setZero();
  const int n = h.n;
  if (w.nf == n) return;
  // λ_f = −g_f, g_f = Σ_{j ≤ l} A_j(:, f)ᵀ (w_j ⊙ λ_j) on the fixed variables f, from the nonzero lists of
  // the active rows (λ_j is zero on the inactive ones): the objective level's rows have a few entries each,
  // and dense dot products over every fixed column cost as much as a factorisation after a push.
  for (int p = w.nf; p < n; ++p) w.g[p] = 0.0;
  const std::size_t nv = static_cast<std::size_t>(w.nv_cap);
  for (int j = 0; j <= l; ++j) {
    const GeneralLevel& lev = h.levels[j];
    const LevelFactor& Fj = w.lf[j];
    const auto lam = w.lam_lex[j + hb].col(col);
    for (int q = Fj.row0; q < Fj.row0 + Fj.m; ++q) {
      const int i = w.rowmap[q];
      const double wl = lev.weight[i] * lam[i];
      if (wl == 0.0) continue;
      const int r = w.row_base[j] + i;
      const std::size_t e0 = r * nv;
      for (int e = 0; e < w.nz_count[r]; ++e) {
        const int p = w.pos_of[w.nz_var[e0 + e]];
        if (p >= w.nf) w.g[p] += wl * w.nz_val[e0 + e];
      }
    }
  }
  for (int p = w.nf; p < n; ++p) lamb[w.fixed_by[w.perm[p]]] = -w.g[p];
}

/// Lists the candidates of the wrong-sign test (w.sign_*): the active inequality rows (Lower or Upper), in
/// test order; clears their decided flags.
void listSignCandidates(SolverWorkspace& w, const Hierarchy& h) {
  const int hb = h.has_bounds ? 1 : 0;
  int c = 0;
  auto take = [&](int q, int i, RowStatus s) {
    if (s != RowStatus::Lower && s != RowStatus::Upper) return;
    w.sign_level[c] = q;
    w.sign_row[c] = i;
    w.sign_upper[c] = s == RowStatus::Upper ? 1 : 0;
    w.decided[q][i] = 0;
    ++c;
  };
  if (hb)
    for (int i = 0; i < h.bounds.count; ++i) take(0, i, h.bounds.status[i]);
  for (int k = 0; k < static_cast<int>(h.levels.size()); ++k) {
    const GeneralLevel& lev = h.levels[k];
    for (int i = 0; i < lev.rows; ++i) take(k + hb, i, lev.status[i]);
    w.sign_end[k] = c;
  }
}

}  // namespace

void findWrongSign(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& st, int& drop_level,
                   int& drop_row, bool every_problem) {
  const int L = static_cast<int>(h.levels.size());
  const int hb = h.has_bounds ? 1 : 0;
  drop_level = -2;
  drop_row = -1;
  w.held_wrong_sign = 0;
  w.weak_wrong_sign = 0;
  listSignCandidates(w, h);
  const double tol = st.multiplier_tolerance;
  // All problems are computed before the first test: a drop at an early problem wastes the later ones'
  // multipliers, small next to the refactorisation that follows every drop.
  allMultipliers(w, h);
  for (int l = 0; l < L; ++l) {
    storeMultipliers(w, h, l);
    // A level satisfied to roundoff cannot decrease: its problem's multipliers are linear in its residuals,
    // zero but for roundoff amplified by the factors' conditioning (1e-9 seen with rows scaled 1e-2..1e2).
    // Its candidates stay undecided for the problems below.
    if (w.level_satisfied[l]) continue;
    const int col = l + hb;
    // Problem l tests the candidates on the bounds and levels 0..l that no earlier problem decided: a
    // wrong sign beyond the tolerance picks the largest |λ| (the first one on ties). A correct sign
    // decides the row (it stays active for the problems below) only when it stands out of the roundoff
    // of this problem's multipliers, kDecided of their largest magnitude: in a degenerate working set a
    // multiplier that is zero in exact arithmetic came out as 4e-9 of the largest, and deciding on it
    // hid the row's wrong sign in the next problem (the solve ended at a point not optimal for it).
    // 1e-6 is too much: genuine small multipliers then go undecided and the solve cycles.
    constexpr double kDecided = 1e-8;
    double scale = 0.0;
    for (int c = 0; c < w.sign_end[l]; ++c)
      scale = std::max(scale, std::abs(w.lam_lex[w.sign_level[c]](w.sign_row[c], col)));
    const auto own = w.lam_lex[l + hb].col(col).head(h.levels[l].rows);  // level l's residuals
    if (own.size() > 0) scale = std::max(scale, own.cwiseAbs().maxCoeff());
    const double decide = std::max(tol, kDecided * scale);
    // A wrong sign counts beyond the same roundoff, kWrongSign of the largest: 1e-9 next to multipliers of
    // 1e3 (rows scaled up to 1e3) is noise, and dropping its row only brought it back at a zero step.
    constexpr double kWrongSign = 1e-10;
    const double wrong = std::max(tol, kWrongSign * scale);
    double best = wrong;
    for (int c = 0; c < w.sign_end[l]; ++c) {
      const int q = w.sign_level[c], i = w.sign_row[c];
      char& decided = w.decided[q][i];
      if (decided == kDecidedFirm) continue;
      const double lam = w.lam_lex[q](i, col);
      const double signed_lam = w.sign_upper[c] ? lam : -lam;  // ≥ 0 when correct
      if (signed_lam < -wrong) {
        if (decided == kDecidedWeakly) {  // bound above by a multiplier within roundoff, wrong here
          decided = kDecidedFirm;
          ++w.weak_wrong_sign;
        } else if (w.held[q][i]) {  // the anti-cycling rule keeps it: its wrong sign is reported, not acted upon
          decided = kDecidedFirm;
          ++w.held_wrong_sign;
        } else if (-signed_lam > best) {
          best = -signed_lam;
          drop_level = q - hb;  // −1: a simple bound
          drop_row = i;
        }
      } else if (signed_lam > decide) {
        decided = kDecidedFirm;
      } else if (signed_lam > tol && w.held[q][i]) {
        // A held row came back right after its drop: it binds, so a correct sign above the absolute
        // tolerance keeps it active even where the relative test could not tell it from roundoff (2.5e-4
        // next to multipliers of 1e5 on the walking controller's cycles). The problems below still read
        // its sign: a weak binding above says nothing about them (vertex 74 at seed 9001 held five bounds
        // on 1e-7 next to 4e4 and ended 1.4e5 above the optimum of the next problem, where they had
        // wrong signs of 3.6e4).
        decided = kDecidedWeakly;
      }
    }
    if (drop_level != -2) {
      if (every_problem)
        for (int r = l + 1; r < L; ++r) storeMultipliers(w, h, r);
      return;
    }
  }
}

void computeOutputs(SolverWorkspace& w, const Hierarchy& h) {
  const int L = static_cast<int>(h.levels.size());
  const int hb = h.has_bounds ? 1 : 0;
  if (hb) {
    const SimpleBounds& b = h.bounds;
    double sum = 0.0;
    for (int i = 0; i < b.count; ++i) {
      const double xj = w.x[b.index[i]];
      const double v = xj - std::clamp(xj, b.lb[i], b.ub[i]);
      w.viol[0][i] = v;
      sum += v * v;
      w.mult[0][i] = w.lam_lex[0](i, 0);
    }
    w.viol_norm2[0] = sum;
    w.out_rows[0] = b.count;
  }
  for (int k = 0; k < L; ++k) {
    const GeneralLevel& lev = h.levels[k];
    const int m = lev.rows;
    double sum = 0.0;
    for (int i = 0; i < m; ++i) {
      const double si = w.s[k][i];
      const double v = si - std::clamp(si, lev.lb[i], lev.ub[i]);
      w.viol[k + hb][i] = v;
      sum += lev.weight[i] * lev.weight[i] * v * v;
      w.mult[k + hb][i] = w.lam_lex[k + hb](i, k + hb);
    }
    w.viol_norm2[k + hb] = sum;
    w.out_rows[k + hb] = m;
  }
}

}  // namespace stride::hqp::detail
