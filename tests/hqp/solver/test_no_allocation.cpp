// solve() allocates nothing once reserve() was called: malloc and operator new are counted (every heap
// allocation of the process, the library's Eigen temporaries included, goes through malloc here).
#include "solver_test_support.hpp"

#include <stride/hqp/lexls_io.hpp>

#include <stride/testing/allocation_counter.hpp>

#include <fstream>

namespace stride::hqp::test {
namespace {

long countDuring(Solver& s, Hierarchy& h, Eigen::VectorXd& x, bool warm, SolveStatus& status) {
  long allocations = 0;
  {
    stride::testing::AllocationCounter counter;
    status = s.solve(h, x, warm).status;
    allocations = counter.count();
  }
  return allocations;
}

TEST(HqpSolverAllocation, CountingHookSeesAllocations) {
  long allocations = 0;
  std::vector<double>* v = nullptr;
  {
    stride::testing::AllocationCounter counter;
    v = new std::vector<double>(100);
    Eigen::VectorXd e(50);
    allocations = counter.count();
  }
  delete v;
  EXPECT_GE(allocations, 3);
}

TEST(HqpSolverAllocation, RandomHierarchiesColdAndWarm) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    Hierarchy h = randomHierarchy(rng, 12, 4, 6, true, 0.3, 0.2);
    Solver s;
    s.reserve(h);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
    SolveStatus st;
    EXPECT_EQ(countDuring(s, h, x, false, st), 0) << "cold, trial " << trial;
    EXPECT_EQ(st, SolveStatus::Solved);
    x += 0.1 * Eigen::VectorXd::Ones(h.n);
    EXPECT_EQ(countDuring(s, h, x, true, st), 0) << "warm, trial " << trial;
    EXPECT_EQ(st, SolveStatus::Solved);
  }
}

TEST(HqpSolverAllocation, SmallerProblemWithinTheCapacity) {
  std::mt19937 rng(8);
  Hierarchy h = randomHierarchy(rng, 12, 3, 8, true, 0.3, 0.2);
  Solver s;
  s.reserve(h);
  h.n = 9;  // fewer variables and rows than reserved
  h.levels[1].rows = 5;
  for (int i = 0; i < h.bounds.count; ++i) h.bounds.index[i] = std::min(h.bounds.index[i], 8);
  h.bounds.count = 0;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
  SolveStatus st;
  EXPECT_EQ(countDuring(s, h, x, false, st), 0);
  EXPECT_EQ(st, SolveStatus::Solved);
}

TEST(HqpSolverAllocation, Test01) {
  const std::string path = test01Path();
  if (!std::ifstream(path).good()) GTEST_SKIP() << "LexLS data file not found: " << path;
  LexlsExtras ex;
  Hierarchy h = readLexls(path, &ex);
  Solver s;
  s.reserve(h);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
  SolveStatus st;
  EXPECT_EQ(countDuring(s, h, x, false, st), 0);
  EXPECT_EQ(st, SolveStatus::Solved);
  EXPECT_EQ(countDuring(s, h, x, true, st), 0);
  EXPECT_EQ(st, SolveStatus::Solved);
}

}  // namespace
}  // namespace stride::hqp::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
