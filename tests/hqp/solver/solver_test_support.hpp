// Helpers of the solver tests: hierarchy builders, level norms from x, a KKT certificate checker.
#pragma once

#include <stride/hqp/hierarchy.hpp>
#include <stride/hqp/solver.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace stride::hqp::test {

/// A general level with the given rows (A: m × n) and bounds, capacity = rows.
inline GeneralLevel makeLevel(const Eigen::MatrixXd& A, const Eigen::VectorXd& lb, const Eigen::VectorXd& ub) {
  GeneralLevel lev;
  lev.reserve(static_cast<int>(A.rows()), static_cast<int>(A.cols()));
  lev.A = A;
  lev.lb = lb;
  lev.ub = ub;
  lev.rows = static_cast<int>(A.rows());
  return lev;
}

/// An equality level A x = b.
inline GeneralLevel makeEq(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) { return makeLevel(A, b, b); }

/// Violations of level q at x (simple bounds first when present), weighted squared norm.
inline double levelNormSq(const Hierarchy& h, const Eigen::VectorXd& x, int q) {
  double sum = 0.0;
  if (h.has_bounds && q == 0) {
    for (int i = 0; i < h.bounds.count; ++i) {
      const double xj = x[h.bounds.index[i]];
      const double v = xj - std::clamp(xj, h.bounds.lb[i], h.bounds.ub[i]);
      sum += v * v;
    }
    return sum;
  }
  const GeneralLevel& lev = h.levels[q - (h.has_bounds ? 1 : 0)];
  const Eigen::VectorXd s = lev.A.topLeftCorner(lev.rows, h.n) * x;
  for (int i = 0; i < lev.rows; ++i) {
    const double v = s[i] - std::clamp(s[i], lev.lb[i], lev.ub[i]);
    sum += lev.weight[i] * lev.weight[i] * v * v;
  }
  return sum;
}

/// Random hierarchy: n variables, optional simple bounds on some variables, `levels` general levels of
/// `rows` rows each; a fraction of equalities; some rows copies / combinations of others (rank deficiency).
inline Hierarchy randomHierarchy(std::mt19937& rng, int n, int levels, int rows, bool bounds, double eq_fraction,
                                 double dependent_fraction) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_real_distribution<double> P(0.0, 1.0);
  Hierarchy h;
  h.n = n;
  h.has_bounds = bounds;
  if (bounds) {
    h.bounds.reserve(n);
    int c = 0;
    for (int j = 0; j < n; ++j) {
      if (P(rng) < 0.6) {
        h.bounds.index[c] = j;
        const double a = 0.5 * U(rng), b = std::abs(U(rng)) + 0.05;
        h.bounds.lb[c] = a - b;
        h.bounds.ub[c] = a + b;
        if (P(rng) < 0.05) h.bounds.ub[c] = h.bounds.lb[c];  // a fixed variable
        ++c;
      }
    }
    h.bounds.count = c;
  }
  Eigen::MatrixXd previous;  // rows of the levels above, for dependent rows
  for (int k = 0; k < levels; ++k) {
    Eigen::MatrixXd A(rows, n);
    Eigen::VectorXd lb(rows), ub(rows);
    for (int i = 0; i < rows; ++i) {
      A.row(i) = Eigen::RowVectorXd::NullaryExpr(n, [&] { return U(rng); });
      if (P(rng) < dependent_fraction && (i > 0 || previous.rows() > 0)) {
        // a combination of an earlier row of this level or of a higher level
        if (i > 0 && (previous.rows() == 0 || P(rng) < 0.5)) A.row(i) = 2.0 * U(rng) * A.row(rng() % i);
        else A.row(i) = (1.0 + U(rng)) * previous.row(rng() % previous.rows());
      }
      const double c = 2.0 * U(rng);
      if (P(rng) < eq_fraction) {
        lb[i] = ub[i] = c;
      } else {
        const double width = std::abs(U(rng));
        const double kind = P(rng);
        lb[i] = kind < 0.2 ? -INFINITY : c - width;
        ub[i] = kind > 0.8 ? INFINITY : c + width;
      }
    }
    h.levels.push_back(makeLevel(A, lb, ub));
    Eigen::MatrixXd stacked(previous.rows() + rows, n);
    if (previous.rows() > 0) stacked.topRows(previous.rows()) = previous;
    stacked.bottomRows(rows) = A;
    previous = stacked;
  }
  return h;
}

/// Checks the optimality certificate of the solver's result on h at x:
///  - primal: inactive rows within [lb, ub]; active rows at their bound up to the reported violation;
///  - λ_q^{(q)} of active rows = w (a x − b), 0 on inactive rows;
///  - stationarity of every problem ℓ on the free variables;
///  - lexicographic sign: the first multiplier with |λ| > tol of an active inequality row has the correct
///    sign (≥ 0 on Upper, ≤ 0 on Lower).
inline void expectKkt(const Hierarchy& h, const Solver& s, const Eigen::VectorXd& x, double tol) {
  const int P = h.levelCount();
  const int hb = h.has_bounds ? 1 : 0;
  double scale = 1.0;
  for (const GeneralLevel& lev : h.levels)  // an empty level (the walking hierarchy has one) has no coefficient
    if (lev.rows > 0) scale = std::max(scale, lev.A.topLeftCorner(lev.rows, h.n).cwiseAbs().maxCoeff());
  if (hb) {
    for (int i = 0; i < h.bounds.count; ++i) {
      const double xj = x[h.bounds.index[i]];
      EXPECT_GE(xj, h.bounds.lb[i] - tol) << "bound " << i;
      EXPECT_LE(xj, h.bounds.ub[i] + tol) << "bound " << i;
      const RowStatus st = h.bounds.status[i];
      if (st == RowStatus::Lower || st == RowStatus::Equality) {
        EXPECT_NEAR(xj, h.bounds.lb[i], tol);
      }
      if (st == RowStatus::Upper) {
        EXPECT_NEAR(xj, h.bounds.ub[i], tol);
      }
    }
  }
  for (int k = 0; k < static_cast<int>(h.levels.size()); ++k) {
    const GeneralLevel& lev = h.levels[k];
    const int q = k + hb;
    const Eigen::VectorXd sx = lev.A.topLeftCorner(lev.rows, h.n) * x;
    const auto lam = s.multipliers(q);
    const auto v = s.violation(q);
    ASSERT_EQ(lam.size(), lev.rows);
    for (int i = 0; i < lev.rows; ++i) {
      const RowStatus st = lev.status[i];
      EXPECT_NEAR(v[i], sx[i] - std::clamp(sx[i], lev.lb[i], lev.ub[i]), tol) << "level " << q << " row " << i;
      if (st == RowStatus::Inactive) {
        EXPECT_GE(sx[i], lev.lb[i] - tol) << "level " << q << " row " << i;
        EXPECT_LE(sx[i], lev.ub[i] + tol) << "level " << q << " row " << i;
        EXPECT_EQ(lam[i], 0.0);
      } else {
        const double b = st == RowStatus::Upper ? lev.ub[i] : lev.lb[i];
        EXPECT_NEAR(lam[i], lev.weight[i] * (sx[i] - b), tol * scale) << "level " << q << " row " << i;
        // primal feasibility lb ≤ a x − v ≤ ub
        EXPECT_GE(sx[i] - v[i], lev.lb[i] - tol) << "level " << q << " row " << i;
        EXPECT_LE(sx[i] - v[i], lev.ub[i] + tol) << "level " << q << " row " << i;
      }
    }
  }
  // Stationarity of each problem ℓ on the free variables.
  for (int l = hb; l < P; ++l) {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(h.n);
    for (int k = 0; k < static_cast<int>(h.levels.size()); ++k) {
      const int q = k + hb;
      if (q > l) break;
      const GeneralLevel& lev = h.levels[k];
      // A copy: .col() of the Ref returned by value would outlive it (AddressSanitizer: stack-use-after-scope).
      const Eigen::VectorXd lam = s.lexicographicMultipliers(q).col(l);
      g += lev.A.topLeftCorner(lev.rows, h.n).transpose() * lev.weight.head(lev.rows).cwiseProduct(lam);
    }
    if (hb) {
      const Eigen::VectorXd lam = s.lexicographicMultipliers(0).col(l);
      for (int i = 0; i < h.bounds.count; ++i) g[h.bounds.index[i]] += lam[i];
    }
    EXPECT_LT(g.cwiseAbs().maxCoeff(), tol * scale * 10.0) << "stationarity of problem " << l;
  }
  // Lexicographic sign of the active inequality rows.
  auto checkSign = [&](RowStatus st, const Eigen::Ref<const Eigen::MatrixXd>& lex, int i, int q) {
    if (st != RowStatus::Lower && st != RowStatus::Upper) return;
    for (int l = std::max(q, hb); l < P; ++l) {
      const double lam = lex(i, l);
      if (std::abs(lam) <= 1e-8) continue;
      if (st == RowStatus::Upper) {
        EXPECT_GT(lam, 0.0) << "level " << q << " row " << i << " problem " << l;
      } else {
        EXPECT_LT(lam, 0.0) << "level " << q << " row " << i << " problem " << l;
      }
      return;
    }
  };
  if (hb)
    for (int i = 0; i < h.bounds.count; ++i) checkSign(h.bounds.status[i], s.lexicographicMultipliers(0), i, 0);
  for (int k = 0; k < static_cast<int>(h.levels.size()); ++k)
    for (int i = 0; i < h.levels[k].rows; ++i)
      checkSign(h.levels[k].status[i], s.lexicographicMultipliers(k + hb), i, k + hb);
}

/// Path of test_01.dat: $STRIDE_LEXLS_DATA/test_01.dat, else the path configured by CMake.
inline std::string test01Path() {
  if (const char* dir = std::getenv("STRIDE_LEXLS_DATA")) return std::string(dir) + "/test_01.dat";
  return STRIDE_LEXLS_TEST01;
}

}  // namespace stride::hqp::test
