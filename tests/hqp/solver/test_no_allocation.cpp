// solve() allocates nothing once reserve() was called: malloc and operator new are counted (every heap
// allocation of the process, the library's Eigen temporaries included, goes through malloc here).
#include "solver_test_support.hpp"

#include <stride/hqp/lexls_io.hpp>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <new>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
void note() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) {
  note();
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t a, std::size_t n) {
  note();
  return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  note();
  return __libc_memalign(a, n);
}
int posix_memalign(void** p, std::size_t a, std::size_t n) {
  note();
  *p = __libc_memalign(a, n);
  return *p ? 0 : ENOMEM;
}
void free(void* p) { __libc_free(p); }
}

namespace stride::hqp::test {
namespace {

long countDuring(Solver& s, Hierarchy& h, Eigen::VectorXd& x, bool warm, SolveStatus& status) {
  allocations = 0;
  counting = true;
  const SolveInfo info = s.solve(h, x, warm);
  counting = false;
  status = info.status;
  return allocations.load();
}

TEST(HqpSolverAllocation, CountingHookSeesAllocations) {
  allocations = 0;
  counting = true;
  auto* v = new std::vector<double>(100);
  Eigen::VectorXd e(50);
  counting = false;
  delete v;
  EXPECT_GE(allocations.load(), 3);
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
