// Small dense kernels of the factorisation (not installed): Householder reflectors and row patterns of the
// per-level QR, its pivot search, multi-right-hand-side triangular solves (solver_factor.cpp, solver_blocks.cpp,
// solver_multipliers.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace stride::hqp::detail {

/// Row pattern of one column of a level's block: bit i set when row i may be nonzero (a superset of the
/// nonzeros). Blocks of at most 4 or more than 64 rows (or more than 256 columns) are factorised as dense.
using RowMask = std::uint64_t;

/// Two doubles in one vector register (GCC/Clang vector extension; SSE2 on x86-64, NEON on AArch64).
using Double2 = double __attribute__((vector_size(16)));

inline Double2 load2(const double* p) {
  Double2 r;
  std::memcpy(&r, p, sizeof r);
  return r;
}

inline void store2(double* p, Double2 x) { std::memcpy(p, &x, sizeof x); }

/// Runs body.template operator()<G>(k) for k = 0, 4, 8, … < count with G = min(4, count − k): the kernels
/// below take their column count as a compile-time constant, so that the columns' accumulators stay in
/// registers.
template <typename Body>
inline void inGroupsOf4(int count, Body&& body) {
  for (int k = 0; k < count; k += 4) {
    switch (std::min(4, count - k)) {
      case 4: body.template operator()<4>(k); break;
      case 3: body.template operator()<3>(k); break;
      case 2: body.template operator()<2>(k); break;
      default: body.template operator()<1>(k); break;
    }
  }
}

/// X ← R⁻¹ X for the r × r upper triangular R (column stride ldr) and the r × nc block X (column stride
/// ldx): column axpys (R read in storage order), four columns of X per pass, two rows per vector
/// operation. The sizes here (r ≤ ~30, tens of columns) are below those where the library's blocked solve
/// pays for its packing.
inline void solveUpperInPlace(const double* R, int ldr, int r, double* X, int ldx, int nc) {
  auto col = [&](int j) { return R + static_cast<std::size_t>(j) * ldr; };
  int c = 0;
  for (; c + 3 < nc; c += 4) {
    double* x[4];
    for (int q = 0; q < 4; ++q) x[q] = X + static_cast<std::size_t>(c + q) * ldx;
    for (int j = r - 1; j >= 0; --j) {
      const double* rj = col(j);
      const double inv = 1.0 / rj[j];
      double a[4];
      for (int q = 0; q < 4; ++q) a[q] = x[q][j] *= inv;
      int i = 0;
      for (; i + 2 <= j; i += 2) {
        const Double2 ri = load2(rj + i);
        for (int q = 0; q < 4; ++q) store2(x[q] + i, load2(x[q] + i) - a[q] * ri);
      }
      for (; i < j; ++i)
        for (int q = 0; q < 4; ++q) x[q][i] -= a[q] * rj[i];
    }
  }
  for (; c < nc; ++c) {
    double* x0 = X + static_cast<std::size_t>(c) * ldx;
    for (int j = r - 1; j >= 0; --j) {
      const double* rj = col(j);
      const double a0 = x0[j] /= rj[j];
      if (a0 == 0.0) continue;
      int i = 0;
      for (; i + 2 <= j; i += 2) store2(x0 + i, load2(x0 + i) - a0 * load2(rj + i));
      for (; i < j; ++i) x0[i] -= a0 * rj[i];
    }
  }
}

/// Pivot search of the QR over i ∈ [0, n), n ≥ 1: best = the first i with the largest x[i]; alt_max = the
/// largest x[i] + pen[i] (pen[i] is 0 or −∞: the largest x over the unpenalised entries, −∞ when there are
/// none), whose position firstReaching() finds when the caller needs it. Maxima two lanes at a time, then
/// the first position that reaches the largest (the same choice as a scalar scan with strict >).
inline void pivotSearch(const double* x, const double* pen, int n, int& best, double& alt_max) {
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  Double2 vb = {kNone, kNone}, va = vb;
  int i = 0;
  for (; i + 2 <= n; i += 2) {
    const Double2 c = load2(x + i), d = c + load2(pen + i);
    vb = c > vb ? c : vb;
    va = d > va ? d : va;
  }
  double mb = vb[0] > vb[1] ? vb[0] : vb[1], ma = va[0] > va[1] ? va[0] : va[1];
  for (; i < n; ++i) {
    mb = x[i] > mb ? x[i] : mb;
    ma = x[i] + pen[i] > ma ? x[i] + pen[i] : ma;
  }
  best = 0;
  while (x[best] != mb) ++best;
  alt_max = ma;
}

/// The first i with x[i] + pen[i] == value (present).
inline int firstReaching(const double* x, const double* pen, double value) {
  int i = 0;
  while (x[i] + pen[i] != value) ++i;
  return i;
}

/// Applies H = I − τ u uᵀ, u = [1; v] (v of length len), to the C columns y[c] (each of length len + 1) in
/// one pass: C independent dot products two rows at a time, then C axpys, so the loads of v are shared and
/// the dependency chains of the sums overlap.
template <int C>
inline void reflectColumns(const double* v, int len, double tau, double* const* y) {
  Double2 acc[C];
  for (int c = 0; c < C; ++c) acc[c] = Double2{0.0, 0.0};
  int i = 0;
  for (; i + 2 <= len; i += 2) {
    const Double2 vi = load2(v + i);
    for (int c = 0; c < C; ++c) acc[c] += vi * load2(y[c] + 1 + i);
  }
  double d[C];
  for (int c = 0; c < C; ++c) d[c] = y[c][0] + (acc[c][0] + acc[c][1]);
  if (i < len)
    for (int c = 0; c < C; ++c) d[c] += v[i] * y[c][1 + i];
  Double2 dd[C];
  for (int c = 0; c < C; ++c) {
    d[c] *= tau;
    y[c][0] -= d[c];
    dd[c] = Double2{d[c], d[c]};
  }
  for (i = 0; i + 2 <= len; i += 2) {
    const Double2 vi = load2(v + i);
    for (int c = 0; c < C; ++c) store2(y[c] + 1 + i, load2(y[c] + 1 + i) - dd[c] * vi);
  }
  if (i < len)
    for (int c = 0; c < C; ++c) y[c][1 + i] -= d[c] * v[i];
}

/// As reflectColumns for a reflector with sparse support u = e_0 + Σ_s v[s] e_{off[s]} (len entries, off
/// increasing, ≥ 1): only the rows of the support are read and written.
template <int C>
inline void reflectColumnsSparse(const double* v, const int* off, int len, double tau, double* const* y) {
  double d[C];
  for (int c = 0; c < C; ++c) d[c] = y[c][0];
  for (int s = 0; s < len; ++s) {
    const double vs = v[s];
    const int o = off[s];
    for (int c = 0; c < C; ++c) d[c] += vs * y[c][o];
  }
  for (int c = 0; c < C; ++c) {
    d[c] *= tau;
    y[c][0] -= d[c];
  }
  for (int s = 0; s < len; ++s) {
    const double vs = v[s];
    const int o = off[s];
    for (int c = 0; c < C; ++c) y[c][o] -= d[c] * vs;
  }
}

/// Bit 0: x[0] ≠ 0, bit 1: x[1] ≠ 0.
inline unsigned nonzeroBits(Double2 x) {
#ifdef __SSE2__
  return static_cast<unsigned>(_mm_movemask_pd(_mm_cmpneq_pd(x, _mm_setzero_pd())));
#else
  return static_cast<unsigned>(x[0] != 0.0) | (static_cast<unsigned>(x[1] != 0.0) << 1);
#endif
}

/// One pass of a reflector over C columns: over the rows 0 .. hi (dense: reflectColumns with v) or over
/// the support rows only (reflectColumnsSparse with the n values vs at offsets off).
template <int C>
inline void reflectGroup(bool dense, const double* v, int hi, const double* vs, const int* off, int n,
                         double tau, double* const* y) {
  if (dense) reflectColumns<C>(v, hi, tau, y);
  else reflectColumnsSparse<C>(vs, off, n, tau, y);
}

/// Squared norm of x[0 .. m) (m ≤ 64) and its pattern (bit i set when x[i] ≠ 0), in one pass.
inline double squaredNormAndPattern(const double* x, int m, RowMask& pattern) {
  Double2 acc{0.0, 0.0};
  RowMask bits = 0;
  int i = 0;
  for (; i + 2 <= m; i += 2) {
    const Double2 xi = load2(x + i);
    acc += xi * xi;
    bits |= static_cast<RowMask>(nonzeroBits(xi)) << i;
  }
  double sum = acc[0] + acc[1];
  if (i < m) {
    sum += x[i] * x[i];
    bits |= static_cast<RowMask>(x[i] != 0.0) << i;
  }
  pattern = bits;
  return sum;
}

/// Σ x_i² over x[0 .. n).
inline double squaredNorm(const double* x, int n) {
  Double2 acc{0.0, 0.0};
  int i = 0;
  for (; i + 2 <= n; i += 2) {
    const Double2 xi = load2(x + i);
    acc += xi * xi;
  }
  double sum = acc[0] + acc[1];
  if (i < n) sum += x[i] * x[i];
  return sum;
}

/// Householder reflector of x = [α; t] (t of length len): H = I − τ u uᵀ, u = [1; v], H x = β e_0. v
/// overwrites t. Eigen's makeHouseholder formulas (β = −sign(α) ‖x‖, v = t / (α − β), τ = (β − α) / β; τ = 0,
/// β = α when t is zero), with one reciprocal instead of len divisions.
inline void makeReflector(double* x, int len, double& tau, double& beta) {
  const double alpha = x[0];
  double* t = x + 1;
  const double tail = squaredNorm(t, len);
  if (tail <= std::numeric_limits<double>::min()) {
    tau = 0.0;
    beta = alpha;
    for (int i = 0; i < len; ++i) t[i] = 0.0;
    return;
  }
  beta = std::sqrt(alpha * alpha + tail);
  if (alpha >= 0.0) beta = -beta;
  const double scale = 1.0 / (alpha - beta);
  for (int i = 0; i < len; ++i) t[i] *= scale;
  tau = (beta - alpha) / beta;
}

/// s[q] = Σ_i g[q][i] x[i], i < len, for the T rows g[q]: T dot products sharing the loads of x.
template <int T>
inline void dotRows(const double* const* g, const double* x, int len, double* s) {
  Double2 acc[T];
  for (int q = 0; q < T; ++q) acc[q] = Double2{0.0, 0.0};
  int i = 0;
  for (; i + 2 <= len; i += 2) {
    const Double2 xi = load2(x + i);
    for (int q = 0; q < T; ++q) acc[q] += load2(g[q] + i) * xi;
  }
  for (int q = 0; q < T; ++q) s[q] = acc[q][0] + acc[q][1];
  if (i < len)
    for (int q = 0; q < T; ++q) s[q] += g[q][i] * x[i];
}

/// y[0 .. n) += a x[0 .. n) (short vectors: no alignment prologue).
inline void axpy(double a, const double* x, double* y, int n) {
  const Double2 a2{a, a};
  int i = 0;
  for (; i + 2 <= n; i += 2) store2(y + i, load2(y + i) + a2 * load2(x + i));
  if (i < n) y[i] += a * x[i];
}

/// y[0 .. n) = x[0 .. n) (short vectors).
inline void copy(const double* x, double* y, int n) {
  int i = 0;
  for (; i + 2 <= n; i += 2) store2(y + i, load2(x + i));
  if (i < n) y[i] = x[i];
}

/// Bitwise or of the entries of a and b: ±0 only when all four are ±0 (a nonzero or nan keeps a bit set
/// besides the sign), so that one comparison tests several entries.
inline Double2 orBits(Double2 a, Double2 b) {
  using Bits2 = long long __attribute__((vector_size(16)));
  return reinterpret_cast<Double2>(reinterpret_cast<Bits2>(a) | reinterpret_cast<Bits2>(b));
}

/// Whether any of x[0 .. 8) is nonzero (nan counts as nonzero), by one comparison.
inline bool anyNonzero8(const double* x) {
  const Double2 lo = orBits(load2(x), load2(x + 2)), hi = orBits(load2(x + 4), load2(x + 6));
  return nonzeroBits(orBits(lo, hi)) != 0;
}

/// Whether x[0 .. n) is all zero (eight entries per test, then two).
inline bool allZero(const double* x, int n) {
  int i = 0;
  for (; i + 8 <= n; i += 8)
    if (anyNonzero8(x + i)) return false;
  for (; i + 2 <= n; i += 2)
    if (nonzeroBits(load2(x + i)) != 0) return false;
  return i == n || x[i] == 0.0;
}

/// x[0 .. n) = 0; a few entries by direct stores (a library call costs more than storing them).
inline void setZero(double* x, int n) {
  switch (n) {
    case 8: x[7] = 0.0; [[fallthrough]];
    case 7: x[6] = 0.0; [[fallthrough]];
    case 6: x[5] = 0.0; [[fallthrough]];
    case 5: x[4] = 0.0; [[fallthrough]];
    case 4: x[3] = 0.0; [[fallthrough]];
    case 3: x[2] = 0.0; [[fallthrough]];
    case 2: x[1] = 0.0; [[fallthrough]];
    case 1: x[0] = 0.0; [[fallthrough]];
    case 0: return;
    default: std::memset(x, 0, sizeof(double) * static_cast<std::size_t>(n));
  }
}


}  // namespace stride::hqp::detail
