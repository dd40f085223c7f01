// The last level by blocks (SolverSettings::last_level_blocks, framework/hqp/src/solver_blocks.cpp)
// against the dense pivoted Cholesky of the substituted normal equations (last_level_blocks = false),
// which is the independently tested path (cascade oracle, KKT, test_01): same level norms, same x, same
// lexicographic multipliers, on hierarchies with the coupling of the paper's controller (test_01), where
// the blocks are used (also with variables that the last level leaves undetermined), and on the cases
// where they must not be (a singular block, dense random hierarchies).
#include "solver_test_support.hpp"

#include <stride/hqp/lexls_io.hpp>

#include <fstream>

namespace stride::hqp::test {
namespace {

/// The coupling of the paper's controller (test_01) in miniature: whole-body variables W (nw), two preview
/// chains X and Y (nx each), hubs hx, hy (last two variables). The first level ties each hub to W with a
/// large coefficient (the CoM dynamics: the hubs become its pivots), the second ties each chain to its hub
/// (capturability); the last level has chain rows over the hub and the chain's first inputs (CoP = sums of
/// jerks), a few whole-body tasks, and regularisation rows on every W, X, Y variable. With orphan > 0, one W
/// variable appears only in the hubs' rows of the first level, with coefficients orphan · [1, 2): no
/// last-level row touches it, so its block is singular. At orphan = 0.1 the substituted normal equations
/// are positive definite (the hubs determine it); at orphan = 1e-9 its diagonal there is ~1e-18, below
/// the rank tolerance: the last level leaves it undetermined (a contact force of test_01 whose hub entries
/// of Ŝ are roundoff).
Hierarchy hubHierarchy(std::mt19937& rng, int nw, int nx, double orphan = 0.0) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::uniform_real_distribution<double> P(0.0, 1.0);
  const int xw = orphan > 0.0 ? nw + 1 : nw;  // W plus the orphan
  const int x0 = xw, y0 = xw + nx, hx = xw + 2 * nx, hy = hx + 1, n = hy + 1;
  Hierarchy h;
  h.n = n;
  h.has_bounds = true;
  h.bounds.reserve(n);
  int c = 0;
  auto bound = [&](int j, double half) {
    const double a = 0.2 * U(rng);
    h.bounds.index[c] = j;
    h.bounds.lb[c] = a - half;
    h.bounds.ub[c] = a + half;
    ++c;
  };
  for (int j = 0; j < nw; j += 2) bound(j, 2.0 + P(rng));
  for (int j = x0; j < hx; ++j) bound(j, 3.0);
  h.bounds.count = c;

  const int m1 = nw / 2 + 4;
  Eigen::MatrixXd A1 = Eigen::MatrixXd::Zero(m1, n);
  Eigen::VectorXd lb1(m1), ub1(m1);
  for (int i = 0; i < nw / 2; ++i) {
    for (int j = 0; j < nw; ++j)
      if (P(rng) < 0.6) A1(i, j) = U(rng);
    A1(i, i) = 1.0 + P(rng);
    lb1[i] = ub1[i] = U(rng);
  }
  for (int a = 0; a < 2; ++a) {  // hub rows: 0.1 · W − 5 · hub = t
    const int i = nw / 2 + a;
    for (int j = 0; j < nw; ++j) A1(i, j) = 0.1 * U(rng);
    if (orphan > 0.0) A1(i, nw) = orphan * (1.0 + P(rng));
    A1(i, a == 0 ? hx : hy) = -5.0;
    lb1[i] = ub1[i] = U(rng);
  }
  for (int i = nw / 2 + 2; i < m1; ++i) {  // two inequalities on W
    for (int j = 0; j < nw; ++j)
      if (P(rng) < 0.4) A1(i, j) = U(rng);
    lb1[i] = -0.3 - P(rng);
    ub1[i] = 0.3 + P(rng);
  }
  h.levels.push_back(makeLevel(A1, lb1, ub1));

  Eigen::MatrixXd A2 = Eigen::MatrixXd::Zero(2, n);
  Eigen::VectorXd lb2(2), ub2(2);
  for (int a = 0; a < 2; ++a) {
    const int base = a == 0 ? x0 : y0;
    A2(a, a == 0 ? hx : hy) = 1.0;
    for (int j = 0; j < nx; ++j) A2(a, base + j) = 0.5 + 0.5 * P(rng);
  }
  lb2[0] = ub2[0] = 0.3 * U(rng);
  lb2[1] = -0.2;
  ub2[1] = 0.2;
  h.levels.push_back(makeLevel(A2, lb2, ub2));

  const int tasks = 3, m3 = 2 * nx + tasks + nw + 2 * nx;
  Eigen::MatrixXd A3 = Eigen::MatrixXd::Zero(m3, n);
  Eigen::VectorXd b3(m3);
  int r = 0;
  for (int a = 0; a < 2; ++a) {
    const int base = a == 0 ? x0 : y0;
    for (int i = 0; i < nx; ++i, ++r) {
      A3(r, a == 0 ? hx : hy) = 1.0 + i;
      for (int j = 0; j <= i; ++j) A3(r, base + j) = 0.2 * (i - j + 1);
      b3[r] = 0.5 * U(rng);
    }
  }
  for (int i = 0; i < tasks; ++i, ++r) {
    for (int j = 0; j < nw; ++j)
      if (P(rng) < 0.5) A3(r, j) = U(rng);
    b3[r] = 2.0 * U(rng);
  }
  const int reg0 = r;
  for (int j = 0; j < nw; ++j, ++r) A3(r, j) = 1.0;
  for (int j = x0; j < hx; ++j, ++r) A3(r, j) = 1.0;
  for (int i = 0; i < m3; ++i)
    if (i >= reg0) b3[i] = 0.1 * U(rng);
  GeneralLevel last = makeEq(A3, b3);
  for (int i = reg0; i < m3; ++i) last.weight[i] = 0.1;
  h.levels.push_back(last);
  return h;
}

struct Outcome {
  SolveInfo info;
  Eigen::VectorXd x;
  std::vector<double> norms;
  std::vector<Eigen::MatrixXd> lex;
};

Outcome solveWith(Hierarchy h, bool blocks, const Eigen::VectorXd* warm_x, const Hierarchy* warm_statuses) {
  Solver s;
  s.settings().last_level_blocks = blocks;
  s.reserve(h);
  Outcome run;
  run.x = warm_x ? *warm_x : Eigen::VectorXd::Zero(h.n);
  if (warm_statuses) {
    h.bounds.status = warm_statuses->bounds.status;
    for (std::size_t k = 0; k < h.levels.size(); ++k) h.levels[k].status = warm_statuses->levels[k].status;
  }
  run.info = s.solve(h, run.x, warm_x != nullptr);
  EXPECT_EQ(run.info.status, SolveStatus::Solved);
  expectKkt(h, s, run.x, 1e-7);
  for (int q = 0; q < h.levelCount(); ++q) {
    run.norms.push_back(s.violationNormSq(q));
    run.lex.push_back(s.lexicographicMultipliers(q));
  }
  return run;
}

void expectSameSolution(const Outcome& a, const Outcome& b, const std::string& what) {
  ASSERT_EQ(a.norms.size(), b.norms.size());
  for (std::size_t q = 0; q < a.norms.size(); ++q)
    EXPECT_NEAR(a.norms[q], b.norms[q], 1e-9 * std::max(1.0, b.norms[q])) << what << ", level " << q;
  EXPECT_LT((a.x - b.x).lpNorm<Eigen::Infinity>(), 1e-8 * std::max(1.0, b.x.lpNorm<Eigen::Infinity>())) << what;
  for (std::size_t q = 0; q < a.lex.size(); ++q)
    EXPECT_LT((a.lex[q] - b.lex[q]).lpNorm<Eigen::Infinity>(), 1e-7 * std::max(1.0, b.lex[q].lpNorm<Eigen::Infinity>()))
        << what << ", multipliers of level " << q;
}

TEST(HqpLastLevelBlocks, SameSolutionAsTheDenseCholeskyOnHubCoupledHierarchies) {
  std::mt19937 rng(20141212);
  int used = 0, solves = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int nw = 16 + static_cast<int>(rng() % 10), nx = 10 + static_cast<int>(rng() % 6);
    const Hierarchy h = hubHierarchy(rng, nw, nx);
    const std::string what = "trial " + std::to_string(trial);
    const Outcome dense = solveWith(h, false, nullptr, nullptr);
    const Outcome blocks = solveWith(h, true, nullptr, nullptr);
    EXPECT_EQ(dense.info.block_solves, 0) << what;
    expectSameSolution(blocks, dense, what + " cold");
    // Warm from the final working set: one factorisation, by blocks.
    Hierarchy hw = h;
    Solver s;
    s.reserve(hw);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
    s.solve(hw, x, false);
    const Outcome warm = solveWith(h, true, &x, &hw);
    expectSameSolution(warm, dense, what + " warm");
    EXPECT_EQ(warm.info.iterations, 0) << what;
    used += warm.info.block_solves;
    ++solves;
  }
  // The blocks are what these hierarchies are for: every warm solve (one factorisation) uses them unless a
  // block of the final working set is singular.
  EXPECT_GE(used, solves * 9 / 10);
}

TEST(HqpLastLevelBlocks, SameSolutionWhenAVariableIsTiedOnlyThroughAHub) {
  // The orphan's block is singular whenever its hub is kept: those factorisations form the substituted
  // normal equations from the blocks (the hub correction) for the pivoted Cholesky.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    const Hierarchy h = hubHierarchy(rng, 10, 6, 0.1);
    const std::string what = "trial " + std::to_string(trial);
    expectSameSolution(solveWith(h, true, nullptr, nullptr), solveWith(h, false, nullptr, nullptr), what);
  }
}

TEST(HqpLastLevelBlocks, AVariableTiedThroughAHubByRoundoffIsLeftUndeterminedByBlocks) {
  std::mt19937 rng(13);
  int used = 0, trials = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Hierarchy h = hubHierarchy(rng, 10, 6, 1e-9);
    const int orphan = 10;
    const std::string what = "trial " + std::to_string(trial);
    Hierarchy hw = h;
    Solver s;
    s.reserve(hw);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
    ASSERT_EQ(s.solve(hw, x, false).status, SolveStatus::Solved) << what;
    x[orphan] = 0.3;  // undetermined: both paths keep the guess
    const Outcome blocks = solveWith(h, true, &x, &hw), dense = solveWith(h, false, &x, &hw);
    EXPECT_EQ(blocks.x[orphan], 0.3) << what;
    expectSameSolution(blocks, dense, what);
    used += blocks.info.block_solves > 0 ? 1 : 0;
    ++trials;
  }
  // Without the rule every one of these would take the dense path (the orphan's block is singular).
  EXPECT_GE(used, trials * 9 / 10);
}

/// Last level only (no pivots above, no hubs): two independent blocks of rows over variables [0, 6) and
/// [6, 12). Variable 11 is in no row (Unused) or a copy of variable 10 (Copy).
enum class Column11 { Own, Unused, Copy };
Hierarchy twoBlocks(std::mt19937& rng, Column11 c11) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const int n = 12, m = 16;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, n);
  Eigen::VectorXd b(m);
  for (int i = 0; i < m; ++i) {
    const int c0 = i < m / 2 ? 0 : 6;
    for (int j = c0; j < c0 + 6; ++j) A(i, j) = U(rng);
    if (c11 == Column11::Unused) A(i, 11) = 0.0;
    if (c11 == Column11::Copy) A(i, 11) = A(i, 10);
    b[i] = U(rng);
  }
  Hierarchy h;
  h.n = n;
  h.levels.push_back(makeEq(A, b));
  return h;
}

TEST(HqpLastLevelBlocks, IndependentBlocksAreSolvedByBlocksUnlessOneIsSingular) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    const Hierarchy regular = twoBlocks(rng, Column11::Own);
    const Outcome by_blocks = solveWith(regular, true, nullptr, nullptr);
    EXPECT_EQ(by_blocks.info.block_solves, 1);
    expectSameSolution(by_blocks, solveWith(regular, false, nullptr, nullptr), "regular");
    // Variable 11 in no row: undetermined; as on the dense path it keeps its value (the warm guess), the
    // others are solved by blocks.
    const Hierarchy unused = twoBlocks(rng, Column11::Unused);
    Eigen::VectorXd guess = Eigen::VectorXd::Zero(12);
    guess[11] = 0.7;
    const Outcome kept = solveWith(unused, true, &guess, &unused);
    EXPECT_EQ(kept.info.block_solves, 1);
    EXPECT_EQ(kept.x[11], 0.7);
    expectSameSolution(kept, solveWith(unused, false, &guess, &unused), "unused variable");
    // Variable 11 a copy of 10: the block is singular without a zero column; the rank-revealing dense
    // path decides which of the two keeps its value.
    const Hierarchy copy = twoBlocks(rng, Column11::Copy);
    const Outcome fallback = solveWith(copy, true, nullptr, nullptr);
    EXPECT_EQ(fallback.info.block_solves, 0);
    expectSameSolution(fallback, solveWith(copy, false, nullptr, nullptr), "copied column");
  }
}

TEST(HqpLastLevelBlocks, DenseRandomHierarchiesKeepTheDensePath) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Hierarchy h = randomHierarchy(rng, 30, 4, 12, true, 0.6, 0.1);
    const Outcome blocks = solveWith(h, true, nullptr, nullptr);
    EXPECT_EQ(blocks.info.block_solves, 0) << "trial " << trial << ": one block, nothing to save";
    expectSameSolution(blocks, solveWith(h, false, nullptr, nullptr), "trial " + std::to_string(trial));
  }
}

TEST(HqpLastLevelBlocks, Test01WarmIsSolvedByBlocks) {
  const std::string path = test01Path();
  if (!std::ifstream(path).good())
    GTEST_SKIP() << "LexLS data file not found: " << path << " (set STRIDE_LEXLS_DATA to its folder)";
  LexlsExtras extras;
  const Hierarchy h = readLexls(path, &extras);
  ASSERT_TRUE(extras.sol_guess.has_value());
  const Outcome dense = solveWith(h, false, &*extras.sol_guess, &h);
  const Outcome blocks = solveWith(h, true, &*extras.sol_guess, &h);
  EXPECT_EQ(blocks.info.factorizations, 1);
  EXPECT_EQ(blocks.info.block_solves, 1);
  expectSameSolution(blocks, dense, "test_01 warm");
  EXPECT_LT((blocks.x - *extras.solution).norm(), 1e-6);
  // Warm from its own cold solution: the final working set frees a contact force that no row of the last
  // level uses (its pivot-map entries are roundoff): undetermined, it keeps its value on both paths.
  Hierarchy hs = h;
  Solver s;
  s.reserve(hs);
  Eigen::VectorXd xs = Eigen::VectorXd::Zero(h.n);
  ASSERT_EQ(s.solve(hs, xs, false).status, SolveStatus::Solved);
  const Outcome from_solution = solveWith(h, true, &xs, &hs);
  EXPECT_EQ(from_solution.info.factorizations, 1);
  EXPECT_EQ(from_solution.info.block_solves, 1);
  expectSameSolution(from_solution, solveWith(h, false, &xs, &hs), "test_01 warm from its solution");
  // Cold, the working sets on the way leave free contact forces that only the hubs tie to the preview:
  // their block is singular and the normal equations are formed from the blocks.
  const Outcome cold = solveWith(h, true, nullptr, nullptr);
  EXPECT_LT(cold.info.block_solves, cold.info.factorizations);
  expectSameSolution(cold, solveWith(h, false, nullptr, nullptr), "test_01 cold");
}

}  // namespace
}  // namespace stride::hqp::test
