// Input checks of Solver::solve(): sizes against the reserved capacity, finiteness, lb ≤ ub.
#include "solver_internal.hpp"
#include "solver_householder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stride::hqp::detail {

namespace {

template <typename... Args>
bool fail(SolverWorkspace& w, const char* fmt, Args... args) {
  std::snprintf(w.message, sizeof(w.message), fmt, args...);
  return false;
}

// " (name)" pieces for messages: level %d%s%s%s.
const char* pre(const GeneralLevel& lev) { return lev.name.empty() ? "" : " ("; }
const char* nm(const GeneralLevel& lev) { return lev.name.c_str(); }
const char* post(const GeneralLevel& lev) { return lev.name.empty() ? "" : ")"; }

/// Bit q set when a[q] ≠ 0 (nan included), q < 4.
unsigned nonzeroMask4(const double* a) { return nonzeroBits(load2(a)) | nonzeroBits(load2(a + 2)) << 2; }

/// Nonzero lists of the rows of the column-major block A (rows × n, leading dimension lda): row i's list
/// holds count[i] entries at var/val[i * nv ...] in column order. Returns whether an entry is not finite.
/// Sizes are passed by value so that the stores into the lists do not force reloading them.
bool buildNonzeroLists(const double* A, std::size_t lda, int rows, int n, std::size_t nv, int* count, int* var,
                       double* val) {
  for (int i = 0; i < rows; ++i) count[i] = 0;
  double check = 0.0;  // Σ (a − a) over the nonzeros: 0 when all are finite, nan otherwise
  // Rows i .. i+3 of column j, nonzero mask m: each entry is written, and kept (count advanced) when nonzero.
  auto append4 = [&](int i, int j, const double* a, unsigned m) {
    for (int q = 0; q < 4; ++q) {
      const std::size_t e = (i + q) * nv + count[i + q];
      var[e] = j;
      val[e] = a[i + q];
      count[i + q] += (m >> q) & 1u;
      check += a[i + q] - a[i + q];
    }
  };
  const int body8 = rows & ~7, body4 = rows & ~3;
  for (int j = 0; j < n; ++j) {
    const double* a = A + j * lda;
    for (int i = 0; i < body8; i += 8) {
      if (!anyNonzero8(a + i)) continue;
      const unsigned lo = nonzeroMask4(a + i), hi = nonzeroMask4(a + i + 4);
      if (lo) append4(i, j, a, lo);
      if (hi) append4(i + 4, j, a, hi);
    }
    if (body8 < body4) {
      const unsigned m = nonzeroMask4(a + body8);
      if (m) append4(body8, j, a, m);
    }
    if (body4 < rows) {  // the last 1-3 rows (all of a small level), tested together
      bool any = false;
      for (int i = body4; i < rows; ++i) any |= a[i] != 0.0;
      if (any)
        for (int i = body4; i < rows; ++i) {
          const std::size_t e = i * nv + count[i];
          var[e] = j;
          val[e] = a[i];
          count[i] += a[i] != 0.0 ? 1 : 0;
          check += a[i] - a[i];
        }
    }
  }
  return !(check == 0.0);
}

}  // namespace

bool validate(SolverWorkspace& w, const Hierarchy& h, const Eigen::Ref<const Eigen::VectorXd>& x, bool warm,
              const SolverSettings& settings) {
  const int L = static_cast<int>(h.levels.size());
  const int hb = h.has_bounds ? 1 : 0;
  if (static_cast<int>(w.level_cap.size()) != L || w.reserved_bounds != h.has_bounds)
    return fail(w, "hierarchy has %d general levels%s but the solver was reserved for %d%s (call reserve())", L,
                hb ? " and simple bounds" : "", static_cast<int>(w.level_cap.size()),
                w.reserved_bounds ? " and simple bounds" : "");
  if (h.n < 0 || h.n > w.nv_cap)
    return fail(w, "variable count n = %d outside the reserved capacity [0, %d]", h.n, w.nv_cap);
  if (x.size() != h.n)
    return fail(w, "x has size %d, expected n = %d", static_cast<int>(x.size()), h.n);
  if (warm) {
    for (int j = 0; j < h.n; ++j)
      if (!std::isfinite(x[j])) return fail(w, "x guess: element %d is not finite (%g)", j, x[j]);
  }
  for (int k = 0; k < static_cast<int>(settings.regularization.size()); ++k) {
    const double mu = settings.regularization[k];
    if (!(mu >= 0.0) || !std::isfinite(mu))
      return fail(w, "settings.regularization[%d] = %g, expected a finite value >= 0", k, mu);
  }

  for (int j = 0; j < h.n; ++j) w.bound_of[j] = -1;
  if (hb) {
    const SimpleBounds& b = h.bounds;
    if (b.count < 0 || b.count > w.bounds_cap || b.count > b.capacity())
      return fail(w, "level 0 (simple bounds): count = %d outside the reserved capacity [0, %d]", b.count,
                  w.bounds_cap);
    for (int i = 0; i < b.count; ++i) {
      const int j = b.index[i];
      if (j < 0 || j >= h.n)
        return fail(w, "level 0 (simple bounds), row %d: variable index %d outside [0, %d)", i, j, h.n);
      if (w.bound_of[j] >= 0)
        return fail(w, "level 0 (simple bounds), row %d: variable %d already bounded by row %d (merge them)", i,
                    j, w.bound_of[j]);
      w.bound_of[j] = i;
      const double lo = b.lb[i], up = b.ub[i];
      if (std::isnan(lo) || std::isnan(up) || lo == INFINITY || up == -INFINITY)
        return fail(w, "level 0 (simple bounds), row %d (x[%d]): bounds [%g, %g] are not valid numbers", i, j,
                    lo, up);
      if (lo > up)
        return fail(w, "level 0 (simple bounds), row %d (x[%d]): lb = %g > ub = %g", i, j, lo, up);
    }
  }
  for (int k = 0; k < L; ++k) {
    const GeneralLevel& lev = h.levels[k];
    const int q = k + hb;
    if (lev.rows < 0 || lev.rows > w.level_cap[k] || lev.rows > lev.capacity())
      return fail(w, "level %d%s%s%s: rows = %d outside the reserved capacity [0, %d]", q, pre(lev), nm(lev), post(lev), lev.rows,
                  w.level_cap[k]);
    if (lev.A.cols() < h.n)
      return fail(w, "level %d%s%s%s: A has %d columns, fewer than n = %d", q, pre(lev), nm(lev), post(lev),
                  static_cast<int>(lev.A.cols()), h.n);
    if (lev.lb.size() < lev.rows || lev.ub.size() < lev.rows || lev.weight.size() < lev.rows ||
        static_cast<int>(lev.status.size()) < lev.rows)
      return fail(w, "level %d%s%s%s: lb/ub/weight/status shorter than rows = %d", q, pre(lev), nm(lev), post(lev), lev.rows);
    for (int i = 0; i < lev.rows; ++i) {
      const double lo = lev.lb[i], up = lev.ub[i], wt = lev.weight[i];
      if (std::isnan(lo) || std::isnan(up) || lo == INFINITY || up == -INFINITY)
        return fail(w, "level %d%s%s%s, row %d: bounds [%g, %g] are not valid numbers", q, pre(lev), nm(lev), post(lev), i, lo, up);
      if (lo > up) return fail(w, "level %d%s%s%s, row %d: lb = %g > ub = %g", q, pre(lev), nm(lev), post(lev), i, lo, up);
      if (!(wt > 0.0) || !std::isfinite(wt))
        return fail(w, "level %d%s%s%s, row %d: weight = %g, expected a finite value > 0", q, pre(lev), nm(lev), post(lev), i, wt);
    }
    // Nonzeros of each row (the factorisation gathers rows from them) and finiteness, in one pass over A
    // in its storage order (column-major), appending to each row's list. Most entries are zero in a pattern
    // that defeats branch prediction: 8 rows of a column are tested at once and skipped together when all
    // zero, then 4 (measured 3 µs instead of 8–10 µs on test_01.dat for 4 at once).
    const int base = w.row_base[k];
    const std::size_t nv = static_cast<std::size_t>(w.nv_cap);
    const bool bad = buildNonzeroLists(lev.A.data(), static_cast<std::size_t>(lev.A.rows()), lev.rows, h.n, nv,
                                       w.nz_count.data() + base, w.nz_var.data() + base * nv,
                                       w.nz_val.data() + base * nv);
    if (bad) {
      for (int i = 0; i < lev.rows; ++i)
        for (int j = 0; j < h.n; ++j) {
          const double a = lev.A(i, j);
          if (!std::isfinite(a))
            return fail(w, "level %d%s%s%s, row %d, column %d: A = %g is not finite", q, pre(lev), nm(lev), post(lev), i, j, a);
        }
    }
  }
  return true;
}

void initialWorkingSet(Hierarchy& h, bool warm) {
  if (!warm) {
    setColdStartStatuses(h);
    return;
  }
  auto fix = [](RowStatus& s, double lo, double up) {
    if (lo == up) s = RowStatus::Equality;
    else if (s == RowStatus::Equality) s = RowStatus::Lower;
    // An active bound at ±∞ cannot be reached.
    if (s == RowStatus::Lower && !std::isfinite(lo)) s = RowStatus::Inactive;
    if (s == RowStatus::Upper && !std::isfinite(up)) s = RowStatus::Inactive;
  };
  if (h.has_bounds)
    for (int i = 0; i < h.bounds.count; ++i) fix(h.bounds.status[i], h.bounds.lb[i], h.bounds.ub[i]);
  for (GeneralLevel& lev : h.levels)
    for (int i = 0; i < lev.rows; ++i) fix(lev.status[i], lev.lb[i], lev.ub[i]);
}

}  // namespace stride::hqp::detail

namespace stride::hqp {

void setColdStartStatuses(Hierarchy& h) {
  auto reset = [](std::vector<RowStatus>& status, const Eigen::VectorXd& lb, const Eigen::VectorXd& ub, int rows) {
    for (int i = 0; i < rows; ++i)
      status[static_cast<std::size_t>(i)] = lb[i] == ub[i] ? RowStatus::Equality : RowStatus::Inactive;
  };
  if (h.has_bounds) reset(h.bounds.status, h.bounds.lb, h.bounds.ub, h.bounds.count);
  for (GeneralLevel& lev : h.levels) reset(lev.status, lev.lb, lev.ub, lev.rows);
}

}  // namespace stride::hqp
