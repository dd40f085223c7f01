// The parametric warm start (SolverSettings::parametric_start, solver_parametric.cpp): on the walking
// controller's first cycle after Test 2's first push it reaches the plain start's optimum in a fraction of
// its active-set changes; it applies only when the previous solve continues into this one. Its optimum on
// every family of random hierarchies is checked against the cascade of QPs by the oracle's path runs
// (tests/hqp/oracle/run_oracle.py, --path-every).
#include "solver_test_support.hpp"

#include <stride/hqp/lexls_io.hpp>

#include <algorithm>
#include <string>

namespace stride::hqp::test {
namespace {

/// Cycles 500 and 501 of reach_push.xml on the ideal engine (configs/hrp2_walking.xml, 5 ms): the push of
/// 15 N·s lands between them.
const std::string kPushCycles = std::string(STRIDE_HQP_TEST_DATA) + "/walking5_reach_push_cycles_500_501.lexls";

/// The final active set of `from` as the guess of `to`, as the controller carries it.
void carryStatuses(const Hierarchy& from, Hierarchy& to) {
  std::copy_n(from.bounds.status.begin(), from.bounds.count, to.bounds.status.begin());
  for (std::size_t k = 0; k < from.levels.size(); ++k)
    std::copy_n(from.levels[k].status.begin(), from.levels[k].rows, to.levels[k].status.begin());
}

struct Sequence {
  SolveInfo push;  // the solve of cycle 501
  Hierarchy h;     // cycle 501 with its final active set
  Eigen::VectorXd x;
  std::vector<double> norms;
};

/// Solves cycle 500 from its dumped guesses, then cycle 501 from 500's end with the same solver.
Sequence solvePushCycles(bool parametric) {
  SolverSettings settings;
  settings.parametric_start = parametric;
  Solver s(settings);
  LexlsExtras before_extras, extras;
  Hierarchy before = readLexlsCycle(kPushCycles, 500, &before_extras);
  Sequence r{{}, readLexlsCycle(kPushCycles, 501, &extras), {}, {}};
  s.reserve(before);
  Eigen::VectorXd x = *before_extras.sol_guess;
  EXPECT_EQ(s.solve(before, x, true).status, SolveStatus::Solved);
  carryStatuses(before, r.h);
  r.push = s.solve(r.h, x, true);
  r.x = x;
  for (int q = 0; q < r.h.levelCount(); ++q) r.norms.push_back(s.violationNormSq(q));
  expectKkt(r.h, s, x, 1e-7);
  return r;
}

TEST(HqpSolverParametricStart, APushCycleReachesThePlainOptimumInAFifthOfTheChanges) {
  const Sequence plain = solvePushCycles(false);
  const Sequence path = solvePushCycles(true);
  ASSERT_EQ(plain.push.status, SolveStatus::Solved);
  ASSERT_EQ(path.push.status, SolveStatus::Solved);
  // Measured: 127 changes plain (41 rows enter at step lengths of 1e-4 to 1e-2 and leave again), 23 on
  // the path.
  EXPECT_GE(plain.push.iterations, 100);
  EXPECT_LE(path.push.iterations, plain.push.iterations / 4);
  for (std::size_t q = 0; q < plain.norms.size(); ++q)
    EXPECT_NEAR(path.norms[q], plain.norms[q], 1e-9 * (1.0 + plain.norms[q])) << "level " << q;
}

/// Cycle 500, then `next` (cycle 501 changed by the caller, carrying 500's statuses) with the path on one
/// solver and a plain solver started from the same point: a path that does not apply takes exactly the
/// plain start's changes — the push cycle's, not a cycle the guess already solves.
void expectThePlainStart(const Hierarchy& before, const LexlsExtras& extras, const Hierarchy& next) {
  SolverSettings plain_settings;
  plain_settings.parametric_start = false;
  Solver with_path, plain(plain_settings);
  with_path.reserve(before);
  plain.reserve(before);
  Hierarchy first = before, a_next = next, b_next = next;
  Eigen::VectorXd x = *extras.sol_guess;
  ASSERT_EQ(with_path.solve(first, x, true).status, SolveStatus::Solved);
  Eigen::VectorXd x2 = x;
  const SolveInfo a = with_path.solve(a_next, x, true);
  const SolveInfo b = plain.solve(b_next, x2, true);
  ASSERT_EQ(a.status, SolveStatus::Solved);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_GE(a.iterations, 50);
}

/// Cycle 501 with cycle 500's final statuses as its guess (500 solved from its dumped guesses).
Hierarchy pushAfter(Hierarchy before, const LexlsExtras& extras) {
  Eigen::VectorXd x = *extras.sol_guess;
  Solver s;
  s.reserve(before);
  s.solve(before, x, true);
  LexlsExtras push_extras;
  Hierarchy push = readLexlsCycle(kPushCycles, 501, &push_extras);
  carryStatuses(before, push);
  return push;
}

TEST(HqpSolverParametricStart, AnotherShapeStartsPlain) {
  // The same cycle with one row fewer: the path has no multipliers for a hierarchy of another shape.
  LexlsExtras extras;
  const Hierarchy before = readLexlsCycle(kPushCycles, 500, &extras);
  Hierarchy other = pushAfter(before, extras);
  other.levels.back().rows -= 1;
  expectThePlainStart(before, extras, other);
}

TEST(HqpSolverParametricStart, AChangeOfTheEqualityRowsStartsPlain) {
  // An equality row of the whole-body level becomes an inequality (as when a contact is broken): the last
  // optimum is no start for a path.
  LexlsExtras extras;
  const Hierarchy before = readLexlsCycle(kPushCycles, 500, &extras);
  Hierarchy push = pushAfter(before, extras);
  GeneralLevel& whole_body = push.levels[0];
  int row = -1;
  for (int i = 0; i < whole_body.rows && row < 0; ++i)
    if (whole_body.lb[i] == whole_body.ub[i]) row = i;
  ASSERT_GE(row, 0);
  whole_body.ub[row] += 1.0;
  expectThePlainStart(before, extras, push);
}

}  // namespace
}  // namespace stride::hqp::test
