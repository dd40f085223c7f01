// The factorisation kept across active-set changes (levels above a change kept, bound fixing that only
// deletes a row/column of the last level's normal equations or, by Givens rotations, of its Cholesky
// factor, the last level's rows reduced through the pivot map of the levels above) against a fresh
// factorisation: after a solve with many activations and
// deactivations, a new solver started from the final working set and x needs one factorisation and no
// change, and gives the same x and the same lexicographic multipliers. The hierarchies have the structure
// of the controller's (sparse rows, simple bounds, a last level of regularisation rows on every variable
// plus sparse tasks), so the last level's touched rows hit the pivots of several levels above.
#include "solver_test_support.hpp"

#include <stride/hqp/lexls_io.hpp>

#include <fstream>

namespace stride::hqp::test {
namespace {

/// Sparse structured hierarchy: bounds on 60 % of the variables, `levels` − 1 levels of sparse rows
/// (density 0.3, a third of them inequalities), then a last level of unit rows on every variable (every
/// other one when `deficient`: the last level then leaves variables undetermined) and `tasks` sparse
/// task rows.
Hierarchy structuredHierarchy(std::mt19937& rng, int n, int levels, int rows, int tasks, bool deficient) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_real_distribution<double> P(0.0, 1.0);
  Hierarchy h;
  h.n = n;
  h.has_bounds = true;
  h.bounds.reserve(n);
  int c = 0;
  for (int j = 0; j < n; ++j) {
    if (P(rng) >= 0.6) continue;
    h.bounds.index[c] = j;
    const double a = 0.3 * U(rng), b = 0.2 + 0.5 * std::abs(U(rng));
    h.bounds.lb[c] = a - b;
    h.bounds.ub[c] = a + b;
    ++c;
  }
  h.bounds.count = c;
  auto sparseRow = [&](Eigen::MatrixXd& A, int i) {
    A.row(i).setZero();
    for (int j = 0; j < n; ++j)
      if (P(rng) < 0.3) A(i, j) = U(rng);
    A(i, static_cast<int>(rng() % n)) = 1.0 + std::abs(U(rng));  // never an empty row
  };
  for (int k = 0; k + 1 < levels; ++k) {
    Eigen::MatrixXd A(rows, n);
    Eigen::VectorXd lb(rows), ub(rows);
    for (int i = 0; i < rows; ++i) {
      sparseRow(A, i);
      const double t = 2.0 * U(rng);
      if (i % 3 == 2) {
        lb[i] = t - 0.3;
        ub[i] = t + 0.3;
      } else {
        lb[i] = ub[i] = t;
      }
    }
    h.levels.push_back(makeLevel(A, lb, ub));
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + tasks, n);
  Eigen::VectorXd b(n + tasks);
  for (int j = 0; j < n; ++j) {
    A(j, j) = deficient && j % 2 == 1 ? 0.0 : 1.0;
    b[j] = 3.0 * U(rng);
  }
  for (int i = 0; i < tasks; ++i) {
    sparseRow(A, n + i);
    b[n + i] = 3.0 * U(rng);
  }
  GeneralLevel last = makeEq(A, b);
  for (int i = 0; i < n; ++i) last.weight[i] = 0.1;  // regularisation rows weigh less than the tasks
  h.levels.push_back(last);
  return h;
}

/// A fresh solver from h's statuses and x reproduces the solution of `kept` in one factorisation.
void expectFreshAgrees(Hierarchy& h, const Solver& kept, const Eigen::VectorXd& x) {
  Hierarchy hf = h;
  Solver fresh;
  fresh.reserve(hf);
  Eigen::VectorXd xf = x;
  const SolveInfo info = fresh.solve(hf, xf, true);
  ASSERT_EQ(info.status, SolveStatus::Solved);
  EXPECT_EQ(info.iterations, 0);
  EXPECT_EQ(info.factorizations, 1);
  const double scale = std::max(1.0, x.cwiseAbs().maxCoeff());
  EXPECT_LE((xf - x).cwiseAbs().maxCoeff(), 1e-9 * scale);
  for (int q = 0; q < h.levelCount(); ++q) {
    const Eigen::MatrixXd a = kept.lexicographicMultipliers(q);
    const Eigen::MatrixXd b = fresh.lexicographicMultipliers(q);
    ASSERT_EQ(a.rows(), b.rows());
    const double mscale = std::max(1.0, a.cwiseAbs().maxCoeff());
    EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-7 * mscale) << "level " << q;
    EXPECT_NEAR(kept.violationNormSq(q), fresh.violationNormSq(q), 1e-9 * std::max(1.0, kept.violationNormSq(q)))
        << "level " << q;
  }
}

struct Shape {
  int n, levels, rows, tasks;
  bool deficient;
};

class HqpSolverIncremental : public ::testing::TestWithParam<Shape> {};

TEST_P(HqpSolverIncremental, KeptFactorisationMatchesFreshOne) {
  const Shape sh = GetParam();
  std::mt19937 rng(77 + sh.n * 5 + sh.levels * 11 + sh.rows);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int changes = 0, updates = 0;
  constexpr int kTrials = 15;
  for (int trial = 0; trial < kTrials; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Hierarchy h = structuredHierarchy(rng, sh.n, sh.levels, sh.rows, sh.tasks, sh.deficient);
    Solver s;
    s.reserve(h);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
    auto solveAndCompare = [&](bool warm) {
      const SolveInfo info = s.solve(h, x, warm);
      ASSERT_EQ(info.status, SolveStatus::Solved);
      changes += info.iterations;
      updates += info.updates;
      expectKkt(h, s, x, 1e-8);
      expectFreshAgrees(h, s, x);
    };
    ASSERT_NO_FATAL_FAILURE(solveAndCompare(false));
    // Next cycles: targets move, warm start from the previous solution (activations and deactivations).
    for (int cycle = 0; cycle < 3; ++cycle) {
      for (GeneralLevel& lev : h.levels)
        for (int i = 0; i < lev.rows; ++i) {
          const double d = 0.3 * U(rng);
          lev.lb[i] += d;
          lev.ub[i] += d;
        }
      ASSERT_NO_FATAL_FAILURE(solveAndCompare(true));
    }
  }
  // The kept-factorisation paths were exercised: several changes per solve on average, and bounds fixing
  // variables of the last level were absorbed by the Givens deletion from its Cholesky factor.
  EXPECT_GE(changes, 3 * kTrials);
  EXPECT_GE(updates, 1);
}

INSTANTIATE_TEST_SUITE_P(Shapes, HqpSolverIncremental,
                         ::testing::Values(Shape{8, 2, 3, 2, false}, Shape{12, 3, 4, 3, false},
                                           Shape{20, 4, 5, 6, false}, Shape{30, 3, 9, 10, false},
                                           Shape{40, 5, 6, 12, false}, Shape{12, 3, 3, 2, true},
                                           Shape{20, 3, 4, 4, true}, Shape{40, 4, 6, 8, true}));

TEST(HqpSolverIncremental, Test01ColdMatchesFreshFactorisation) {
  const std::string path = test01Path();
  if (!std::ifstream(path).good()) GTEST_SKIP() << "LexLS data file not found: " << path;
  Hierarchy h = readLexls(path, nullptr);
  Solver s;
  s.reserve(h);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
  const SolveInfo cold = s.solve(h, x, false);
  ASSERT_EQ(cold.status, SolveStatus::Solved);
  EXPECT_GE(cold.iterations, 5);  // bound fixings that keep the levels above, rows of the top level
  expectFreshAgrees(h, s, x);
}

}  // namespace
}  // namespace stride::hqp::test
