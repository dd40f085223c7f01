// Bad input: status InvalidInput and a message naming the level and row; nothing is changed.
#include "solver_test_support.hpp"

#include <cstdio>

#include <Eigen/QR>

namespace stride::hqp::test {
namespace {

Hierarchy twoLevels() {
  Hierarchy h;
  h.n = 2;
  h.has_bounds = true;
  h.bounds.reserve(2);
  h.bounds.count = 2;
  for (int j = 0; j < 2; ++j) {
    h.bounds.index[j] = j;
    h.bounds.lb[j] = -1.0;
    h.bounds.ub[j] = 1.0;
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd lb(2), ub(2);
  lb << 0.0, 0.0;
  ub << 0.5, 0.5;
  h.levels.push_back(makeLevel(A, lb, ub));
  h.levels.push_back(makeLevel(A, lb, ub));
  return h;
}

void expectInvalid(Hierarchy& h, Solver& s, const std::string& fragment, Eigen::VectorXd x = Eigen::VectorXd()) {
  if (x.size() == 0) x = Eigen::VectorXd::Zero(h.n);
  const Eigen::VectorXd x0 = x;
  const SolveInfo info = s.solve(h, x, true);
  EXPECT_EQ(info.status, SolveStatus::InvalidInput);
  EXPECT_NE(info.message.find(fragment), std::string::npos) << info.message;
  EXPECT_EQ(std::string(s.lastMessage()), info.message);
  EXPECT_EQ(x, x0);
}

TEST(HqpSolverInvalidInput, LowerAboveUpper) {
  Hierarchy h = twoLevels();
  Solver s;
  s.reserve(h);
  h.levels[1].lb[1] = 2.0;
  expectInvalid(h, s, "level 2");
  expectInvalid(h, s, "row 1: lb = 2 > ub = 0.5");
}

TEST(HqpSolverInvalidInput, SimpleBoundLowerAboveUpper) {
  Hierarchy h = twoLevels();
  Solver s;
  s.reserve(h);
  h.bounds.lb[1] = 3.0;
  expectInvalid(h, s, "level 0 (simple bounds), row 1 (x[1]): lb = 3 > ub = 1");
}

TEST(HqpSolverInvalidInput, NaNAndInf) {
  Hierarchy h = twoLevels();
  Solver s;
  s.reserve(h);
  h.levels[0].A(1, 0) = std::nan("");
  expectInvalid(h, s, "level 1, row 1, column 0: A = nan");
  h.levels[0].A(1, 0) = 0.0;
  h.levels[1].ub[0] = std::nan("");
  expectInvalid(h, s, "level 2, row 0: bounds");
  h.levels[1].ub[0] = 0.5;
  h.levels[1].lb[0] = INFINITY;
  expectInvalid(h, s, "level 2, row 0");
  h.levels[1].lb[0] = 0.0;
  Eigen::VectorXd x(2);
  x << 0.0, INFINITY;
  expectInvalid(h, s, "x guess: element 1", x);
  h.levels[1].weight[1] = 0.0;
  expectInvalid(h, s, "level 2, row 1: weight = 0");
}

// The scan of A tests 8 rows of a column at once, then 4, then the last 1–3 together: a non-finite entry
// is found in every one of those blocks, among zeros or beside other nonzeros, and −0 counts as zero.
TEST(HqpSolverInvalidInput, NonFiniteEntryInEveryRowBlock) {
  constexpr int rows = 15, n = 3;  // blocks: rows 0–7, 8–11, 12–14
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows, n);
  for (int i = 0; i < rows; ++i) A(i, i % 2) = 1.0 + i;  // column 2 stays zero
  A(5, 2) = -0.0;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(rows, -1.0, 1.0);
  Hierarchy h;
  h.n = n;
  h.levels.push_back(makeLevel(A, b, b));
  Solver s;
  s.reserve(h);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  ASSERT_EQ(s.solve(h, x, false).status, SolveStatus::Solved);
  // Least-squares fit of the one level: A x is the projection of b on the range of A (column 2 is zero).
  const Eigen::VectorXd fit = A * A.colPivHouseholderQr().solve(b);
  EXPECT_LT((A * x - fit).norm(), 1e-12);
  const double bad_values[] = {std::nan(""), INFINITY, -INFINITY};
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < n; ++j)
      for (double v : bad_values) {
        const double keep = h.levels[0].A(i, j);
        h.levels[0].A(i, j) = v;
        char fragment[96];
        std::snprintf(fragment, sizeof(fragment), "level 0, row %d, column %d: A = %g is not finite", i, j, v);
        expectInvalid(h, s, fragment);
        h.levels[0].A(i, j) = keep;
      }
  x.setZero();
  EXPECT_EQ(s.solve(h, x, false).status, SolveStatus::Solved);
}

TEST(HqpSolverInvalidInput, SizeMismatch) {
  Hierarchy h = twoLevels();
  Solver s;
  s.reserve(h);
  Eigen::VectorXd x3 = Eigen::VectorXd::Zero(3);
  expectInvalid(h, s, "x has size 3, expected n = 2", x3);
  h.levels[1].rows = 5;
  expectInvalid(h, s, "level 2: rows = 5 outside the reserved capacity [0, 2]");
  h.levels[1].rows = 2;
  h.bounds.index[0] = 7;
  expectInvalid(h, s, "level 0 (simple bounds), row 0: variable index 7");
  h.bounds.index[0] = 1;
  expectInvalid(h, s, "already bounded by row");
  h.bounds.index[0] = 0;
  h.levels.push_back(h.levels[0]);
  expectInvalid(h, s, "reserved for 2");
  h.levels.pop_back();
  h.n = 3;
  Eigen::VectorXd x(3);
  x.setZero();
  expectInvalid(h, s, "outside the reserved capacity [0, 2]", x);
}

TEST(HqpSolverInvalidInput, ValidAfterRepair) {
  Hierarchy h = twoLevels();
  Solver s;
  s.reserve(h);
  h.levels[1].lb[1] = 2.0;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
  EXPECT_EQ(s.solve(h, x, false).status, SolveStatus::InvalidInput);
  h.levels[1].lb[1] = 0.0;
  const SolveInfo info = s.solve(h, x, false);
  EXPECT_EQ(info.status, SolveStatus::Solved);
  EXPECT_TRUE(info.message.empty());
  EXPECT_STREQ(s.lastMessage(), "");
}

}  // namespace
}  // namespace stride::hqp::test
