// Controller::update allocates nothing once the first cycle has run, including across block-size changes
// (sizes stay within the declared maxima). Every malloc-family call is counted (shared interposer), which
// covers operator new.
#include <stride/core/controller.hpp>
#include <stride/testing/allocation_counter.hpp>

#include <gtest/gtest.h>

namespace {
int* volatile sink = nullptr;  // volatile: the compiler cannot elide the new/delete pair
}  // namespace

using namespace stride::core;

TEST(ControllerAllocation, NoHeapAllocationInUpdateAfterTheFirstCycle) {
  ControllerOptions o;
  o.plugin_dirs = {STRIDE_TEST_PLUGIN_DIR};
  Controller c(std::string(STRIDE_TEST_DATA_DIR) + "/toy.xml", o);
  RobotState s = c.initialState();
  ASSERT_EQ(c.update(s, 0.0).status, CycleStatus::Solved);

  // The counter works.
  {
    stride::testing::AllocationCounter counter;
    sink = new int(3);
    delete sink;
    ASSERT_EQ(counter.count(), 1);
  }

  long allocations = 0;

  double t = 0.0;
  for (int size : {2, 3, 4, 1, 0, 2}) {
    c.setParameter("blocks", "size", size);  // outside the count: the host's call
    for (int k = 0; k < 5; ++k) {
      t += 0.005;
      s.v[0] = 0.01 * k;
      stride::testing::AllocationCounter counter;
      const CycleResult& r = c.update(s, t);
      allocations += counter.count();
      ASSERT_EQ(r.status, CycleStatus::Solved) << r.message;
    }
  }
  EXPECT_EQ(allocations, 0) << "heap allocations inside Controller::update";
}
