// The last level by blocks: its normal equations formed, and when possible solved, block by block.
//
// Why: substituting the pivot map x_P = p − Ŝ x_N into the last level's rows fills every row that uses a
// pivot q with the support of Ŝ_q. In the paper's controller (the LexLS snapshot test_01) the preview's
// first CoM jerks are pivots of the dynamics level whose Ŝ rows span the whole-body variables, and half
// of the last level's rows use them: the substituted rows are dense (47 rows over 50 variables), although
// the rows of the x preview, of the y preview and of the whole body are independent once those few
// pivots stay variables.
//
// Keeping those "hub" pivots H as variables, the rows are B̃ z over z = [x_N; x_H] and the pivot map of
// the hubs is the constraint C z = p_H, C = [Ŝ_H  I]. Then
//   Ñ = B̃ᵀ B̃ + μ² I_N   is block diagonal over the connected components of the rows' supports, and
//   N = Zᵀ Ñ Z, Z = [I; −Ŝ_H]   (the substituted normal equations) = Ñ_NN + W Ŝ_H + Ŝ_Hᵀ Wᵀ,
//   with W = ½ Ŝ_Hᵀ Ñ_HH − Ñ_NH (a rank-2|H| correction), g = g̃_N − Ñ_NH p_H − Ŝ_Hᵀ (g̃_H − Ñ_HH p_H).
// When every block of Ñ is positive definite, the last level is solved without forming N:
//   Ñ z = g̃ − Cᵀ λ,  (C Ñ⁻¹ Cᵀ) λ = C Ñ⁻¹ g̃ − p_H,
// (N = Zᵀ Ñ Z is then positive definite too: the last level has full rank and determines all of x_N).
// Otherwise N is formed from the blocks as above for the rank-revealing pivoted Cholesky.
#include "solver_internal.hpp"
#include "solver_householder.hpp"

#include <algorithm>
#include <cmath>

namespace stride::hqp::detail {
namespace {

int findRoot(std::vector<int>& parent, int a) {
  while (parent[a] != a) {
    parent[a] = parent[parent[a]];
    a = parent[a];
  }
  return a;
}

/// Joins b's tree to the tree of root `root`; returns the root of the union (the smaller index).
int join(std::vector<int>& parent, int root, int b) {
  b = findRoot(parent, b);
  if (b == root) return root;
  parent[std::max(root, b)] = std::min(root, b);
  return std::min(root, b);
}

/// Unpivoted Cholesky L Lᵀ of the s × s lower triangle of the block at A (column stride ld), in place,
/// and inv[j] = 1 / L_jj; false when a pivot is ≤ floor. Column axpys (the blocks are small: plain loops
/// beat library calls).
bool choleskyBlock(double* A, int ld, int s, double floor, double* inv) {
  for (int j = 0; j < s; ++j) {
    double* cj = A + static_cast<std::size_t>(j) * ld;
    int k = 0;
    for (; k + 3 < j; k += 4) {  // four previous columns per pass over column j
      const double* c0 = A + static_cast<std::size_t>(k) * ld;
      const double* c1 = c0 + ld;
      const double* c2 = c1 + ld;
      const double* c3 = c2 + ld;
      const double l0 = c0[j], l1 = c1[j], l2 = c2[j], l3 = c3[j];
      const Double2 L0{l0, l0}, L1{l1, l1}, L2{l2, l2}, L3{l3, l3};
      int i = j;
      for (; i + 2 <= s; i += 2)
        store2(cj + i, load2(cj + i) - ((L0 * load2(c0 + i) + L1 * load2(c1 + i)) +
                                        (L2 * load2(c2 + i) + L3 * load2(c3 + i))));
      if (i < s) cj[i] -= (l0 * c0[i] + l1 * c1[i]) + (l2 * c2[i] + l3 * c3[i]);
    }
    for (; k < j; ++k) {
      const double* ck = A + static_cast<std::size_t>(k) * ld;
      const double l = ck[j];
      const Double2 L{l, l};
      int i = j;
      for (; i + 2 <= s; i += 2) store2(cj + i, load2(cj + i) - L * load2(ck + i));
      if (i < s) cj[i] -= l * ck[i];
    }
    if (!(cj[j] > floor)) return false;
    const double ljj = std::sqrt(cj[j]);
    cj[j] = ljj;
    inv[j] = 1.0 / ljj;
    const Double2 V{inv[j], inv[j]};
    int i = j + 1;
    for (; i + 2 <= s; i += 2) store2(cj + i, load2(cj + i) * V);
    if (i < s) cj[i] *= inv[j];
  }
  return true;
}

/// N += B Bᵀ on the lower triangle of the s × s block at N (column stride ldn), B = the s × t block at B
/// (column stride ldb): two columns of N and four columns of B per pass, so that each load of B serves
/// two updates (small blocks: plain loops beat the library's packing).
void gramLower(const double* B, int ldb, int s, int t, double* N, int ldn) {
  auto colB = [&](int q) { return B + static_cast<std::size_t>(q) * ldb; };
  int j = 0;
  for (; j + 1 < s; j += 2) {
    double* n0 = N + static_cast<std::size_t>(j) * ldn;
    double* n1 = n0 + ldn;
    int q = 0;
    for (; q + 3 < t; q += 4) {
      const double *b0 = colB(q), *b1 = colB(q + 1), *b2 = colB(q + 2), *b3 = colB(q + 3);
      const double a0 = b0[j], a1 = b1[j], a2 = b2[j], a3 = b3[j];
      const double e0 = b0[j + 1], e1 = b1[j + 1], e2 = b2[j + 1], e3 = b3[j + 1];
      n0[j] += (a0 * a0 + a1 * a1) + (a2 * a2 + a3 * a3);
      const Double2 A0{a0, a0}, A1{a1, a1}, A2{a2, a2}, A3{a3, a3};
      const Double2 E0{e0, e0}, E1{e1, e1}, E2{e2, e2}, E3{e3, e3};
      int i = j + 1;
      for (; i + 2 <= s; i += 2) {
        const Double2 x0 = load2(b0 + i), x1 = load2(b1 + i), x2 = load2(b2 + i), x3 = load2(b3 + i);
        store2(n0 + i, load2(n0 + i) + ((A0 * x0 + A1 * x1) + (A2 * x2 + A3 * x3)));
        store2(n1 + i, load2(n1 + i) + ((E0 * x0 + E1 * x1) + (E2 * x2 + E3 * x3)));
      }
      if (i < s) {
        const double x0 = b0[i], x1 = b1[i], x2 = b2[i], x3 = b3[i];
        n0[i] += (a0 * x0 + a1 * x1) + (a2 * x2 + a3 * x3);
        n1[i] += (e0 * x0 + e1 * x1) + (e2 * x2 + e3 * x3);
      }
    }
    for (; q < t; ++q) {
      const double* bq = colB(q);
      const double a = bq[j], e = bq[j + 1];
      n0[j] += a * a;
      const Double2 A{a, a}, E{e, e};
      int i = j + 1;
      for (; i + 2 <= s; i += 2) {
        const Double2 x = load2(bq + i);
        store2(n0 + i, load2(n0 + i) + A * x);
        store2(n1 + i, load2(n1 + i) + E * x);
      }
      if (i < s) {
        n0[i] += a * bq[i];
        n1[i] += e * bq[i];
      }
    }
  }
  if (j < s) {  // the last column: its diagonal entry only
    double* n0 = N + static_cast<std::size_t>(j) * ldn;
    for (int q = 0; q < t; ++q) n0[j] += colB(q)[j] * colB(q)[j];
  }
}

/// v[q] ← L⁻¹ v[q] for the s × s lower triangular L (column stride ld, inverse diagonal inv) and G
/// vectors at once: they share the loads of L's columns and their dependency
/// chains (each step waits for the previous one's update) overlap.
template <int G>
void forwardSolveGroup(const double* L, int ld, int s, const double* inv, double* const* v) {
  for (int j = 0; j < s; ++j) {
    const double* cj = L + static_cast<std::size_t>(j) * ld;
    double x[G];
    for (int q = 0; q < G; ++q) x[q] = v[q][j] *= inv[j];
    int i = j + 1;
    for (; i + 2 <= s; i += 2) {
      const Double2 l = load2(cj + i);
      for (int q = 0; q < G; ++q) store2(v[q] + i, load2(v[q] + i) - x[q] * l);
    }
    for (; i < s; ++i)
      for (int q = 0; q < G; ++q) v[q][i] -= x[q] * cj[i];
  }
}

/// v ← L⁻ᵀ v (dot products with four partial sums: the rows of Lᵀ are L's columns).
void backwardSolve(const double* L, int ld, int s, const double* inv, double* v) {
  for (int j = s - 1; j >= 0; --j) {
    const double* cj = L + static_cast<std::size_t>(j) * ld;
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    int i = j + 1;
    for (; i + 3 < s; i += 4) {
      s0 += cj[i] * v[i];
      s1 += cj[i + 1] * v[i + 1];
      s2 += cj[i + 2] * v[i + 2];
      s3 += cj[i + 3] * v[i + 3];
    }
    for (; i < s; ++i) s0 += cj[i] * v[i];
    v[j] = (v[j] - ((s0 + s1) + (s2 + s3))) * inv[j];
  }
}

struct LastLevel {
  int m, t, c0, nf, nr, base;
  std::size_t nv;
  const GeneralLevel* lev;
  /// Offset of row r's nonzeros in the workspace's lists, and its row index in the level.
  int row(const SolverWorkspace& w, int r) const { return w.rowmap[w.lf.back().row0 + r]; }
  std::size_t entries(int i) const { return (base + i) * nv; }
};

/// Index in block order (w.blkN, w.blk_g, w.N) of augmented variable a (x_N: 0 .. nr−1, hubs after).
int blockIndex(const SolverWorkspace& w, int a) { return w.comp_off[w.comp_of[a]] + w.loc[a]; }

/// Pivots used by the touched rows (w.piv_rows), the nonzeros of their rows of Ŝ (w.piv_nz/piv_cnt), and
/// the hubs: pivots used by at least max(4, t/8) rows with at least 4 nonzeros in Ŝ, largest fill
/// (rows × nonzeros) first, at most kMaxHubs. Returns the hub count.
int chooseHubs(SolverWorkspace& w, const LastLevel& L) {
  for (int q = 0; q < L.c0; ++q) {
    w.piv_rows[q] = 0;
    w.hub_of[q] = -1;
  }
  for (int r = 0; r < L.t; ++r) {
    const int i = L.row(w, r);
    const std::size_t e0 = L.entries(i);
    for (int e = 0; e < w.nz_count[L.base + i]; ++e) {
      const int p = w.pos_of[w.nz_var[e0 + e]];
      if (p < L.c0) ++w.piv_rows[p];
    }
  }
  auto fill = [&](int q) { return static_cast<long>(w.piv_rows[q]) * w.piv_cnt[q]; };
  const int min_rows = std::max(4, L.t / 8);
  int nh = 0;
  for (int q = 0; q < L.c0; ++q) {
    w.piv_cnt[q] = 0;
    if (w.piv_rows[q] == 0) continue;
    const double* col = &w.St(0, q);
    const int lv = w.pivot_level[q];
    const int* cand = &w.pm_cols[lv * L.nv];  // where the pivot map of q's level can be nonzero
    int* list = &w.piv_nz[static_cast<std::size_t>(q) * L.nv];
    int c = 0;
    for (int e = 0; e < w.pm_count[lv]; ++e)
      if (col[cand[e]] != 0.0) list[c++] = cand[e];
    w.piv_cnt[q] = c;
    if (w.piv_rows[q] < min_rows || c < 4) continue;
    if (nh < kMaxHubs) {
      w.hubs[nh++] = q;
      continue;
    }
    int small = 0;
    for (int a = 1; a < kMaxHubs; ++a)
      if (fill(w.hubs[a]) < fill(w.hubs[small])) small = a;
    if (fill(w.hubs[small]) < fill(q)) w.hubs[small] = q;
  }
  for (int a = 0; a < nh; ++a) w.hub_of[w.hubs[a]] = a;
  return nh;
}

/// Connected components of the rows' supports over the augmented variables (x_N: 0 .. nr−1, hubs after):
/// w.comp_of, w.loc (index within the component), w.comp_size, w.comp_rows (touched rows), w.row_first
/// (a variable of each row, −1 for an empty row), w.var_at (block order → augmented variable).
int findComponents(SolverWorkspace& w, const LastLevel& L, int nh) {
  const int na = L.nr + nh;
  for (int a = 0; a < na; ++a) w.uf[a] = a;
  // A non-hub pivot's Ŝ row joins its nonzeros once; a row then joins one of them.
  for (int q = 0; q < L.c0; ++q) {
    if (w.piv_rows[q] == 0 || w.hub_of[q] >= 0) continue;
    const int* list = &w.piv_nz[static_cast<std::size_t>(q) * L.nv];
    int root = findRoot(w.uf, list[0]);
    for (int c = 1; c < w.piv_cnt[q]; ++c)
      if (w.uf[list[c]] != root) root = join(w.uf, root, list[c]);
  }
  for (int r = 0; r < L.m; ++r) {
    const int i = L.row(w, r);
    const std::size_t e0 = L.entries(i);
    int first = -1, root = -1;
    for (int e = 0; e < w.nz_count[L.base + i]; ++e) {
      const int p = w.pos_of[w.nz_var[e0 + e]];
      int a = -1;
      if (p >= L.nf) continue;
      if (p >= L.c0) a = p - L.c0;
      else if (w.hub_of[p] >= 0) a = L.nr + w.hub_of[p];
      else if (w.piv_cnt[p] > 0) a = w.piv_nz[static_cast<std::size_t>(p) * L.nv];
      if (a < 0) continue;
      if (first < 0) {
        first = a;
        root = findRoot(w.uf, a);
      } else if (w.uf[a] != root) {
        root = join(w.uf, root, a);
      }
    }
    w.row_first[r] = first;
  }
  int ncomp = 0;
  for (int a = 0; a < na; ++a) {
    const int root = findRoot(w.uf, a);
    if (root == a) {
      w.comp_size[ncomp] = 0;
      w.comp_rows[ncomp] = 0;
      w.comp_of[a] = ncomp++;
    } else {
      w.comp_of[a] = w.comp_of[root];
    }
    w.loc[a] = w.comp_size[w.comp_of[a]]++;
  }
  for (int r = 0; r < L.t; ++r)
    if (w.row_first[r] >= 0) ++w.comp_rows[w.comp_of[w.row_first[r]]];
  int off = 0, col = 0;
  for (int c = 0; c < ncomp; ++c) {
    w.comp_off[c] = off;
    w.comp_col[c] = col;
    off += w.comp_size[c];
    col += w.comp_rows[c];
  }
  for (int a = 0; a < na; ++a) w.var_at[w.comp_off[w.comp_of[a]] + w.loc[a]] = a;
  return ncomp;
}

/// Ñ (lower triangles of its diagonal blocks, in block order, in w.blkN) and g̃ (w.blk_g) from the
/// touched rows reduced by the non-hub pivots (as columns of w.Bt grouped by component) and the sparse
/// untouched rows, with the last level's damping on x_N.
void formBlocks(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& st, const LastLevel& L, int nh,
                int ncomp) {
  const int na = L.nr + nh;
  for (int c = 0; c < ncomp; ++c) w.comp_fill[c] = 0;
  for (int r = 0; r < L.t; ++r) {
    if (w.row_first[r] < 0) continue;
    const int c = w.comp_of[w.row_first[r]];
    const int q = w.comp_col[c] + w.comp_fill[c]++;
    auto b = w.Bt.col(q).head(w.comp_size[c]);
    b.setZero();
    const int i = L.row(w, r);
    const std::size_t e0 = L.entries(i);
    const double wt = L.lev->weight[i];
    double rhs = w.rhs[w.lf.back().row0 + r];
    for (int e = 0; e < w.nz_count[L.base + i]; ++e) {
      const int p = w.pos_of[w.nz_var[e0 + e]];
      if (p >= L.nf) continue;
      const double a = wt * w.nz_val[e0 + e];
      if (p >= L.c0) {
        b[w.loc[p - L.c0]] += a;
      } else if (w.hub_of[p] >= 0) {
        b[w.loc[L.nr + w.hub_of[p]]] += a;
      } else {
        rhs -= a * w.sp[p];
        const int* list = &w.piv_nz[static_cast<std::size_t>(p) * L.nv];
        const double* s = &w.St(0, p);
        for (int cc = 0; cc < w.piv_cnt[p]; ++cc) b[w.loc[list[cc]]] -= a * s[list[cc]];
      }
    }
    w.blk_b[q] = rhs;
  }
  auto g = w.blk_g.head(na);
  g.setZero();
  for (int c = 0; c < ncomp; ++c) {
    const int o = w.comp_off[c], s = w.comp_size[c], q0 = w.comp_col[c], tr = w.comp_rows[c];
    auto Nc = w.blkN.block(o, o, s, s);
    Nc.triangularView<Eigen::Lower>().setZero();
    if (tr == 0) continue;
    gramLower(&w.Bt(0, q0), static_cast<int>(w.Bt.rows()), s, tr, &w.blkN(o, o),
              static_cast<int>(w.blkN.rows()));
    const auto Bc = w.Bt.block(0, q0, s, tr);
    g.segment(o, s).noalias() = Bc * w.blk_b.segment(q0, tr);
  }
  const int k = static_cast<int>(h.levels.size()) - 1;
  accumulateUntouchedRows(w, h, k, [&](int n) { return blockIndex(w, n); }, w.blkN, w.blk_g);
  const double mu = lastLevelDamping(h, st);
  if (mu > 0.0)
    for (int n = 0; n < L.nr; ++n) {
      const int d = blockIndex(w, n);
      w.blkN(d, d) += mu * mu;
    }
}

/// Ñ(a, b) of two augmented variables (lower triangles of the blocks; 0 across components).
double blockEntry(const SolverWorkspace& w, int a, int b) {
  if (w.comp_of[a] != w.comp_of[b]) return 0.0;
  const int ia = blockIndex(w, a), ib = blockIndex(w, b);
  return w.blkN(std::max(ia, ib), std::min(ia, ib));
}

/// Diagonal entry j of the substituted normal equations N = Zᵀ Ñ Z (Z = [I; −Ŝ_H]):
/// N_jj = Ñ_jj − 2 Σ_a Ŝ_aj Ñ_{j,a} + Σ_{a,b} Ŝ_aj Ŝ_bj Ñ_{a,b} over the hubs a, b.
double substitutedDiagonal(const SolverWorkspace& w, const LastLevel& L, int nh, int j) {
  double d = blockEntry(w, j, j);
  for (int a = 0; a < nh; ++a) {
    const double sa = w.St(j, w.hubs[a]);
    if (sa == 0.0) continue;
    d -= 2.0 * sa * blockEntry(w, j, L.nr + a);
    for (int b = 0; b < nh; ++b) d += sa * w.St(j, w.hubs[b]) * blockEntry(w, L.nr + a, L.nr + b);
  }
  return d;
}

/// Solves the last level from the blocks (see the file comment) into w.blk_x; false when a block of Ñ is
/// not positive definite with a margin of 10⁴ over the rank threshold.
/// A variable j of x_N whose diagonal entry of the substituted normal equations N_jj is ≤ normal_equations_rank_tolerance
/// (below any threshold of the dense path's pivoted Cholesky: never one of its pivots) is left
/// undetermined as the dense path leaves it: it keeps its value x_j, Ñ's column j·x_j and the hubs'
/// Ŝ_Hj·x_j go to the right-hand sides (these are roundoff-sized couplings: N_jj bounds them). Such
/// variables (contact forces that no row of the last level uses, once a working set frees them) would
/// otherwise make their block singular. Their count is returned in `undetermined`.
bool solveByBlocks(SolverWorkspace& w, const SolverSettings& st, const LastLevel& L, int nh, int ncomp,
                   int& undetermined) {
  const int na = L.nr + nh;
  double maxd = 0.0;
  for (int a = 0; a < na; ++a) maxd = std::max(maxd, w.blkN(a, a));
  const double floor = 1e4 * st.normal_equations_rank_tolerance * std::max(1.0, maxd);
  auto y = w.blk_z.head(na);
  y = w.blk_g.head(na);
  for (int a = 0; a < nh; ++a) w.blk_p[a] = w.sp[w.hubs[a]];
  std::fill_n(w.blk_fixed.begin(), L.nr, 0);
  undetermined = 0;
  const int ld = static_cast<int>(w.N.rows());
  for (int c = 0; c < ncomp; ++c) {
    const int o = w.comp_off[c], s = w.comp_size[c];
    auto B = w.N.block(o, o, s, s);
    B.triangularView<Eigen::Lower>() = w.blkN.block(o, o, s, s);
    for (int jb = 0; jb < s; ++jb) {
      const int j = w.var_at[o + jb];
      if (j >= L.nr || !(B(jb, jb) <= st.normal_equations_rank_tolerance) ||
          !(substitutedDiagonal(w, L, nh, j) <= st.normal_equations_rank_tolerance))
        continue;
      const double xj = w.x[w.perm[L.c0 + j]];
      for (int i = 0; i < s; ++i)
        if (i != jb) y[o + i] -= B(std::max(i, jb), std::min(i, jb)) * xj;
      for (int a = 0; a < nh; ++a) w.blk_p[a] -= w.St(j, w.hubs[a]) * xj;
      B.row(jb).head(jb).setZero();
      B.col(jb).tail(s - jb - 1).setZero();
      B(jb, jb) = 1.0;
      y[o + jb] = xj;
      w.blk_fixed[j] = 1;
      ++undetermined;
    }
    if (!choleskyBlock(&w.N(o, o), ld, s, floor, &w.blk_inv[o])) return false;
  }
  // With Ñ = L Lᵀ and y = L⁻¹ g̃, U = L⁻¹ Cᵀ: S = C Ñ⁻¹ Cᵀ = Uᵀ U, λ = S⁻¹ (Uᵀ y − p_H) and
  // z = L⁻ᵀ (y − U λ): forward solves for the hubs, one backward solve.
  // C's row a = e_{hub a} + Ŝ_{hub a} touches few components: w.comp_fill[c] = the hubs touching c.
  auto U = w.C.topLeftCorner(na, std::max(nh, 1));
  for (int c = 0; c < ncomp; ++c) w.comp_fill[c] = 0;
  for (int a = 0; a < nh; ++a) {
    const int q = w.hubs[a];
    auto u = U.col(a);
    u.setZero();
    u[blockIndex(w, L.nr + a)] = 1.0;
    w.comp_fill[w.comp_of[L.nr + a]] |= 1 << a;
    const int* list = &w.piv_nz[static_cast<std::size_t>(q) * L.nv];
    for (int c = 0; c < w.piv_cnt[q]; ++c) {
      if (w.blk_fixed[list[c]]) continue;
      u[blockIndex(w, list[c])] = w.St(list[c], q);
      w.comp_fill[w.comp_of[list[c]]] |= 1 << a;
    }
  }
  // Per component, y and the hubs' columns touching it in one pass of forward solves.
  for (int c = 0; c < ncomp; ++c) {
    const int o = w.comp_off[c];
    double* v[1 + kMaxHubs];
    int count = 0;
    v[count++] = y.data() + o;
    for (int a = 0; a < nh; ++a)
      if (w.comp_fill[c] >> a & 1) v[count++] = U.col(a).data() + o;
    inGroupsOf4(count, [&]<int G>(int k) {
      forwardSolveGroup<G>(&w.N(o, o), ld, w.comp_size[c], &w.blk_inv[o], v + k);
    });
  }
  if (nh > 0) {
    double S[kMaxHubs][kMaxHubs], lam[kMaxHubs];
    for (int a = 0; a < nh; ++a) {
      lam[a] = U.col(a).dot(y) - w.blk_p[a];
      for (int b = 0; b <= a; ++b) S[a][b] = U.col(a).dot(U.col(b));
    }
    // S is symmetric positive definite (C has full row rank): Cholesky, then λ.
    for (int j = 0; j < nh; ++j) {
      double d = S[j][j];
      for (int c = 0; c < j; ++c) d -= S[j][c] * S[j][c];
      if (!(d > 0.0)) return false;
      S[j][j] = std::sqrt(d);
      for (int i = j + 1; i < nh; ++i) {
        double v = S[i][j];
        for (int c = 0; c < j; ++c) v -= S[i][c] * S[j][c];
        S[i][j] = v / S[j][j];
      }
    }
    for (int i = 0; i < nh; ++i) {
      for (int c = 0; c < i; ++c) lam[i] -= S[i][c] * lam[c];
      lam[i] /= S[i][i];
    }
    for (int i = nh - 1; i >= 0; --i) {
      for (int c = i + 1; c < nh; ++c) lam[i] -= S[c][i] * lam[c];
      lam[i] /= S[i][i];
    }
    for (int a = 0; a < nh; ++a) y -= lam[a] * U.col(a);
  }
  for (int c = 0; c < ncomp; ++c)
    backwardSolve(&w.N(w.comp_off[c], w.comp_off[c]), ld, w.comp_size[c], &w.blk_inv[w.comp_off[c]],
                  y.data() + w.comp_off[c]);
  const auto& z = y;
  for (int n = 0; n < L.nr; ++n) w.blk_x[n] = z[blockIndex(w, n)];
  return true;
}

/// The substituted normal equations N, g (position order, in w.gram / w.gram_g, both triangles) from the
/// blocks: N = Ñ_NN + W Ŝ_H + Ŝ_Hᵀ Wᵀ, W = ½ Ŝ_Hᵀ Ñ_HH − Ñ_NH, g = g̃_N − Ñ_NH p_H − Ŝ_Hᵀ (g̃_H − Ñ_HH p_H).
void formNormalEquations(SolverWorkspace& w, const LastLevel& L, int nh, int ncomp) {
  const int nr = L.nr;
  auto A = w.gram.topLeftCorner(nr, nr);
  auto g = w.gram_g.head(nr);
  A.setZero();
  for (int c = 0; c < ncomp; ++c) {
    const int o = w.comp_off[c], s = w.comp_size[c];
    for (int j = 0; j < s; ++j) {
      const int b = w.var_at[o + j];
      if (b >= nr) continue;
      for (int i = j; i < s; ++i) {
        const int a = w.var_at[o + i];
        if (a < nr) A(std::max(a, b), std::min(a, b)) = w.blkN(o + i, o + j);
      }
    }
  }
  for (int n = 0; n < nr; ++n) g[n] = w.blk_g[blockIndex(w, n)];
  if (nh > 0) {
    // E = Ñ_NH (nr × nh), F = Ñ_HH, Y = Ŝ_Hᵀ (nr × nh, columns of w.St); W = ½ Y F − E in w.C.
    auto W = w.C.topLeftCorner(nr, nh);
    auto Y = w.C.block(0, nh, nr, nh);
    double F[kMaxHubs][kMaxHubs], u[kMaxHubs];
    for (int a = 0; a < nh; ++a) {
      Y.col(a) = w.St.col(w.hubs[a]).head(nr);
      for (int b = 0; b < nh; ++b) F[a][b] = blockEntry(w, nr + a, nr + b);
    }
    for (int a = 0; a < nh; ++a) {
      u[a] = w.blk_g[blockIndex(w, nr + a)];
      for (int b = 0; b < nh; ++b) u[a] -= F[a][b] * w.sp[w.hubs[b]];
    }
    for (int n = 0; n < nr; ++n) {
      double gn = 0.0;
      for (int a = 0; a < nh; ++a) {
        const double e = blockEntry(w, n, nr + a);
        double yf = 0.0;
        for (int b = 0; b < nh; ++b) yf += Y(n, b) * F[b][a];
        W(n, a) = 0.5 * yf - e;
        gn += e * w.sp[w.hubs[a]] + Y(n, a) * u[a];
      }
      g[n] -= gn;
    }
    A.triangularView<Eigen::Lower>() += W * Y.transpose();
    A.triangularView<Eigen::Lower>() += Y * W.transpose();
  }
  A.triangularView<Eigen::StrictlyUpper>() = A.transpose();
}

}  // namespace

LastLevelBlocks factorLastLevelByBlocks(SolverWorkspace& w, const Hierarchy& h, const SolverSettings& st, int k) {
  const LevelFactor& F = w.lf[k];
  w.blocks_used = false;
  LastLevel L{F.m, F.touched, F.col0, w.nf, w.nf - F.col0, w.row_base[k], static_cast<std::size_t>(w.nv_cap),
              &h.levels[k]};
  if (!st.last_level_blocks || L.m == 0 || L.nr <= 0) return LastLevelBlocks::NotUsed;
  int nh = L.t > 0 ? chooseHubs(w, L) : 0;
  int ncomp = findComponents(w, L, nh);
  // One block even with the hubs kept: substituting them only merges blocks, nothing to gain.
  if (ncomp == 1) return LastLevelBlocks::NotUsed;
  // A hub whose Ŝ row and own variable lie in one component joins nothing: substitute it instead.
  int kept = 0;
  for (int a = 0; a < nh; ++a) {
    const int q = w.hubs[a], comp = w.comp_of[L.nr + a];
    const int* list = &w.piv_nz[static_cast<std::size_t>(q) * L.nv];
    bool joins = false;
    for (int c = 0; c < w.piv_cnt[q] && !joins; ++c) joins = w.comp_of[list[c]] != comp;
    if (joins) w.hubs[kept++] = q;
    else w.hub_of[q] = -1;
  }
  if (kept < nh) {
    nh = kept;
    for (int a = 0; a < nh; ++a) w.hub_of[w.hubs[a]] = a;
    ncomp = findComponents(w, L, nh);
  }
  // Worth it? Dense: the rank-t update over nr² and the Cholesky of nr × nr. Blocks: the same per
  // component and the hubs' forward solves.
  const double nr = L.nr;
  const double dense = 0.5 * L.t * nr * nr + nr * nr * nr / 6.0;
  double blocks = 0.0;
  for (int c = 0; c < ncomp; ++c) {
    const double s = w.comp_size[c];
    blocks += 0.5 * w.comp_rows[c] * s * s + s * s * s / 6.0 + 0.5 * nh * s * s;
  }
  if (2.0 * blocks > dense) return LastLevelBlocks::NotUsed;
  formBlocks(w, h, st, L, nh, ncomp);
  int undetermined = 0;
  const bool ok = solveByBlocks(w, st, L, nh, ncomp, undetermined);
  if (ok) {
    w.lf[k].rank = L.nr - undetermined;
    w.gram_valid = false;
    w.blocks_used = true;
    ++w.block_solves;
    return LastLevelBlocks::Solved;
  }
  formNormalEquations(w, L, nh, ncomp);
  w.gram_valid = true;
  return LastLevelBlocks::NormalEquations;
}

}  // namespace stride::hqp::detail
