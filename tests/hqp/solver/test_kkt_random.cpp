// Random hierarchies (with bounds, inequalities, conflicts, dependent rows): the KKT certificate of
// lexicographic optimality holds, and cold and warm solves reach the same level norms.
#include "solver_test_support.hpp"

namespace stride::hqp::test {
namespace {

struct Shape {
  int n, levels, rows;
  bool bounds;
  double eq, dep;
};

class HqpSolverRandom : public ::testing::TestWithParam<Shape> {};

TEST_P(HqpSolverRandom, KktCertificateAndWarmEqualsCold) {
  const Shape sh = GetParam();
  std::mt19937 rng(1234 + sh.n * 7 + sh.levels * 13 + sh.rows);
  int solved = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Hierarchy h = randomHierarchy(rng, sh.n, sh.levels, sh.rows, sh.bounds, sh.eq, sh.dep);
    Solver s;
    s.reserve(h);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
    const SolveInfo cold = s.solve(h, x, false);
    ASSERT_EQ(cold.status, SolveStatus::Solved) << "trial " << trial;
    ++solved;
    SCOPED_TRACE("trial " + std::to_string(trial));
    expectKkt(h, s, x, 1e-8);
    std::vector<double> norms;
    for (int q = 0; q < h.levelCount(); ++q) {
      norms.push_back(s.violationNormSq(q));
      EXPECT_NEAR(norms.back(), levelNormSq(h, x, q), 1e-10);
    }
    // Warm from a perturbed point and a scrambled active set: same level norms.
    std::uniform_int_distribution<int> pick(0, 2);
    for (GeneralLevel& lev : h.levels)
      for (int i = 0; i < lev.rows; ++i)
        if (lev.lb[i] != lev.ub[i]) lev.status[i] = static_cast<RowStatus>(pick(rng));
    Eigen::VectorXd xw = x + 0.3 * Eigen::VectorXd::Random(h.n);
    const SolveInfo warm = s.solve(h, xw, true);
    ASSERT_EQ(warm.status, SolveStatus::Solved);
    expectKkt(h, s, xw, 1e-8);
    for (int q = 0; q < h.levelCount(); ++q)
      EXPECT_NEAR(s.violationNormSq(q), norms[q], 1e-8 * std::max(1.0, norms[q])) << "level " << q;
    // Warm from its own solution and active set: one factorisation, no change.
    const SolveInfo again = s.solve(h, xw, true);
    ASSERT_EQ(again.status, SolveStatus::Solved);
    EXPECT_EQ(again.iterations, 0);
    EXPECT_EQ(again.factorizations, 1);
  }
  EXPECT_EQ(solved, 40);
}

INSTANTIATE_TEST_SUITE_P(Shapes, HqpSolverRandom,
                         ::testing::Values(Shape{3, 2, 2, false, 0.3, 0.0}, Shape{4, 3, 3, true, 0.3, 0.2},
                                           Shape{6, 4, 3, true, 0.2, 0.3}, Shape{8, 3, 6, true, 0.4, 0.2},
                                           Shape{10, 5, 4, true, 0.3, 0.3}, Shape{12, 2, 10, false, 0.1, 0.1},
                                           Shape{20, 4, 8, true, 0.5, 0.2}));

}  // namespace
}  // namespace stride::hqp::test
