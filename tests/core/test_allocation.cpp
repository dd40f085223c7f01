// Controller::update allocates nothing once the first cycle has run, including across block-size changes
// (sizes stay within the declared maxima). Counted with a replaced global operator new.
#include <stride/core/controller.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
int* volatile sink = nullptr;
}  // namespace

void* operator new(std::size_t n) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace stride::core;

TEST(ControllerAllocation, NoHeapAllocationInUpdateAfterTheFirstCycle) {
  ControllerOptions o;
  o.plugin_dirs = {STRIDE_TEST_PLUGIN_DIR};
  Controller c(std::string(STRIDE_TEST_DATA_DIR) + "/toy.xml", o);
  RobotState s = c.initialState();
  ASSERT_EQ(c.update(s, 0.0).status, CycleStatus::Solved);

  // The counter works.
  counting = true;
  sink = new int(3);  // through a volatile pointer, so the compiler cannot elide the pair
  delete sink;
  counting = false;
  ASSERT_EQ(allocations.load(), 1);
  allocations = 0;

  double t = 0.0;
  for (int size : {2, 3, 4, 1, 0, 2}) {
    c.setParameter("blocks", "size", size);  // outside the count: the host's call
    for (int k = 0; k < 5; ++k) {
      t += 0.005;
      s.v[0] = 0.01 * k;
      counting = true;
      const CycleResult& r = c.update(s, t);
      counting = false;
      ASSERT_EQ(r.status, CycleStatus::Solved) << r.message;
    }
  }
  EXPECT_EQ(allocations.load(), 0) << "heap allocations inside Controller::update";
}
