// Factorisation of the working set: fixed-variable elimination, per-level Gaussian elimination of the
// higher levels' pivot variables, per-level column-pivoted Householder QR, back substitution.
#include "solver_internal.hpp"
#include "solver_householder.hpp"

#include <Eigen/Householder>
#include <Eigen/Core>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace stride::hqp::detail {

namespace {

double activeBound(RowStatus s, double lb, double ub) { return s == RowStatus::Upper ? ub : lb; }

/// Swaps positions a and b in the rows [0, rows) of M and in the variable permutation.
void swapPositions(SolverWorkspace& w, int a, int b, int rows) {
  if (a == b) return;
  if (rows > 0) w.M.col(a).head(rows).swap(w.M.col(b).head(rows));
  std::swap(w.perm[a], w.perm[b]);
  w.pos_of[w.perm[a]] = a;
  w.pos_of[w.perm[b]] = b;
  std::swap(w.colnorm[a], w.colnorm[b]);
  std::swap(w.colnorm0[a], w.colnorm0[b]);
}

/// Copies the active rows of level k (weighted, free columns in position order) into its block; rows with
/// entries on the pivots of higher levels ("touched") first. For the last level, untouched rows are kept
/// as sparse lists (positions, values) for the normal equations instead of dense rows.
void gather(SolverWorkspace& w, const Hierarchy& h, int k, bool last) {
  LevelFactor& F = w.lf[k];
  F.row0 = k == 0 ? 0 : w.lf[k - 1].row0 + w.lf[k - 1].m;
  F.col0 = k == 0 ? 0 : w.lf[k - 1].col0 + w.lf[k - 1].rank;
  const GeneralLevel& lev = h.levels[k];
  const int nf = w.nf, c0 = F.col0;
  const std::size_t nv = static_cast<std::size_t>(w.nv_cap);
  const int base = w.row_base[k];
  int m = 0;
  for (int i = 0; i < lev.rows; ++i) m += isActive(lev.status[i]) ? 1 : 0;
  F.m = m;
  F.rank = 0;
  // Dense rows: all rows of a level but the last (whose touched rows are built reduced by
  // reduceLastLevel and whose untouched rows stay sparse).
  const bool dense = !last && m > 0;
  if (dense)
    for (int p = 0; p < nf; ++p) setZero(&w.M(F.row0, p), m);
  // One pass over the active rows: touched rows from the top of the block, the others from the bottom.
  int top = F.row0, bottom = F.row0 + m - 1;
  for (int i = 0; i < lev.rows; ++i) {
    if (!isActive(lev.status[i])) continue;
    // touched: an entry on a higher pivot; fixed variables go to the right-hand side
    bool touched = false;
    double b = activeBound(lev.status[i], lev.lb[i], lev.ub[i]);
    const std::size_t e0 = (base + i) * nv;
    const int cnt = w.nz_count[base + i];
    const double wt = lev.weight[i];
    if (c0 == 0) {  // no pivots above: the row is untouched, its slot known before the pass over it
      const int r = bottom--;
      for (int e = 0; e < cnt; ++e) {
        const int j = w.nz_var[e0 + e];
        const int p = w.pos_of[j];
        if (p >= nf) b -= w.nz_val[e0 + e] * w.x[j];
        else if (dense) w.M(r, p) = wt * w.nz_val[e0 + e];
      }
      w.rowmap[r] = i;
      w.rhs[r] = wt * b;
      continue;
    }
    for (int e = 0; e < cnt; ++e) {
      const int j = w.nz_var[e0 + e];
      const int p = w.pos_of[j];
      if (p >= nf) b -= w.nz_val[e0 + e] * w.x[j];
      else touched |= p < c0;
    }
    const int r = touched ? top++ : bottom--;
    w.rowmap[r] = i;
    w.rhs[r] = wt * b;
    if (!dense) continue;
    for (int e = 0; e < cnt; ++e) {
      const int p = w.pos_of[w.nz_var[e0 + e]];
      if (p < nf) w.M(r, p) = wt * w.nz_val[e0 + e];
    }
  }
  F.touched = top - F.row0;
}

void choleskyLastLevel(SolverWorkspace& w, const SolverSettings& st, int k);
void reduceLastLevel(SolverWorkspace& w, const Hierarchy& h, int k);

/// Last level: pivoted Cholesky N Π = L Lᵀ of its normal equations N = M_kᵀ M_k on positions [col0, nf)
/// (touched rows reduced in w.Bt, untouched rows sparse). The pivot rule and threshold are those of the QR: the
/// Schur-complement diagonal is the squared remaining column norm.
void factorLastLevel(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& st, int k) {
  LevelFactor& F = w.lf[k];
  const int m = F.m, c0 = F.col0, nf = w.nf, t = F.touched;
  const int nr = nf - c0;
  F.rank = 0;
  w.gram_valid = false;
  if (m == 0 || nr <= 0) return;
  // Formed in place in w.gram / w.gram_g (kept: a bound fixing one of this level's variables only deletes
  // a row/column), then factorised into w.N / w.ng.
  auto A = w.gram.topLeftCorner(nr, nr);
  auto g = w.gram_g.head(nr);
  A.setZero();
  g.setZero();
  if (t > 0) {
    const auto Bt = w.Bt.topLeftCorner(nr, t);
    A.selfadjointView<Eigen::Lower>().rankUpdate(Bt);
    g.noalias() = Bt * w.rhs.segment(F.row0, t);
  }
  accumulateUntouchedRows(w, h, k, [](int n) { return n; }, w.gram, w.gram_g);
  // Tikhonov damping of the last level: ‖v‖² + μ²‖x_rem‖² over the variables it determines.
  const double mu = lastLevelDamping(h, st);
  if (mu > 0.0) A.diagonal().array() += mu * mu;
  A.triangularView<Eigen::StrictlyUpper>() = A.transpose();
  w.gram_valid = true;
  choleskyLastLevel(w, st, k);
}

/// Swaps variables a < b of the symmetric matrix whose lower triangle A holds (n × n): the rows of the
/// computed columns [0, a), the segments between a and b, the columns below b and the diagonals.
void swapLowerSymmetric(Eigen::Block<Eigen::MatrixXd> A, int n, int a, int b) {
  if (a == b) return;
  A.row(a).head(a).swap(A.row(b).head(a));
  for (int i = a + 1; i < b; ++i) std::swap(A(i, a), A(b, i));
  if (b + 1 < n) A.col(a).tail(n - b - 1).swap(A.col(b).tail(n - b - 1));
  std::swap(A(a, a), A(b, b));
}

/// Pivoted Cholesky of the last level's normal equations (w.gram, w.gram_g) into w.N, w.ng.
/// Left-looking on the lower triangle; when the rank r < nr, the cross block N_PN of the permuted
/// original normal equations (rows [0, r), columns [r, nr)) is written above the diagonal for the back
/// substitution and the factor updates.
void choleskyLastLevel(SolverWorkspace& w, const SolverSettings& st, int k) {
  LevelFactor& F = w.lf[k];
  const int nr = w.nf - F.col0;
  F.rank = 0;
  if (F.m == 0 || nr <= 0) return;
  auto A = w.N.topLeftCorner(nr, nr);
  auto g = w.ng.head(nr);
  A.triangularView<Eigen::Lower>() = w.gram.topLeftCorner(nr, nr);
  g = w.gram_g.head(nr);
  double maxd = 0.0;
  for (int i = 0; i < nr; ++i) {
    w.nd[i] = A(i, i);
    w.nperm[i] = i;
    maxd = std::max(maxd, w.nd[i]);
  }
  const double threshold = st.normal_equations_rank_tolerance * std::max(1.0, maxd);
  w.chol_threshold = threshold;
  int j = 0;
  for (; j < nr; ++j) {
    int p = j;
    for (int i = j + 1; i < nr; ++i)
      if (w.nd[i] > w.nd[p]) p = i;
    if (w.nd[p] <= threshold) break;
    if (p != j) {
      swapLowerSymmetric(A, nr, j, p);
      std::swap(w.nd[j], w.nd[p]);
      std::swap(w.nperm[j], w.nperm[p]);
      std::swap(g[j], g[p]);
    }
    const int rest = nr - j - 1;
    if (j > 0 && rest > 0)
      A.col(j).tail(rest).noalias() -= A.block(j + 1, 0, rest, j) * A.row(j).head(j).transpose();
    const double ljj = std::sqrt(w.nd[j]);
    A(j, j) = ljj;
    if (rest > 0) {
      A.col(j).tail(rest) *= 1.0 / ljj;
      w.nd.segment(j + 1, rest) -= A.col(j).tail(rest).cwiseAbs2();
    }
  }
  F.rank = j;
  for (int c = j; c < nr; ++c)  // cross block of the permuted original normal equations
    for (int i = 0; i < j; ++i) A(i, c) = w.gram(w.nperm[i], w.nperm[c]);
  // Forward substitution now: g_P ← L⁻¹ g_P.
  if (j > 0) A.topLeftCorner(j, j).triangularView<Eigen::Lower>().solveInPlace(g.head(j));
}

/// eliminate() for T ≤ 4 touched rows against level i (rank r ≤ kMaxRank): the rows of G are kept
/// contiguous in buf ((T + 1) × r) so that every product is T dot products sharing one pass over a
/// column of R or of level i's pivot equations.
template <int T>
void eliminateRows(SolverWorkspace& w, const LevelFactor& F, const LevelFactor& Fi, double* buf) {
  const int r = Fi.rank, nf = w.nf;
  double* g[T];
  for (int q = 0; q < T; ++q) {
    g[q] = buf + q * r;
    for (int c = 0; c < r; ++c) g[q][c] = w.M(F.row0 + q, Fi.col0 + c);
  }
  // G R = A_P, column by column; the reciprocals of R's diagonal first (independent divisions, off the
  // chain of dependent columns), kept in the last row of buf.
  double* inv = buf + T * r;
  for (int c = 0; c < r; ++c) inv[c] = 1.0 / w.M(Fi.row0 + c, Fi.col0 + c);
  double s[T];
  for (int c = 0; c < r; ++c) {
    const double* Rc = &w.M(Fi.row0, Fi.col0 + c);
    dotRows<T>(g, Rc, c, s);
    for (int q = 0; q < T; ++q) g[q][c] = (g[q][c] - s[q]) * inv[c];
  }
  for (int q = 0; q < T; ++q)
    for (int c = 0; c < r; ++c) w.M(F.row0 + q, Fi.col0 + c) = g[q][c];
  // Level i's pivot equations are often zero on many columns (variables it does not involve).
  for (int p = Fi.col0 + r; p < nf; ++p) {
    const double* E = &w.M(Fi.row0, p);
    if (allZero(E, r)) continue;
    dotRows<T>(g, E, r, s);
    for (int q = 0; q < T; ++q) w.M(F.row0 + q, p) -= s[q];
  }
  dotRows<T>(g, &w.rhs[Fi.row0], r, s);
  for (int q = 0; q < T; ++q) w.rhs[F.row0 + q] -= s[q];
}

/// Substitutes the pivot variables of every higher level into the touched rows of level k. The
/// elimination multipliers G_{k,i} = M_k[:, P_i] R_i⁻¹ overwrite the pivot positions P_i.
void eliminate(SolverWorkspace& w, int k) {
  const LevelFactor& F = w.lf[k];
  const int t = F.touched, nf = w.nf;
  if (t == 0) return;
  constexpr int kMaxRank = 256;
  double buf[5 * kMaxRank];  // rows of G and reciprocals for the small-block kernels (no allocation)
  for (int i = 0; i < k; ++i) {
    const LevelFactor& Fi = w.lf[i];
    const int r = Fi.rank;
    if (r == 0) continue;
    if (t <= 4 && r <= kMaxRank) {
      switch (t) {
        case 1: eliminateRows<1>(w, F, Fi, buf); break;
        case 2: eliminateRows<2>(w, F, Fi, buf); break;
        case 3: eliminateRows<3>(w, F, Fi, buf); break;
        default: eliminateRows<4>(w, F, Fi, buf); break;
      }
      continue;
    }
    auto G = w.M.block(F.row0, Fi.col0, t, r);
    const auto R = w.M.block(Fi.row0, Fi.col0, r, r);
    for (int c = 0; c < r; ++c) {
      if (c > 0) G.col(c).noalias() -= G.leftCols(c) * R.col(c).head(c);
      G.col(c) /= R(c, c);
    }
    const int rest = nf - Fi.col0 - r;
    // Level i's pivot equations are often zero on many columns (variables it does not involve): update
    // only the nonzero ones, column by column, unless most are nonzero.
    int nz = 0;
    for (int q = Fi.col0 + r; q < nf; ++q)
      if (!allZero(&w.M(Fi.row0, q), r)) w.cols[nz++] = q;
    if (4 * nz >= 3 * rest) {
      if (rest > 0)
        w.M.block(F.row0, Fi.col0 + r, t, rest).noalias() -= G * w.M.block(Fi.row0, Fi.col0 + r, r, rest);
    } else {
      for (int c = 0; c < nz; ++c)
        w.M.col(w.cols[c]).segment(F.row0, t).noalias() -= G * w.M.col(w.cols[c]).segment(Fi.row0, r);
    }
    w.rhs.segment(F.row0, t).noalias() -= G * w.rhs.segment(Fi.row0, r);
  }
}

}  // namespace

/// Pivot map of the levels above the last one (k = last level): x_P = p − Ŝ x_N, where P = positions
/// [0, c0) are the pivots of the levels above, N = [c0, nf) the last level's positions (c0 = its col0).
/// Level i's pivot equations R_i x_{P_i} + T_i x_rest = rhs_i give, bottom-up,
///   p_{P_i} = R_i⁻¹ (rhs_i − T_{i,later} p_later),   Ŝ_{P_i} = R_i⁻¹ T_{i,N} − (R_i⁻¹ T_{i,later}) Ŝ_later
/// (later = pivots of the levels between i and the last). Stored transposed, w.St(n, q) = Ŝ(q, n), so that
/// a pivot's row of Ŝ is a contiguous column. The triangular solves take only the N columns on which T_i
/// is nonzero (a level usually involves few of the last level's variables) and the few later pivots it
/// uses: the later levels' Ŝ rows (in the paper's controller, the capturability pivots span every preview
/// variable) enter through a rank-|later| product after the solve, not as right-hand sides of it.
void pivotMap(SolverWorkspace& w, int k) {
  const int c0 = w.lf[k].col0, nf = w.nf, nr = nf - c0;
  const std::size_t nv = static_cast<std::size_t>(w.nv_cap);
  for (int i = 0; i < k; ++i)
    for (int p = w.lf[i].col0; p < w.lf[i].col0 + w.lf[i].rank; ++p) w.pivot_level[p] = i;
  const int ldc = static_cast<int>(w.C.outerStride());
  for (int i = k - 1; i >= 0; --i) {
    const LevelFactor& F = w.lf[i];
    const int r = F.rank;
    w.pm_count[i] = 0;
    if (r == 0) continue;
    const int later0 = F.col0 + r, lp = c0 - later0;
    // Right-hand sides in w.C: the nonzero columns of T_{i,N} (list U, w.pm_at[n] = their index), then
    // the columns of T_{i,later} that are nonzero (later pivots in w.cols).
    int* list = &w.pm_cols[i * nv];
    int nd = 0;
    for (int n = 0; n < nr; ++n) {
      const auto t = w.M.col(c0 + n).segment(F.row0, r);
      if (allZero(t.data(), r)) continue;
      copy(t.data(), &w.C(0, nd), r);
      w.pm_at[n] = nd;
      list[nd++] = n;
    }
    auto pi = w.sp.segment(F.col0, r);
    pi = w.rhs.segment(F.row0, r);
    int ng = 0;
    for (int l = 0; l < lp; ++l) {
      const auto t = w.M.col(later0 + l).segment(F.row0, r);
      if (allZero(t.data(), r)) continue;
      axpy(-w.sp[later0 + l], t.data(), pi.data(), r);
      copy(t.data(), &w.C(0, nd + ng), r);
      w.cols[ng++] = later0 + l;
    }
    const auto R = w.M.block(F.row0, F.col0, r, r).triangularView<Eigen::Upper>();
    R.solveInPlace(pi);
    solveUpperInPlace(&w.M(F.row0, F.col0), static_cast<int>(w.M.outerStride()), r, w.C.data(), ldc, nd + ng);
    // Ŝ_{P_i} = X − G Ŝ_later over the union of the lists (the columns only the later rows reach follow
    // the solved ones, from a zero column), written into St.
    int nz = nd;
    const int g0 = nd, e0 = nd + ng;  // G's columns; then the columns added to the list
    for (int g = 0; g < ng; ++g) {
      const int q = w.cols[g], j = w.pivot_level[q];
      const int* lj = &w.pm_cols[j * nv];
      const double* srow = &w.St(0, q);
      const auto G = w.C.col(g0 + g).head(r);
      for (int c = 0; c < w.pm_count[j]; ++c) {
        const int n = lj[c];
        const double sv = srow[n];
        if (sv == 0.0) continue;
        if (w.pm_at[n] < 0) {
          w.pm_at[n] = e0 + (nz - nd);
          w.C.col(w.pm_at[n]).head(r).setZero();
          list[nz++] = n;
        }
        axpy(-sv, G.data(), &w.C(0, w.pm_at[n]), r);
      }
    }
    w.pm_count[i] = nz;
    w.St.block(0, F.col0, nr, r).setZero();
    for (int c = 0; c < nz; ++c) {
      const int n = list[c];
      w.St.row(n).segment(F.col0, r) = w.C.col(w.pm_at[n]).head(r).transpose();
      w.pm_at[n] = -1;
    }
  }
}

namespace {

/// Last level k: its touched rows (those with entries on the pivots P of the levels above) reduced to the
/// last level's positions N by the pivot map, b̃ − ã_Pᵀ p and ã_N − Ŝᵀ ã_P, built from the rows' nonzero
/// lists as the columns of w.Bt (nr × touched): the cost is one axpy of length nr per pivot entry of a
/// row, instead of eliminating every row against every level above (Gaussian elimination).
void reduceLastLevel(SolverWorkspace& w, const Hierarchy& h, int k) {
  LevelFactor& F = w.lf[k];
  const int t = F.touched;
  if (t == 0) return;
  const int c0 = F.col0, nf = w.nf, nr = nf - c0;
  const GeneralLevel& lev = h.levels[k];
  const int base = w.row_base[k];
  const std::size_t nv = static_cast<std::size_t>(w.nv_cap);
  for (int q = 0; q < t; ++q) {
    const int r = F.row0 + q;
    const int i = w.rowmap[r];
    const double wt = lev.weight[i];
    auto b = w.Bt.col(q).head(nr);
    b.setZero();
    double rhs = w.rhs[r];
    const std::size_t e0 = (base + i) * nv;
    for (int e = 0; e < w.nz_count[base + i]; ++e) {
      const int p = w.pos_of[w.nz_var[e0 + e]];
      if (p >= nf) continue;  // fixed: already in the right-hand side
      const double a = wt * w.nz_val[e0 + e];
      if (p >= c0) {
        b[p - c0] += a;
      } else {
        b.noalias() -= a * w.St.col(p).head(nr);
        rhs -= a * w.sp[p];
      }
    }
    w.rhs[r] = rhs;
  }
}

/// Column-pivoted Householder QR of level k's block on positions [col0, nf), applied to its rhs.
/// The row pattern of every column is tracked (RowMask, blocks of 5–64 rows): a reflector touches only the
/// rows where its pivot column may be nonzero and only the columns with an entry on those rows (the
/// others, structurally zero columns included, are unchanged and keep their norms), until a reflector
/// spans every remaining row. Larger blocks are factorised as dense, their zero columns moved out of the
/// reflectors' way.
void factorLevel(SolverWorkspace& w, const SolverSettings& st, int k) {
  LevelFactor& F = w.lf[k];
  const int m = F.m, c0 = F.col0, nf = w.nf, b = F.row0;
  const int rows_so_far = b + m;
  F.rank = 0;
  if (m == 0 || c0 >= nf) return;
  constexpr int kMaxCols = 256;  // patterns and column lists on the stack (no allocation)
  // Row patterns pay from a few rows on (below, the bookkeeping costs more than the rows it skips).
  const bool tracked = m > 4 && m <= 64 && nf - c0 <= kMaxCols;
  RowMask mask[kMaxCols];  // tracked: the row pattern of position p is mask[p - c0]
  int list[kMaxCols];      // tracked: the columns a step changes
  for (int p = c0; p < nf; ++p) {
    const double c =
        tracked ? squaredNormAndPattern(&w.M(b, p), m, mask[p - c0]) : squaredNorm(&w.M(b, p), m);
    w.colnorm[p] = c;
    w.colnorm0[p] = c;
    w.col_pen[p] = w.bound_of[w.perm[p]] >= 0 ? -std::numeric_limits<double>::infinity() : 0.0;
  }
  // Structurally zero columns go to the end (cheaper than skipping them at every step): each swap brings
  // the last nonzero column into the first zero one (the fewest column moves).
  int end = nf;
  for (int p = c0;; ++p) {
    while (p < end && w.colnorm[p] != 0.0) ++p;
    while (end > p && w.colnorm[end - 1] == 0.0) --end;
    if (end <= p) break;
    --end;
    swapPositions(w, p, end, rows_so_far);
    std::swap(w.col_pen[p], w.col_pen[end]);
    if (tracked) std::swap(mask[p - c0], mask[end - c0]);
  }
  // Absolute, as LexLS: a threshold relative to the level's largest column (1e5 in the walking
  // controller's first level) declared its rows of norm ~1e-3 dependent, and the active-set loop cycled on
  // the truncated problem (docs/hqp-solver.md, "Rank decisions"). The roundoff of a remaining squared norm
  // is ~(1e-16 ‖a_j‖)², far below it. (The last level's Cholesky keeps a relative threshold: the roundoff
  // of its Schur complements is ~1e-16 of the largest diagonal.)
  const double threshold = st.rank_tolerance;
  const int steps = std::min(m, end - c0);
  bool patterns = tracked;  // the current step uses the row patterns
  int off[64];
  double vs[64];
  double* ys[4];
  int j = 0;
  for (; j < steps; ++j) {
    const int pc = c0 + j;
    // Pivot: the largest remaining norm; threshold pivoting: among columns within a factor 4 of it, prefer
    // a variable without a simple bound (the largest such), so that activating bounds later rarely hits a
    // pivot of this level (which would force refactorising it).
    int best = 0;
    double alt_max = 0.0;  // the largest norm of an unbounded variable's column (−∞: none)
    pivotSearch(&w.colnorm[pc], &w.col_pen[pc], end - pc, best, alt_max);
    best += pc;
    if (w.colnorm[best] <= threshold) break;
    if (w.bound_of[w.perm[best]] >= 0 && alt_max >= 0.25 * w.colnorm[best])
      best = pc + firstReaching(&w.colnorm[pc], &w.col_pen[pc], alt_max);
    swapPositions(w, pc, best, rows_so_far);
    std::swap(w.col_pen[pc], w.col_pen[best]);
    if (tracked) std::swap(mask[pc - c0], mask[best - c0]);
    double tau = 0.0, beta = 0.0;
    makeReflector(&w.M(b + j, pc), m - j - 1, tau, beta);
    w.tau[b + j] = tau;
    w.M(b + j, pc) = beta;
    const double* v = &w.M(b + j + 1, pc);
    // Support of the reflector (rows j .. j + hi, n of them below j at offsets off) and the columns it
    // changes or whose norm loses row j.
    const bool listed = patterns;
    int n = m - j - 1, hi = n, nc = 0;
    if (listed) {
      const RowMask below = tau == 0.0 ? 0 : mask[pc - c0] & ~((RowMask{2} << j) - 1);
      const RowMask support = below | (RowMask{1} << j);
      n = 0;
      for (RowMask bits = below; bits != 0; bits &= bits - 1) {
        const int i = std::countr_zero(bits);
        off[n] = i - j;
        vs[n] = v[i - j - 1];
        ++n;
      }
      hi = n == 0 ? 0 : off[n - 1];
      for (int p = pc + 1; p < end; ++p) {
        if ((mask[p - c0] & support) == 0) continue;
        mask[p - c0] |= support;
        list[nc++] = p;
      }
      // A reflector over every remaining row fills every column it changes: from the next step on, the
      // patterns would select all the columns that are not zero below, at the cost of the lists.
      if (n == m - j - 1) patterns = false;
    } else {
      nc = end - pc - 1;  // every column
    }
    // Reflects the right-hand side and the nc columns col(0 .. nc−1), then downdates their norms.
    const auto reflectAndDowndate = [&](auto col) {
      if (tau != 0.0) {
        // The vector kernel over rows j .. j + hi when the support fills at least half of them, else
        // only the support rows. The right-hand side is one more column; groups of 4, then one of 1–3.
        const bool dense = !listed || 2 * n >= hi;
        inGroupsOf4(nc + 1, [&]<int G>(int k) {  // group position k holds column k − 1
          for (int q = 0; q < G; ++q) ys[q] = k + q == 0 ? &w.rhs[b + j] : &w.M(b + j, col(k + q - 1));
          reflectGroup<G>(dense, v, hi, vs, off, n, tau, ys);
        });
      }
      if (j + 1 == steps) return;  // no pivot to choose after the last step
      for (int c = 0; c < nc; ++c) {
        const int p = col(c);
        const double top = w.M(b + j, p);
        w.colnorm[p] -= top * top;
        if (w.colnorm[p] <= 1e-6 * w.colnorm0[p])  // cancellation: recompute the remaining norm
          w.colnorm[p] = squaredNorm(&w.M(b + j + 1, p), m - j - 1);
      }
    };
    if (listed) reflectAndDowndate([&](int c) { return list[c]; });
    else reflectAndDowndate([&](int c) { return pc + 1 + c; });
  }
  F.rank = j;
}

}  // namespace

void rowProducts(const SolverWorkspace& w, const Hierarchy& h, int k, const Eigen::VectorXd& y,
                 Eigen::VectorXd& out, Rows which) {
  const GeneralLevel& lev = h.levels[k];
  const int base = w.row_base[k];
  const std::size_t nv = static_cast<std::size_t>(w.nv_cap);
  for (int i = 0; i < lev.rows; ++i) {
    if (which != Rows::All && isActive(lev.status[i]) == (which == Rows::Inactive)) continue;
    const std::size_t e0 = (base + i) * nv;
    const int cnt = w.nz_count[base + i];
    double sum = 0.0;
    for (int e = 0; e < cnt; ++e) sum += w.nz_val[e0 + e] * y[w.nz_var[e0 + e]];
    out[i] = sum;
  }
}

void setupVariables(SolverWorkspace& w, const Hierarchy& h) {
  const int n = h.n;
  for (int j = 0; j < n; ++j) w.fixed_by[j] = -1;
  if (h.has_bounds) {
    const SimpleBounds& b = h.bounds;
    for (int i = 0; i < b.count; ++i) {
      const int j = b.index[i];
      if (isActive(b.status[i])) {
        w.fixed_by[j] = i;
        w.x[j] = activeBound(b.status[i], b.lb[i], b.ub[i]);
      } else {
        w.x[j] = std::clamp(w.x[j], b.lb[i], b.ub[i]);
      }
    }
  }
  int p = 0;
  for (int j = 0; j < n; ++j)
    if (w.fixed_by[j] < 0) w.perm[p++] = j;
  w.nf = p;
  for (int j = 0; j < n; ++j)
    if (w.fixed_by[j] >= 0) w.perm[p++] = j;
  for (int q = 0; q < n; ++q) w.pos_of[w.perm[q]] = q;
}

void startHomotopy(SolverWorkspace& w, const Hierarchy& h) {
  for (int k = 0; k < static_cast<int>(h.levels.size()); ++k) {
    const GeneralLevel& lev = h.levels[k];
    if (lev.rows == 0) continue;
    rowProducts(w, h, k, w.x, w.s[k], Rows::Inactive);
    for (int i = 0; i < lev.rows; ++i) {
      const double si = w.s[k][i];
      w.vh[k][i] = isActive(lev.status[i]) ? 0.0 : si - std::clamp(si, lev.lb[i], lev.ub[i]);
    }
  }
}

namespace {

/// Removes row c from the first `cols` columns of the lower trapezoid Lm (n × cols; rows below c move up)
/// and zeroes the superdiagonal this leaves in columns c .. cols−1 by Givens rotations of columns (i, i+1)
/// from the right, which leave L Lᵀ unchanged. O(n · cols).
void removeRowAndRetriangulate(Eigen::Ref<Eigen::MatrixXd> Lm, int n, int cols, int c) {
  for (int q = 0; q < cols; ++q) {  // column q holds rows ≥ q
    double* col = &Lm(0, q);
    for (int i = std::max(c, q - 1); i + 1 < n; ++i) col[i] = col[i + 1];
  }
  for (int i = c; i + 1 < cols; ++i) {  // zero L(i, i+1)
    const double a = Lm(i, i), b = Lm(i, i + 1);
    if (b == 0.0) continue;
    const double rr = std::hypot(a, b), cs = a / rr, sn = b / rr;
    for (int row = i; row + 1 < n; ++row) {
      const double u = Lm(row, i), v = Lm(row, i + 1);
      Lm(row, i) = cs * u + sn * v;
      Lm(row, i + 1) = cs * v - sn * u;
    }
  }
}

/// Drops entry c of the last level's local permutation (n entries) and renames the variable that moved
/// from local position n − 1 to pl.
void dropPermutationEntry(SolverWorkspace& w, int n, int c, int pl) {
  for (int i = c; i + 1 < n; ++i) w.nperm[i] = w.nperm[i + 1];
  for (int i = 0; i + 1 < n; ++i)
    if (w.nperm[i] == n - 1) w.nperm[i] = pl;
}

/// The pivots' reduced gradient ng = L_PP⁻¹ g_P of the first m pivots.
void pivotGradient(SolverWorkspace& w, int m) {
  for (int i = 0; i < m; ++i) w.ng[i] = w.gram_g[w.nperm[i]];
  if (m > 0) w.N.topLeftCorner(m, m).triangularView<Eigen::Lower>().solveInPlace(w.ng.head(m));
}

/// Rank-deficient factor (rank r < n), pivot c deleted: rows of L move up and Givens rotations restore
/// the triangle of the r − 1 remaining pivots (the non-pivot rows are rotated too). The last rotated
/// column h is what the deleted pivot no longer eliminates: the non-pivots' Schur-complement diagonal
/// becomes nd + h². If one of them now exceeds the rank threshold, it would become a pivot: refactorise
/// (false). Otherwise the cross block G_PN moves from N(0:r, r:n) to N(0:r−1, r−1:n−1) without row c.
bool deletePivotRankDeficient(SolverWorkspace& w, LevelFactor& F, int n, int pl, int c) {
  const int r = F.rank, nn = n - r;
  auto Lm = w.N.topLeftCorner(n, n);
  auto U = w.C.topLeftCorner(r, nn);
  U = Lm.block(0, r, r, nn);
  removeRowAndRetriangulate(Lm, n, r, c);  // the n × r trapezoid
  // Non-pivots now at r − 1 .. n − 2; h = Lm(r−1 .., r−1).
  for (int i = r - 1; i + 1 < n; ++i) {
    const double h = Lm(i, r - 1);
    if (w.nd[i + 1] + h * h > w.chol_threshold) return false;
  }
  for (int i = r - 1; i + 1 < n; ++i) {
    const double h = Lm(i, r - 1);
    w.nd[i] = w.nd[i + 1] + h * h;
  }
  for (int t = 0; t < nn; ++t) {
    double* col = &Lm(0, r - 1 + t);
    for (int row = 0; row + 1 < r; ++row) col[row] = U(row < c ? row : row + 1, t);
  }
  dropPermutationEntry(w, n, c, pl);
  F.rank = r - 1;
  pivotGradient(w, F.rank);
  return true;
}

/// Deletes one variable from the last level's pivoted Cholesky factor instead of refactorising
/// (a bound fixed it; w.gram and w.gram_g were already reduced, the variable that sat at local position
/// e = n − 1 moved to pl, the deleted one's). Row c of L (nperm[c] = pl) is removed; rows below move up,
/// which leaves a superdiagonal in columns c+1..n−1, zeroed by Givens rotations of columns (i, i+1)
/// from the right (L Lᵀ is unchanged by them): O(n²) instead of O(n³). The pivot order is kept (a principal
/// submatrix of a positive definite matrix is positive definite: no pivot falls below the rank threshold).
bool downdateLastLevel(SolverWorkspace& w, const SolverSettings& st, int k, int n, int pl) {
  LevelFactor& F = w.lf[k];
  const int r = F.rank;
  if (n < 2 || r == 0) return false;
  int c = 0;
  while (c < n && w.nperm[c] != pl) ++c;
  if (c == n) return false;
  // The rank threshold depends on the largest diagonal: if deleting the variable changes it, refactorise.
  double maxd = 0.0;
  for (int i = 0; i + 1 < n; ++i) maxd = std::max(maxd, w.gram(i, i));
  if (st.normal_equations_rank_tolerance * std::max(1.0, maxd) != w.chol_threshold) return false;
  auto Lm = w.N.topLeftCorner(n, n);
  if (r < n && c < r) return deletePivotRankDeficient(w, F, n, pl, c);
  if (r < n) {
    // Rank deficient, a variable the factor does not pivot on: N(0:r, r:n) holds the permuted cross block
    // G_PN; drop its column c (and its Schur-complement diagonal).
    for (int q = c; q + 1 < n; ++q) Lm.col(q).head(r) = Lm.col(q + 1).head(r);
    for (int i = c; i + 1 < n; ++i) w.nd[i] = w.nd[i + 1];
    dropPermutationEntry(w, n, c, pl);
    pivotGradient(w, r);
    return true;
  }
  removeRowAndRetriangulate(Lm, n, n, c);
  dropPermutationEntry(w, n, c, pl);
  F.rank = n - 1;
  pivotGradient(w, F.rank);
  return true;
}

}  // namespace

int fixVariable(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& st, int bound) {
  const int L = static_cast<int>(h.levels.size());
  const int j = h.bounds.index[bound];
  const int p = w.pos_of[j];
  int keep = L > 0 ? L - 1 : 0;  // levels [0, keep) are kept
  for (int k = 0; k + 1 < L && k < w.valid_levels; ++k)
    if (p >= w.lf[k].col0 && p < w.lf[k].col0 + w.lf[k].rank) keep = k;
  keep = std::min(keep, w.valid_levels);
  if (keep == 0 || p >= w.nf) {
    setupVariables(w, h);
    return 0;
  }
  const double xj = w.x[j];
  for (int k = 0; k < keep; ++k) {
    const LevelFactor& F = w.lf[k];
    if (F.m > 0) w.rhs.segment(F.row0, F.m) -= w.M.col(p).segment(F.row0, F.m) * xj;
  }
  const LevelFactor& FL = w.lf[L - 1];
  const bool gram = keep == L - 1 && w.valid_levels == L && w.gram_valid && p >= FL.col0;
  if (gram) {
    // Last level: g −= N e_p x_j, then delete row/column p of N (moved to the end first).
    const int nr = w.nf - FL.col0, pl = p - FL.col0, e = nr - 1;
    auto N = w.gram.topLeftCorner(nr, nr);
    w.gram_g.head(nr) -= N.col(pl) * xj;
    if (pl != e) {
      N.row(pl).swap(N.row(e));
      N.col(pl).swap(N.col(e));
      std::swap(w.gram_g[pl], w.gram_g[e]);
    }
  }
  const bool factor_valid = gram && !w.gram_only;
  swapPositions(w, p, w.nf - 1, w.lf[keep].row0);
  --w.nf;
  w.fixed_by[j] = bound;
  if (gram) {
    if (factor_valid && downdateLastLevel(w, st, L - 1, w.nf - FL.col0 + 1, p - FL.col0)) {
      ++w.updates;
      return L;
    }
    w.gram_only = true;
    return L;
  }
  w.gram_valid = false;
  return keep;
}

int freeVariable(SolverWorkspace& w, const Hierarchy& h, int bound) {
  const int L = static_cast<int>(h.levels.size());
  const int j = h.bounds.index[bound];
  // Levels whose active rows have no entry on x_j: their blocks, reduced by levels that have none either,
  // are zero on its column, and so are their pivot equations and transformed right-hand sides' share.
  int keep = std::min(w.valid_levels, L > 0 ? L - 1 : 0);
  const std::size_t nv = static_cast<std::size_t>(w.nv_cap);
  for (int k = 0; k < keep; ++k) {
    const GeneralLevel& lev = h.levels[k];
    const int base = w.row_base[k];
    for (int i = 0; i < lev.rows && keep > k; ++i) {
      if (!isActive(lev.status[i])) continue;
      const std::size_t e0 = (base + i) * nv;
      for (int e = 0; e < w.nz_count[base + i]; ++e)
        if (w.nz_var[e0 + e] == j) {
          keep = k;
          break;
        }
    }
  }
  const int p = w.pos_of[j];
  if (keep == 0 || p < w.nf) {
    setupVariables(w, h);
    return 0;
  }
  // x_j keeps its value (the bound it was fixed at) and takes the first fixed position, now free.
  swapPositions(w, p, w.nf, w.lf[keep].row0);
  setZero(&w.M(0, w.nf), w.lf[keep].row0);
  w.fixed_by[j] = -1;
  ++w.nf;
  w.gram_valid = false;
  return keep;
}

void refactorLastLevel(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& st) {
  choleskyLastLevel(w, st, static_cast<int>(h.levels.size()) - 1);
  w.gram_only = false;
}

void factorize(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& st, int from) {
  const int L = static_cast<int>(h.levels.size());
  w.gram_only = false;
  for (int k = from; k < L; ++k) {
    const bool last = k == L - 1;
    gather(w, h, k, last);
    if (last) {
      if (w.lf[k].touched > 0) pivotMap(w, k);
      switch (factorLastLevelByBlocks(w, h, st, k)) {
        case LastLevelBlocks::Solved:
          break;
        case LastLevelBlocks::NormalEquations:
          choleskyLastLevel(w, st, k);
          break;
        case LastLevelBlocks::NotUsed:
          reduceLastLevel(w, h, k);
          factorLastLevel(w, h, st, k);
          break;
      }
    } else {
      eliminate(w, k);
      factorLevel(w, st, k);
    }
  }
  w.valid_levels = L;
}

void backSubstitute(SolverWorkspace& w, const Hierarchy& h) {
  const int L = static_cast<int>(h.levels.size());
  const int nf = w.nf, n = h.n;
  // Variables no level pivots on keep their current value (the step moves only what the working set
  // determines).
  for (int p = 0; p < nf; ++p) w.xpos[p] = w.x[w.perm[p]];
  if (L > 0 && w.blocks_used) {  // last level solved by blocks
    const LevelFactor& F = w.lf[L - 1];
    for (int i = 0; i < nf - F.col0; ++i) w.xpos[F.col0 + i] = w.blk_x[i];
  } else if (L > 0) {  // last level: x_P = L⁻ᵀ L⁻¹ (g_P − N_PN x_N)
    const LevelFactor& F = w.lf[L - 1];
    const int r = F.rank, nr = nf - F.col0;
    if (r > 0) {
      auto y = w.dx.head(r);  // scratch
      y = w.ng.head(r);
      if (nr > r) {
        for (int i = r; i < nr; ++i) w.g[i] = w.xpos[F.col0 + w.nperm[i]];
        w.ytmp.head(r).noalias() = w.N.block(0, r, r, nr - r) * w.g.segment(r, nr - r);
        w.N.topLeftCorner(r, r).triangularView<Eigen::Lower>().solveInPlace(w.ytmp.head(r));
        y -= w.ytmp.head(r);
      }
      w.N.topLeftCorner(r, r).triangularView<Eigen::Lower>().transpose().solveInPlace(y);
      for (int i = 0; i < r; ++i) w.xpos[F.col0 + w.nperm[i]] = y[i];
    }
  }
  for (int k = L - 2; k >= 0; --k) {
    const LevelFactor& F = w.lf[k];
    const int r = F.rank;
    if (r == 0) continue;
    auto seg = w.xpos.segment(F.col0, r);
    seg = w.rhs.segment(F.row0, r);
    const int rest = nf - F.col0 - r;
    if (rest > 0) seg.noalias() -= w.M.block(F.row0, F.col0 + r, r, rest) * w.xpos.segment(F.col0 + r, rest);
    w.M.block(F.row0, F.col0, r, r).triangularView<Eigen::Upper>().solveInPlace(seg);
  }
  for (int p = 0; p < nf; ++p) w.xs[w.perm[p]] = w.xpos[p];
  for (int p = nf; p < n; ++p) w.xs[w.perm[p]] = w.x[w.perm[p]];
}

}  // namespace stride::hqp::detail
