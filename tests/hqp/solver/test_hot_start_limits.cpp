// Hot start (a correct guess solves in one factorisation), iteration cap and time budget.
#include "solver_test_support.hpp"

namespace stride::hqp::test {
namespace {

Hierarchy boxProblem(int n) {
  // 0-centred box bounds |x_j| ≤ 0.1 and a target far outside: many bounds become active.
  Hierarchy h;
  h.n = n;
  h.has_bounds = true;
  h.bounds.reserve(n);
  h.bounds.count = n;
  for (int j = 0; j < n; ++j) {
    h.bounds.index[j] = j;
    h.bounds.lb[j] = -0.1;
    h.bounds.ub[j] = 0.1;
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(n, n);
  for (int j = 0; j + 1 < n; ++j) A(j, j + 1) = 0.5;
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -3.0, 3.0);
  h.levels.push_back(makeEq(A, b));
  return h;
}

/// A cold solve of h with `settings`; x (size h.n) receives the point.
SolveInfo solveCold(Hierarchy& h, const SolverSettings& settings, Eigen::VectorXd& x) {
  Solver s(settings);
  s.reserve(h);
  x = Eigen::VectorXd::Zero(h.n);
  return s.solve(h, x, false);
}

TEST(HqpSolverHotStart, CorrectGuessSolvesInOneFactorisation) {
  Hierarchy h = boxProblem(10);
  Solver s;
  s.reserve(h);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
  const SolveInfo cold = s.solve(h, x, false);
  ASSERT_EQ(cold.status, SolveStatus::Solved);
  EXPECT_GT(cold.iterations, 3);
  const double norm = s.violationNormSq(1);
  // The statuses now hold the optimal active set: the guess alone (x reset) must suffice.
  Eigen::VectorXd x2 = Eigen::VectorXd::Zero(h.n);
  const SolveInfo warm = s.solve(h, x2, true);
  ASSERT_EQ(warm.status, SolveStatus::Solved);
  EXPECT_EQ(warm.iterations, 0);
  EXPECT_EQ(warm.factorizations, 1);
  EXPECT_NEAR(s.violationNormSq(1), norm, 1e-12);
  EXPECT_LT((x2 - x).norm(), 1e-12);
}

TEST(HqpSolverHotStart, ColdIgnoresTheStatuses) {
  Hierarchy h = boxProblem(6);
  Solver s;
  s.reserve(h);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
  const SolveInfo a = s.solve(h, x, false);
  for (int i = 0; i < h.bounds.count; ++i) h.bounds.status[i] = RowStatus::Upper;  // a wrong guess
  Eigen::VectorXd y = Eigen::VectorXd::Constant(h.n, 42.0);
  const SolveInfo b = s.solve(h, y, false);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_LT((x - y).norm(), 1e-12);
}

TEST(HqpSolverLimits, IterationCapReturnsAFeasiblePoint) {
  Hierarchy h = boxProblem(10);
  SolverSettings st;
  st.max_iterations = 2;
  Solver s(st);
  s.reserve(h);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
  const SolveInfo info = s.solve(h, x, false);
  EXPECT_EQ(info.status, SolveStatus::IterationLimit);
  EXPECT_EQ(info.iterations, 2);
  for (int i = 0; i < h.bounds.count; ++i) {
    EXPECT_GE(x[i], -0.1 - 1e-12);
    EXPECT_LE(x[i], 0.1 + 1e-12);
  }
  // Continuing from the returned point and working set finishes the job.
  s.settings().max_iterations = 200;
  const SolveInfo rest = s.solve(h, x, true);
  EXPECT_EQ(rest.status, SolveStatus::Solved);
  Solver fresh;
  fresh.reserve(h);
  Eigen::VectorXd xc = Eigen::VectorXd::Zero(h.n);
  ASSERT_EQ(fresh.solve(h, xc, false).status, SolveStatus::Solved);
  EXPECT_NEAR(s.violationNormSq(1), fresh.violationNormSq(1), 1e-12);
}

TEST(HqpSolverLimits, TimeBudget) {
  Hierarchy h = boxProblem(40);
  SolverSettings st;
  st.time_budget_s = 1e-12;  // exhausted after the first iteration
  Eigen::VectorXd x;
  const SolveInfo info = solveCold(h, st, x);
  EXPECT_EQ(info.status, SolveStatus::TimeLimit);
  EXPECT_EQ(info.iterations, 1);
  EXPECT_STREQ(toString(info.status), "TimeLimit");
}

// The budget on the solving thread's CPU clock stops the same way, and a budget it does not reach changes
// nothing (same iterations as without one).
TEST(HqpSolverLimits, TimeBudgetOnTheThreadsCpuClock) {
  SolverSettings st;
  st.budget_clock = SolverSettings::BudgetClock::ThreadCpu;
  st.time_budget_s = 1e-12;
  Hierarchy h = boxProblem(40), h2 = h, h3 = h;
  Eigen::VectorXd x, y, z;
  const SolveInfo capped = solveCold(h, st, x);
  EXPECT_EQ(capped.status, SolveStatus::TimeLimit);
  EXPECT_EQ(capped.iterations, 1);
  st.time_budget_s = 60.0;
  const SolveInfo done = solveCold(h2, st, y);
  const SolveInfo ref = solveCold(h3, SolverSettings{}, z);
  EXPECT_EQ(done.status, SolveStatus::Solved);
  EXPECT_EQ(done.iterations, ref.iterations);
  EXPECT_EQ(y, z);
}

}  // namespace
}  // namespace stride::hqp::test
