// Small hierarchies with closed-form optima.
#include "solver_test_support.hpp"

#include <Eigen/Dense>

namespace stride::hqp::test {
namespace {

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd r(static_cast<int>(v.size()));
  int i = 0;
  for (double e : v) r[i++] = e;
  return r;
}

struct Outcome {
  SolveInfo info;
  Eigen::VectorXd x;
};

Outcome solveCold(Solver& s, Hierarchy& h) {
  s.reserve(h);
  Outcome r{{}, Eigen::VectorXd::Zero(h.n)};
  r.info = s.solve(h, r.x, false);
  return r;
}

TEST(HqpSolverClosedForm, SingleLevelLeastSquares) {
  std::mt19937 rng(1);
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(6, 3);
  Eigen::VectorXd b = Eigen::VectorXd::Random(6);
  Hierarchy h;
  h.n = 3;
  h.levels.push_back(makeEq(A, b));
  Solver s;
  Outcome r = solveCold(s, h);
  ASSERT_EQ(r.info.status, SolveStatus::Solved);
  const Eigen::VectorXd xref = (A.transpose() * A).ldlt().solve(A.transpose() * b);
  EXPECT_LT((r.x - xref).norm(), 1e-10);
  EXPECT_NEAR(s.violationNormSq(0), (A * xref - b).squaredNorm(), 1e-10);
  expectKkt(h, s, r.x, 1e-9);
}

TEST(HqpSolverClosedForm, EqualityConstrainedLeastSquares) {
  Eigen::MatrixXd C = Eigen::MatrixXd::Random(2, 4);
  Eigen::VectorXd d = Eigen::VectorXd::Random(2);
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(5, 4);
  Eigen::VectorXd b = Eigen::VectorXd::Random(5);
  Hierarchy h;
  h.n = 4;
  h.levels.push_back(makeEq(C, d));
  h.levels.push_back(makeEq(A, b));
  Solver s;
  Outcome r = solveCold(s, h);
  ASSERT_EQ(r.info.status, SolveStatus::Solved);
  // KKT system [AᵀA Cᵀ; C 0] [x; y] = [Aᵀb; d]
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(6, 6);
  K.topLeftCorner(4, 4) = A.transpose() * A;
  K.topRightCorner(4, 2) = C.transpose();
  K.bottomLeftCorner(2, 4) = C;
  Eigen::VectorXd rhs(6);
  const Eigen::VectorXd atb = A.transpose() * b;
  for (int i = 0; i < 6; ++i) rhs[i] = i < 4 ? atb[i] : d[i - 4];
  const Eigen::VectorXd xref = K.fullPivLu().solve(rhs).head(4);
  EXPECT_LT((r.x - xref).norm(), 1e-9);
  EXPECT_LT(s.violationNormSq(0), 1e-20);
  EXPECT_NEAR(s.violationNormSq(1), (A * xref - b).squaredNorm(), 1e-9);
  expectKkt(h, s, r.x, 1e-9);
}

TEST(HqpSolverClosedForm, BoxConstrainedLeastSquares) {
  // 0 ≤ x ≤ 1, min ‖x − (2, −1, 0.5)‖² → x = (1, 0, 0.5); bound multipliers λ = −(x − b) = (1, −1).
  Hierarchy h;
  h.n = 3;
  h.has_bounds = true;
  h.bounds.reserve(3);
  h.bounds.count = 3;
  for (int j = 0; j < 3; ++j) {
    h.bounds.index[j] = j;
    h.bounds.lb[j] = 0.0;
    h.bounds.ub[j] = 1.0;
  }
  h.levels.push_back(makeEq(Eigen::MatrixXd::Identity(3, 3), vec({2.0, -1.0, 0.5})));
  Solver s;
  Outcome r = solveCold(s, h);
  ASSERT_EQ(r.info.status, SolveStatus::Solved);
  EXPECT_LT((r.x - vec({1.0, 0.0, 0.5})).norm(), 1e-12);
  EXPECT_EQ(h.bounds.status[0], RowStatus::Upper);
  EXPECT_EQ(h.bounds.status[1], RowStatus::Lower);
  EXPECT_EQ(h.bounds.status[2], RowStatus::Inactive);
  EXPECT_NEAR(s.lexicographicMultipliers(0)(0, 1), 1.0, 1e-12);
  EXPECT_NEAR(s.lexicographicMultipliers(0)(1, 1), -1.0, 1e-12);
  EXPECT_NEAR(s.violationNormSq(1), 2.0, 1e-12);
  expectKkt(h, s, r.x, 1e-10);
}

TEST(HqpSolverClosedForm, ConflictingLevels) {
  // level 1: x1 + x2 ≤ 1; level 2: x1 = 1, x2 = 1 → x = (0.5, 0.5), ‖v_2‖² = 0.5, λ_1^{(2)} = 0.5 (upper).
  Eigen::MatrixXd A1(1, 2);
  A1 << 1, 1;
  Hierarchy h;
  h.n = 2;
  h.levels.push_back(makeLevel(A1, vec({-INFINITY}), vec({1.0})));
  h.levels.push_back(makeEq(Eigen::MatrixXd::Identity(2, 2), vec({1.0, 1.0})));
  Solver s;
  Outcome r = solveCold(s, h);
  ASSERT_EQ(r.info.status, SolveStatus::Solved);
  EXPECT_LT((r.x - vec({0.5, 0.5})).norm(), 1e-12);
  EXPECT_NEAR(s.violationNormSq(0), 0.0, 1e-20);
  EXPECT_NEAR(s.violationNormSq(1), 0.5, 1e-12);
  EXPECT_EQ(h.levels[0].status[0], RowStatus::Upper);
  EXPECT_NEAR(s.lexicographicMultipliers(0)(0, 1), 0.5, 1e-12);
  expectKkt(h, s, r.x, 1e-10);
}

TEST(HqpSolverClosedForm, InfeasibleInequalityLevelIsSatisfiedInLeastSquares) {
  // level 1: x ≥ 1 and x ≤ −1 → x = 0, v = (−1, 1); level 2: x = 5 cannot move x.
  Eigen::MatrixXd A1(2, 1);
  A1 << 1, 1;
  Hierarchy h;
  h.n = 1;
  h.levels.push_back(makeLevel(A1, vec({1.0, -INFINITY}), vec({INFINITY, -1.0})));
  h.levels.push_back(makeEq(Eigen::MatrixXd::Ones(1, 1), vec({5.0})));
  Solver s;
  Outcome r = solveCold(s, h);
  ASSERT_EQ(r.info.status, SolveStatus::Solved);
  EXPECT_NEAR(r.x[0], 0.0, 1e-12);
  EXPECT_NEAR(s.violationNormSq(0), 2.0, 1e-12);
  EXPECT_NEAR(s.violation(0)[0], -1.0, 1e-12);
  EXPECT_NEAR(s.violation(0)[1], 1.0, 1e-12);
  EXPECT_NEAR(s.violationNormSq(1), 25.0, 1e-10);
  expectKkt(h, s, r.x, 1e-10);
}

TEST(HqpSolverClosedForm, RedundantAndInconsistentRows) {
  // level 1: x1 + x2 = 1 and 2 x1 + 2 x2 = 2 (redundant); level 2: x1 + x2 = 1, x1 + x2 = 3 (dependent on
  // level 1: nothing to gain), x1 − x2 = 0.2 → x = (0.6, 0.4), ‖v_2‖² = 0 + 4 + 0.
  Eigen::MatrixXd A1(2, 2), A2(3, 2);
  A1 << 1, 1, 2, 2;
  A2 << 1, 1, 1, 1, 1, -1;
  Hierarchy h;
  h.n = 2;
  h.levels.push_back(makeEq(A1, vec({1.0, 2.0})));
  h.levels.push_back(makeEq(A2, vec({1.0, 3.0, 0.2})));
  Solver s;
  Outcome r = solveCold(s, h);
  ASSERT_EQ(r.info.status, SolveStatus::Solved);
  EXPECT_LT((r.x - vec({0.6, 0.4})).norm(), 1e-12);
  EXPECT_NEAR(s.violationNormSq(0), 0.0, 1e-20);
  EXPECT_NEAR(s.violationNormSq(1), 4.0, 1e-12);
  expectKkt(h, s, r.x, 1e-10);
}

TEST(HqpSolverClosedForm, InconsistentRedundantRowsShareTheViolation) {
  // x1 + x2 = 1, x1 + x2 = 3 on one level: x1 + x2 = 2, v = (1, −1); level 2: x1 = 0.
  Eigen::MatrixXd A1(2, 2), A2(1, 2);
  A1 << 1, 1, 1, 1;
  A2 << 1, 0;
  Hierarchy h;
  h.n = 2;
  h.levels.push_back(makeEq(A1, vec({1.0, 3.0})));
  h.levels.push_back(makeEq(A2, vec({0.0})));
  Solver s;
  Outcome r = solveCold(s, h);
  ASSERT_EQ(r.info.status, SolveStatus::Solved);
  EXPECT_LT((r.x - vec({0.0, 2.0})).norm(), 1e-12);
  EXPECT_NEAR(s.violationNormSq(0), 2.0, 1e-12);
  EXPECT_NEAR(s.violationNormSq(1), 0.0, 1e-20);
  expectKkt(h, s, r.x, 1e-10);
}

TEST(HqpSolverClosedForm, LevelFullyDeterminedByHigherOnes) {
  // level 1: x = (1, 2); level 2: x1 + x2 = 0 (v = 3); level 3: x1 = 5 (v = −4).
  Eigen::MatrixXd A2(1, 2), A3(1, 2);
  A2 << 1, 1;
  A3 << 1, 0;
  Hierarchy h;
  h.n = 2;
  h.levels.push_back(makeEq(Eigen::MatrixXd::Identity(2, 2), vec({1.0, 2.0})));
  h.levels.push_back(makeEq(A2, vec({0.0})));
  h.levels.push_back(makeEq(A3, vec({5.0})));
  Solver s;
  Outcome r = solveCold(s, h);
  ASSERT_EQ(r.info.status, SolveStatus::Solved);
  EXPECT_LT((r.x - vec({1.0, 2.0})).norm(), 1e-12);
  EXPECT_NEAR(s.violationNormSq(1), 9.0, 1e-12);
  EXPECT_NEAR(s.violationNormSq(2), 16.0, 1e-12);
  expectKkt(h, s, r.x, 1e-10);
}

TEST(HqpSolverClosedForm, WeightsScaleTheViolation) {
  // One level, x = 0 and x = 1 with weights 1 and 3: x = 9/10; ‖W v‖² = 0.81 + 9·0.01.
  Eigen::MatrixXd A(2, 1);
  A << 1, 1;
  Hierarchy h;
  h.n = 1;
  h.levels.push_back(makeEq(A, vec({0.0, 1.0})));
  h.levels[0].weight << 1.0, 3.0;
  Solver s;
  Outcome r = solveCold(s, h);
  ASSERT_EQ(r.info.status, SolveStatus::Solved);
  EXPECT_NEAR(r.x[0], 0.9, 1e-12);
  EXPECT_NEAR(s.violationNormSq(0), 0.81 + 0.09, 1e-12);
  expectKkt(h, s, r.x, 1e-10);
}

}  // namespace
}  // namespace stride::hqp::test
