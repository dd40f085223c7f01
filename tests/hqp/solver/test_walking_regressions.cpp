// Hierarchies of the walking controller (configs/hrp2_walking.xml, hand target out of reach) on which the
// active set cycled at the iteration cap: a bound with a multiplier of noise size (1.6e-10 > the 1e-10
// tolerance, in a level satisfied to 1e-26) was dropped and re-added at a zero step, forever. With the
// anti-cycling rule (solver_cycling.cpp; the problem of a satisfied level is not even sign-tested now)
// they solve in a few active-set changes, to a KKT point, with the level norms the capped runs stalled at.
// The degenerate cycles of both walking hierarchies: test_degenerate.cpp.
#include "solver_test_support.hpp"

#include <stride/hqp/lexls_io.hpp>

#include <string>

namespace stride::hqp::test {
namespace {

class HqpSolverWalkingRegression : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override { h = readLexls(std::string(STRIDE_HQP_REGRESSIONS) + "/" + GetParam(), &extras); }
  Hierarchy h;
  LexlsExtras extras;
};

void expectWalkingSolution(const Hierarchy& h, const Solver& s, const Eigen::VectorXd& x) {
  // Levels 0-3 (hard constraints, contacts, orientation, capturability) are satisfiable.
  for (int q = 0; q < 4; ++q) EXPECT_LT(s.violationNormSq(q), 1e-20) << "level " << q;
  // Level 4 (objectives): 9.2092203604819 at t = 1.635 s, measured with the cascade oracle alike
  // (hqp_oracle_regressions); here only that it is the norm of x.
  EXPECT_NEAR(s.violationNormSq(4), levelNormSq(h, x, 4), 1e-9 * std::max(1.0, s.violationNormSq(4)));
  expectKkt(h, s, x, 1e-7);
}

TEST_P(HqpSolverWalkingRegression, ColdSolvesWithoutCycling) {
  Solver s;
  s.reserve(h);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
  const SolveInfo info = s.solve(h, x, false);
  ASSERT_EQ(info.status, SolveStatus::Solved) << info.iterations << " iterations";
  EXPECT_LE(info.iterations, 20);  // measured: 8 (200 = the cap before the fix)
  expectWalkingSolution(h, s, x);
}

TEST_P(HqpSolverWalkingRegression, WarmFromTheControllerGuessSolvesWithoutCycling) {
  ASSERT_TRUE(extras.sol_guess.has_value());
  Solver s;
  s.reserve(h);
  Eigen::VectorXd x = *extras.sol_guess;
  const SolveInfo info = s.solve(h, x, true);
  ASSERT_EQ(info.status, SolveStatus::Solved) << info.iterations << " iterations";
  EXPECT_LE(info.iterations, 20);  // measured: 2
  expectWalkingSolution(h, s, x);
}

INSTANTIATE_TEST_SUITE_P(HandTarget, HqpSolverWalkingRegression,
                         ::testing::Values("walking_hand_t1.635.dat", "walking_hand_t3.235.dat",
                                           "walking_hand_t3.245.dat"));

}  // namespace
}  // namespace stride::hqp::test
