// The non-negative least squares of the first-order test (framework/hqp/src/solver_descent.cpp) against an
// enumeration of its passive sets: min ‖A μ − f‖ over μ ≥ 0 has a unique residual r = f − A μ (the
// objective is strictly convex in A μ), and some optimum has linearly independent support (Carathéodory),
// so the optimum is the support S, A_S of full column rank, whose least-squares z_S is ≥ 0 and whose
// residual has A_jᵀ r ≤ 0 for every j — found by trying every S. The generators include duplicates and
// ± pairs (the cone's equality rows enter as both signs), as the solver's do.
#include "solver_internal.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>

#include <random>

namespace {

using stride::hqp::DescentWorkspace;
using stride::hqp::detail::nonNegativeLeastSquares;
using stride::hqp::detail::reserveNonNegativeLeastSquares;

/// The residual of the NNLS optimum by enumeration of the supports (m ≤ 16).
Eigen::VectorXd enumeratedResidual(const Eigen::MatrixXd& A, const Eigen::VectorXd& f) {
  const int m = static_cast<int>(A.cols()), n = static_cast<int>(A.rows());
  const double tol = 1e-9 * (1.0 + A.norm() * f.norm());
  for (unsigned set = 0; set < (1u << m); ++set) {
    std::vector<int> S;
    for (int j = 0; j < m; ++j)
      if (set & (1u << j)) S.push_back(j);
    if (static_cast<int>(S.size()) > n) continue;
    Eigen::VectorXd r = f;
    if (!S.empty()) {
      Eigen::MatrixXd AS(n, static_cast<int>(S.size()));
      for (std::size_t q = 0; q < S.size(); ++q) AS.col(static_cast<int>(q)) = A.col(S[q]);
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(AS);
      if (qr.rank() < AS.cols()) continue;
      const Eigen::VectorXd z = qr.solve(f);
      if (z.minCoeff() < -tol) continue;
      r -= AS * z;
    }
    if ((A.transpose() * r).maxCoeff() <= tol) return r;
  }
  ADD_FAILURE() << "no support satisfies the optimality conditions";
  return f;
}

/// A random n × m generator matrix with dependent columns: column pairs ±a, a duplicate, a sum of two.
Eigen::MatrixXd generators(std::mt19937& rng, int n, int m) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd A(n, m);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) A(i, j) = g(rng);
  A.col(1) = -A.col(0);               // an equality row's two generators
  A.col(3) = A.col(2);                // a row repeated
  A.col(5) = A.col(2) + 0.5 * A.col(4);  // a row dependent on two others
  return A;
}

TEST(NonNegativeLeastSquares, MatchesTheEnumerationOfSupportsWithDependentGenerators) {
  std::mt19937 rng(2718);
  std::normal_distribution<double> g;
  int active_cases = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + trial % 5, m = 6 + trial % 7;  // n 2..6, m 6..12: more generators than variables
    const Eigen::MatrixXd A = generators(rng, n, m);
    Eigen::VectorXd f(n);
    for (int i = 0; i < n; ++i) f[i] = g(rng);
    DescentWorkspace c;
    reserveNonNegativeLeastSquares(c, n, m);
    c.A.topLeftCorner(n, m) = A;
    c.cols = m;
    c.f.head(n) = f;
    nonNegativeLeastSquares(c, n);
    const Eigen::VectorXd expected = enumeratedResidual(A, f);
    const Eigen::VectorXd mu = c.mu.head(m), r = c.r.head(n);
    EXPECT_GE(mu.minCoeff(), 0.0) << "trial " << trial;
    EXPECT_LT((r - (f - A * mu)).norm(), 1e-12 * (1.0 + f.norm())) << "trial " << trial;  // r is μ's residual
    EXPECT_LT((r - expected).norm(), 1e-9 * (1.0 + f.norm())) << "trial " << trial;
    if ((f - r).norm() > 1e-6) ++active_cases;
  }
  EXPECT_GT(active_cases, 250);  // most trials have a non-trivial optimum (f outside the polar cone)
}

TEST(NonNegativeLeastSquares, AGradientInsideTheConeLeavesNoResidual) {
  // f = 2 a₀ + 3 a₂ lies in the cone: the residual is zero (the first-order test's "optimal").
  std::mt19937 rng(11);
  const int n = 5, m = 9;
  const Eigen::MatrixXd A = generators(rng, n, m);
  DescentWorkspace c;
  reserveNonNegativeLeastSquares(c, n, m);
  c.A.topLeftCorner(n, m) = A;
  c.cols = m;
  c.f.head(n) = 2.0 * A.col(0) + 3.0 * A.col(2);
  nonNegativeLeastSquares(c, n);
  EXPECT_LT(c.r.head(n).norm(), 1e-12 * c.f.head(n).norm());
}

TEST(NonNegativeLeastSquares, MoreIndependentGeneratorsThanVariablesFillThePassiveSetWithoutOverflow) {
  // n = 3 with 40 generators spanning every direction: the optimum is f itself (r = 0), reached with at
  // most n passive columns.
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  const int n = 3, m = 40;
  Eigen::MatrixXd A(n, m);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) A(i, j) = g(rng);
  DescentWorkspace c;
  reserveNonNegativeLeastSquares(c, n, m);
  c.A.topLeftCorner(n, m) = A;
  c.cols = m;
  c.f.head(n) = Eigen::Vector3d(1.0, -2.0, 0.5);
  nonNegativeLeastSquares(c, n);
  EXPECT_LT(c.r.head(n).norm(), 1e-12);
  EXPECT_LE((c.mu.head(m).array() > 0).count(), n);
}

}  // namespace
