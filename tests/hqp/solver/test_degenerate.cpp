// Degenerate working sets: rows of very different scales on one level, many tight rows at one vertex
// (duplicated, scaled, combined, a simple bound and a general row on the same variable), weak and strong
// activity, every warm guess; the cycles of the walking controller on which the loop cycled or stopped
// short; the reason reported at the iteration cap.
#include "solver_test_support.hpp"

#include <stride/hqp/lexls_io.hpp>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

namespace stride::hqp::test {
namespace {

constexpr double kInf = 1e20;

/// Rows of norm 1e3 and 1e-3 on one (non-last) level: the small row is not dependent on the large one.
/// A rank threshold relative to the level's largest column (1e6) declared it dependent, and the level
/// below set x₂ = 5 instead of 1 (level 1 violated by 1.6e-5).
TEST(HqpSolverDegenerate, RowsOfDifferentScalesKeepTheirRank) {
  Hierarchy h;
  h.n = 2;
  Eigen::MatrixXd A(2, 2);
  A << 1e3, 0.0, 0.0, 1e-3;
  Eigen::VectorXd b(2);
  b << 0.0, 1e-3;
  h.levels.push_back(makeEq(A, b));
  h.levels.push_back(makeEq(Eigen::MatrixXd::Identity(2, 2), Eigen::Vector2d(5.0, 5.0)));
  Solver s;
  s.reserve(h);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
  ASSERT_EQ(s.solve(h, x, false).status, SolveStatus::Solved);
  EXPECT_LT(s.violationNormSq(0), 1e-24);
  EXPECT_NEAR(x[0], 0.0, 1e-12);
  EXPECT_NEAR(x[1], 1.0, 1e-9);
  EXPECT_NEAR(s.violationNormSq(1), 25.0 + 16.0, 1e-8);
}

/// Six rows tight at the origin of R² (x₁ ≤ 0 three times at scales 1, 100 and 2, x₁ + x₂ ≤ 0 twice at
/// scales 1 and 0.01, x₂ ≤ 0), optionally with the simple bound x₁ ≤ 0 as well, below them x = target.
Hierarchy vertexProblem(const Eigen::Vector2d& target, bool with_bound) {
  Hierarchy h;
  h.n = 2;
  if (with_bound) {
    h.has_bounds = true;
    h.bounds.reserve(1);
    h.bounds.count = 1;
    h.bounds.index[0] = 0;
    h.bounds.lb[0] = -kInf;
    h.bounds.ub[0] = 0.0;
  }
  Eigen::MatrixXd A(6, 2);
  A << 1, 0, 100, 0, 2, 0, 1, 1, 0.01, 0.01, 0, 1;
  h.levels.push_back(makeLevel(A, Eigen::VectorXd::Constant(6, -kInf), Eigen::VectorXd::Zero(6)));
  h.levels.push_back(makeEq(Eigen::MatrixXd::Identity(2, 2), target));
  return h;
}

struct VertexCase {
  Eigen::Vector2d target, optimum;
  double value;  // ‖x − target‖² at the optimum
};

/// Strong activity (pulled out of the cone), weak activity (pulled to the vertex itself, every multiplier
/// zero), and a mix: cold, and warm from each of the 2⁶ guesses on the six rows.
TEST(HqpSolverDegenerate, TightRowsAtAVertexFromEveryGuess) {
  const VertexCase cases[] = {
      {{1.0, 1.0}, {0.0, 0.0}, 2.0},    // every row strongly active or weakly at once
      {{1.0, -1.0}, {0.0, -1.0}, 1.0},  // the x₁ rows strong, the others inactive
      {{-1.0, 1.0}, {-1.0, 0.0}, 1.0},  // x₂ ≤ 0 strong, x₁ + x₂ = −1 inactive
      {{0.0, 0.0}, {0.0, 0.0}, 0.0},    // all weakly active: zero multipliers
  };
  for (const bool with_bound : {false, true}) {
    for (const VertexCase& c : cases) {
      for (int guess = -1; guess < 64; ++guess) {
        Hierarchy h = vertexProblem(c.target, with_bound);
        for (int i = 0; guess >= 0 && i < 6; ++i)
          h.levels[0].status[i] = (guess >> i) & 1 ? RowStatus::Upper : RowStatus::Inactive;
        Solver s;
        s.reserve(h);
        Eigen::VectorXd x = guess >= 0 ? Eigen::VectorXd(c.target) : Eigen::VectorXd::Zero(2);
        const SolveInfo info = s.solve(h, x, guess >= 0);
        const std::string where = "target (" + std::to_string(c.target[0]) + ", " + std::to_string(c.target[1]) +
                                  "), bound " + std::to_string(with_bound) + ", guess " + std::to_string(guess);
        ASSERT_EQ(info.status, SolveStatus::Solved) << where << ": " << s.lastMessage();
        EXPECT_EQ(info.held_wrong_sign, 0) << where;
        EXPECT_LE(info.iterations, 20) << where;
        EXPECT_LT((x - c.optimum).norm(), 1e-10) << where;
        const int hb = with_bound ? 1 : 0;
        EXPECT_LT(s.violationNormSq(hb), 1e-24) << where;
        EXPECT_NEAR(s.violationNormSq(hb + 1), c.value, 1e-10) << where;
        expectKkt(h, s, x, 1e-9);
      }
    }
  }
}

TEST(HqpSolverDegenerate, IterationCapSaysWhichRowTheLoopDropped) {
  // Pulled out of the cone from a guess with every row inactive: at least a few changes are needed.
  Hierarchy h = vertexProblem({1.0, 1.0}, false);
  SolverSettings st;
  st.max_iterations = 1;
  Solver s(st);
  s.reserve(h);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
  const SolveInfo info = s.solve(h, x, false);
  ASSERT_EQ(info.status, SolveStatus::IterationLimit);
  const std::string why = s.lastMessage();
  EXPECT_NE(why.find("iteration cap reached"), std::string::npos) << why;
  EXPECT_TRUE(info.message.empty());  // the reason is read without allocation, through lastMessage()
  // A solve that ends Solved leaves no message.
  s.settings().max_iterations = 200;
  ASSERT_EQ(s.solve(h, x, true).status, SolveStatus::Solved);
  EXPECT_STREQ(s.lastMessage(), "");
}

/// Cycles of the walking controller (tests/hqp/oracle/regressions/README.md says where each comes from:
/// the ones on which the loop cycled or stopped short, and the hardest of the shipped scenarios' dumps);
/// the cascade oracle checks their optimum in hqp_oracle_regressions, here: the status, that no row was
/// held with a wrong sign, the iteration counts, the satisfiable levels satisfied, and a KKT certificate.
struct WalkingDump {
  const char* file;
  int satisfiable_levels;  // levels 0 .. satisfiable_levels - 1 are feasible
  int cold_iterations;     // bound on the cold solve (measured: see the README)
  int warm_iterations;     // bound on the warm solve from the dumped guess
};

void PrintTo(const WalkingDump& d, std::ostream* os) { *os << d.file; }

class HqpSolverDegenerateDump : public ::testing::TestWithParam<WalkingDump> {};

void expectSolvedToTheOptimum(const char* file, bool warm, int max_iterations, int satisfiable) {
  LexlsExtras extras;
  Hierarchy h = readLexls(std::string(STRIDE_HQP_REGRESSIONS) + "/" + file, &extras);
  SolverSettings st;
  st.max_iterations = 1000;
  Solver s(st);
  s.reserve(h);
  Eigen::VectorXd x = warm && extras.sol_guess ? *extras.sol_guess : Eigen::VectorXd::Zero(h.n);
  const SolveInfo info = s.solve(h, x, warm);
  ASSERT_EQ(info.status, SolveStatus::Solved) << file << (warm ? " warm: " : " cold: ") << s.lastMessage();
  EXPECT_EQ(info.held_wrong_sign, 0) << file;
  EXPECT_LE(info.iterations, max_iterations) << file << (warm ? " warm" : " cold");
  for (int q = 0; q < satisfiable; ++q) EXPECT_LT(s.violationNormSq(q), 1e-20) << file << " level " << q;
  expectKkt(h, s, x, 1e-7);
}

TEST_P(HqpSolverDegenerateDump, ColdSolvesToTheOptimum) {
  expectSolvedToTheOptimum(GetParam().file, false, GetParam().cold_iterations, GetParam().satisfiable_levels);
}

TEST_P(HqpSolverDegenerateDump, WarmSolvesToTheOptimum) {
  expectSolvedToTheOptimum(GetParam().file, true, GetParam().warm_iterations, GetParam().satisfiable_levels);
}

// Bounds: twice the measured counts (README), far below the 1000 cap.
INSTANTIATE_TEST_SUITE_P(WalkingController, HqpSolverDegenerateDump,
                         ::testing::Values(WalkingDump{"walking3_reach_push_t1.805.dat", 2, 20, 10},
                                           WalkingDump{"walking3_reach_push_t7.400.dat", 2, 20, 10},
                                           WalkingDump{"walking5_reach_push_t5.505.dat", 5, 260, 10},
                                           WalkingDump{"walking5_reach_push_t6.780.dat", 5, 100, 70},
                                           WalkingDump{"walking5_reach_push_t2.505.dat", 5, 260, 290},
                                           WalkingDump{"walking5_reach_push_ode_t7.900.dat", 5, 450, 30},
                                           WalkingDump{"walking3_reach_push_pulse_t2.840.dat", 2, 290, 10},
                                           WalkingDump{"walking3_walk_in_place_ode_t0.035.dat", 2, 10, 10},
                                           WalkingDump{"walking5_walk_in_place_t0.035.dat", 5, 10, 10}));

/// A walking cycle of tests/hqp/solver/data solved with the given rank threshold, warm from the dump's
/// guesses or cold.
struct DumpSolve {
  Hierarchy h;
  Solver s;
  Eigen::VectorXd x;
  SolveInfo info;
  DumpSolve(const std::string& file, double rank_tolerance, bool warm) {
    LexlsExtras extras;
    h = readLexls(std::string(STRIDE_HQP_TEST_DATA) + "/" + file, &extras);
    SolverSettings st;
    st.rank_tolerance = rank_tolerance;
    s = Solver(st);
    s.reserve(h);
    x = warm ? *extras.sol_guess : Eigen::VectorXd::Zero(h.n);
    info = s.solve(h, x, warm);
  }
};

/// The one cycle of the shipped scenarios' dumps (reach_around_obstacle on ODE, 5-level file, cycle 666)
/// that the rank threshold of 1e-12 (the default before 1e-14) does not settle: cold and warm end at the same point, but 3.2e-6 above
/// level 4's optimum (of 6, bounds first), which the threshold at a remaining norm of 1e-8 (rank_tolerance
/// 1e-16) instead of 1e-6 reaches from both starts — a rank decision on a column whose remaining norm lies
/// between the two. The first-order test of that level gives a residual of 8e-7 of its gradient at the
/// 1e-12 threshold's point (under its 1e-6 stationarity bound), 1e-12 at the other. The cascade oracle
/// is not certified on this level (19817.987, between the two).
double lastButOneLevel(double rank_tolerance, bool warm, SolveInfo& info) {
  DumpSolve d("walking5_reach_around_obstacle_ode_t3.330.dat", rank_tolerance, warm);
  info = d.info;
  for (int q = 0; q < 4; ++q) EXPECT_LT(d.s.violationNormSq(q), 1e-20) << "level " << q;
  expectKkt(d.h, d.s, d.x, 1e-7);
  return d.s.violationNormSq(4);
}

TEST(HqpSolverDegenerate, ARankDecisionWithinTheToleranceCostsLevel4ThreeMillionths) {
  SolveInfo cold, warm;
  const double fc = lastButOneLevel(1e-12, false, cold), fw = lastButOneLevel(1e-12, true, warm);
  const double fc16 = lastButOneLevel(1e-16, false, cold), fw16 = lastButOneLevel(1e-16, true, warm);
  for (const SolveInfo* i : {&cold, &warm}) {
    EXPECT_EQ(i->status, SolveStatus::Solved);
    EXPECT_EQ(i->held_wrong_sign, 0);
  }
  EXPECT_NEAR(fc, fw, 1e-12 * fw);
  EXPECT_NEAR(fc16, fw16, 1e-12 * fw16);
  EXPECT_LT(fw16, fw);
  EXPECT_NEAR(fw16, fw, 5e-6 * fw);      // measured: 3.2e-6
  EXPECT_GT(fw - fw16, 1e-6 * fw);       // the gap this test documents (remove when it is gone)
}

/// Standing on demand, pushed 16 N·s forward (walk_in_place.xml, hrp2_walking_on_demand.xml, ideal engine):
/// the first cycle after the push (601, t = 3.005 s), where the plan turns from standing to stepping. Its
/// first level (whole body: rows of norm 7e2 beside rows of 6e-3) has directions whose remaining norm lies
/// between 1e-7 and 1e-6: at rank_tolerance 1e-12 (a remaining norm of 1e-6) the QR declared them
/// dependent and the solve ended 0.17 % above the level's optimum (cascade oracle, KKT-certified on this
/// level: 0.003573887901180472), warm in 171 changes; at the default 1e-14 warm and cold agree with it
/// (measured −1.5e-6 and +1.7e-5 of it: the level is this flat around its optimum; the first-order test
/// of tests/hqp/oracle/first_order.py passes at both points and fails at the 1e-12 ones), warm in 121.
double wholeBodyLevel(double rank_tolerance, bool warm, SolveInfo& info) {
  DumpSolve d("walking_on_demand_push_t3.005.dat", rank_tolerance, warm);
  info = d.info;
  EXPECT_EQ(info.status, SolveStatus::Solved);
  EXPECT_LT(d.s.violationNormSq(0), 1e-20);  // the simple bounds
  return d.s.violationNormSq(1);
}

TEST(HqpSolverDegenerate, TheDefaultRankThresholdFindsTheWholeBodyOptimumAfterAPush) {
  constexpr double kCascade = 0.003573887901180472;
  SolveInfo cold, warm, cold12, warm12;
  EXPECT_NEAR(wholeBodyLevel(SolverSettings{}.rank_tolerance, true, warm), kCascade, 3e-5 * kCascade);
  EXPECT_NEAR(wholeBodyLevel(SolverSettings{}.rank_tolerance, false, cold), kCascade, 3e-5 * kCascade);
  EXPECT_GT(wholeBodyLevel(1e-12, true, warm12), 1.0015 * kCascade);  // measured 1.0017
  EXPECT_GT(wholeBodyLevel(1e-12, false, cold12), 1.0015 * kCascade);
  EXPECT_LT(warm.iterations, warm12.iterations);  // measured 121 against 171
  // Left: the warm solve ends with rows held on a wrong sign and level 4 at 7772.8 where cold reaches
  // 7485.7 (cascade 7485.3, not certified there). Level 4's first-order test stops short: its NNLS has
  // multipliers of 2.6e6 beside a residual of 5.6, whose roundoff crosses a passive generator. Formed from
  // the NNLS's QR instead, the residual gives a descent, but the point it reaches has level 1 worse by 1e-5
  // of it — within how flat that level is, beyond the progress test's roundoff — and is undone
  // (docs/hqp-solver.md, "Rank decisions"). The gap this documents (remove when it is gone):
  EXPECT_GT(warm.held_wrong_sign, 0);
}

/// ‖v_k‖² of every hierarchy level (bounds first) at x: Σ (w_i (a_i x − clamp(a_i x, lb_i, ub_i)))².
std::vector<double> levelNormsAt(const Hierarchy& h, const Eigen::VectorXd& x) {
  std::vector<double> f;
  if (h.has_bounds) {
    double sum = 0.0;
    for (int i = 0; i < h.bounds.count; ++i) {
      const double xj = x[h.bounds.index[i]];
      sum += std::pow(xj - std::clamp(xj, h.bounds.lb[i], h.bounds.ub[i]), 2);
    }
    f.push_back(sum);
  }
  for (const GeneralLevel& lev : h.levels) {
    const Eigen::VectorXd s = lev.A.topLeftCorner(lev.rows, h.n) * x;
    double sum = 0.0;
    for (int i = 0; i < lev.rows; ++i) sum += std::pow(lev.weight[i] * (s[i] - std::clamp(s[i], lev.lb[i], lev.ub[i])), 2);
    f.push_back(sum);
  }
  return f;
}

/// A vertex-family hierarchy (seed 7001, file 119) whose solve once ended with four rows held on a wrong
/// sign, level 4 at 0.3258 instead of the cascade's 0.3010: the first-order test of that level's problem
/// finds the descent the held rows hid. `#Solution` is the cascade oracle's point (KKT-certified).
TEST(HqpSolverDegenerate, TheFirstOrderTestDescendsWhereHeldRowsHidABetterOptimum) {
  LexlsExtras extras;
  Hierarchy h = readLexls(std::string(STRIDE_HQP_TEST_DATA) + "/vertex_seed7001_0119_with_solution.dat", &extras);
  ASSERT_TRUE(extras.solution.has_value());
  Solver s;
  s.reserve(h);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
  const SolveInfo info = s.solve(h, x, false);
  EXPECT_EQ(info.status, SolveStatus::Solved);
  EXPECT_GE(info.descents, 1);
  EXPECT_EQ(info.held_wrong_sign, 0);
  expectKkt(h, s, x, 1e-7);
  const std::vector<double> mine = levelNormsAt(h, x), oracle = levelNormsAt(h, *extras.solution);
  for (std::size_t k = 0; k < mine.size(); ++k)  // lexicographically equal, as the oracle driver compares
    EXPECT_NEAR(mine[k], oracle[k], 1e-8 * (1.0 + oracle[k])) << "level " << k;
}

/// Cold and warm from the file's guesses (the generator's), both to the cascade's optimum or below it
/// (lexicographically, to 1e-8 of each level: a KKT certificate holds to cvxopt's accuracy), with the
/// KKT conditions of the solver's own point.
void expectAtTheCascadesOptimum(const std::string& file, bool warm, SolveInfo& info) {
  LexlsExtras extras;
  Hierarchy h = readLexls(std::string(STRIDE_HQP_TEST_DATA) + "/" + file, &extras);
  ASSERT_TRUE(extras.solution.has_value());
  Solver s;
  s.reserve(h);
  Eigen::VectorXd x = warm && extras.sol_guess ? *extras.sol_guess : Eigen::VectorXd::Zero(h.n);
  info = s.solve(h, x, warm);
  EXPECT_EQ(info.status, SolveStatus::Solved);
  EXPECT_EQ(info.held_wrong_sign, 0);
  expectKkt(h, s, x, 1e-7);
  const std::vector<double> mine = levelNormsAt(h, x), oracle = levelNormsAt(h, *extras.solution);
  for (std::size_t k = 0; k < mine.size(); ++k) {
    const double tol = 1e-8 * (1.0 + oracle[k]);
    EXPECT_LE(mine[k], oracle[k] + tol) << file << " level " << k;
    if (mine[k] < oracle[k] - tol) break;  // lower here: the levels below are not compared
  }
}

/// Vertex-family file 74 at seed 9001 once ended Solved with no held row, level 4 549 692 instead of
/// 403 888: five held bounds kept on correct-sign multipliers of 1e-7 next to 4e4 were decided for every
/// problem below, where their signs were wrong by up to 3.6e4. Decided weakly, their wrong sign below runs
/// the first-order test, which descends.
TEST(HqpSolverDegenerate, ARowHeldOnARoundoffMultiplierIsReadByTheProblemsBelow) {
  for (bool warm : {false, true}) {
    SolveInfo info;
    expectAtTheCascadesOptimum("vertex_seed9001_0074_with_solution.dat", warm, info);
    EXPECT_GE(info.descents, 1) << (warm ? "warm" : "cold");
  }
}

/// Vertex-family file 208 at seed 7001 once ended with two rows held on a wrong sign, level 6 at 4.12
/// instead of 3.71: level 5's objective (0.0741, at its optimum) moved by up to 3e-12 between working sets,
/// above a roundoff bound of 1e-12 of the level, so every later full step read as worse and the holds
/// piled up. With 1e-10 of the level, no hold is needed.
TEST(HqpSolverDegenerate, RoundoffOfALevelAtItsOptimumIsNoLossOfProgress) {
  for (bool warm : {false, true}) {
    SolveInfo info;
    expectAtTheCascadesOptimum("vertex_seed7001_0208_with_solution.dat", warm, info);
    EXPECT_EQ(info.descents, 0) << (warm ? "warm" : "cold");
  }
}

}  // namespace
}  // namespace stride::hqp::test
