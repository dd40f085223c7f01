// The LexLS snapshot test_01.dat (HRP-2 walking MPC, 88 variables, 5 levels): cold, warm from the file's
// guesses and warm from the solution reach the level norms of the file's #Solution.
#include "solver_test_support.hpp"

#include <stride/hqp/lexls_io.hpp>

#include <fstream>

namespace stride::hqp::test {
namespace {

class HqpSolverTest01 : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string path = test01Path();
    if (!std::ifstream(path).good())
      GTEST_SKIP() << "LexLS data file not found: " << path << " (set STRIDE_LEXLS_DATA to its folder)";
    h = readLexls(path, &extras);
    ASSERT_TRUE(extras.solution.has_value());
    ASSERT_TRUE(extras.sol_guess.has_value());
    ASSERT_TRUE(extras.has_active_set);
    ASSERT_EQ(h.n, 88);
    ASSERT_EQ(h.levelCount(), 5);
    for (int q = 0; q < h.levelCount(); ++q) ref.push_back(levelNormSq(h, *extras.solution, q));
  }
  void expectReferenceNorms(const Solver& s, const Eigen::VectorXd& x) {
    for (int q = 0; q < h.levelCount(); ++q) {
      EXPECT_NEAR(s.violationNormSq(q), ref[q], 1e-6 * std::max(1.0, ref[q])) << "level " << q;
      EXPECT_NEAR(levelNormSq(h, x, q), ref[q], 1e-6 * std::max(1.0, ref[q])) << "level " << q;
    }
  }
  Hierarchy h;
  LexlsExtras extras;
  std::vector<double> ref;
};

TEST_F(HqpSolverTest01, ReferenceNormsAreThoseOfAWalkingProblem) {
  // Levels 0-3 are satisfiable (hard constraints, orientation, capturability); the objectives conflict.
  EXPECT_LT(ref[0] + ref[1] + ref[2] + ref[3], 1e-12);
  EXPECT_GT(ref[4], 1.0);
}

TEST_F(HqpSolverTest01, Cold) {
  Solver s;
  s.reserve(h);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
  const SolveInfo info = s.solve(h, x, false);
  ASSERT_EQ(info.status, SolveStatus::Solved);
  expectReferenceNorms(s, x);
  EXPECT_LT((x - *extras.solution).norm(), 1e-6);
  expectKkt(h, s, x, 1e-7);
}

TEST_F(HqpSolverTest01, WarmFromTheFileGuesses) {
  Solver s;
  s.reserve(h);
  Eigen::VectorXd x = *extras.sol_guess;
  const SolveInfo info = s.solve(h, x, true);
  ASSERT_EQ(info.status, SolveStatus::Solved);
  expectReferenceNorms(s, x);
  expectKkt(h, s, x, 1e-7);
  // The file's active-set guess is the optimal one.
  EXPECT_EQ(info.iterations, 0);
  EXPECT_EQ(info.factorizations, 1);
}

TEST_F(HqpSolverTest01, WarmFromItsOwnSolution) {
  Solver s;
  s.reserve(h);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
  ASSERT_EQ(s.solve(h, x, false).status, SolveStatus::Solved);
  const SolveInfo info = s.solve(h, x, true);
  ASSERT_EQ(info.status, SolveStatus::Solved);
  EXPECT_EQ(info.iterations, 0);
  EXPECT_EQ(info.factorizations, 1);
  expectReferenceNorms(s, x);
}

}  // namespace
}  // namespace stride::hqp::test
