// Controller::update with the HRP-2 walking hierarchy allocates nothing once the first cycle has run, across
// lift-off, swing, the touchdown freeze and touchdown (blocks and rows change size). Every malloc-family call
// is counted (shared interposer, covers operator new); the integration between cycles is outside the count.
#include <stride/testing/update_allocations.hpp>

#include <gtest/gtest.h>

#include <string>

namespace {
int* volatile sink = nullptr;  // volatile: the compiler cannot elide the new/delete pair
}  // namespace

namespace {

TEST(WalkingPluginAllocation, NoHeapAllocationInUpdateWhileWalking) {
  namespace sc = stride::core;
  sc::Controller c(std::string(STRIDE_SOURCE_DIR) + "/configs/hrp2_walking.xml");
  c.setActive("hand", false);
  sc::RobotState s = c.initialState();
  {
    stride::testing::AllocationCounter counter;
    sink = new int(3);
    delete sink;
    ASSERT_EQ(counter.count(), 1);
  }
  // Standing start, first swing (0.2-0.9 s), second swing from 1.0 s.
  const auto n = stride::testing::countUpdateAllocations(c, s, 1.8, 0.005);
  ASSERT_FALSE(::testing::Test::HasFailure());
  EXPECT_EQ(n.later, 0) << "heap allocations inside Controller::update after the first cycle ("
                        << n.first_cycle << " in the first)";
}

/// With latency compensation (the state predicted one period ahead each cycle).
TEST(WalkingPluginAllocation, NoHeapAllocationInUpdateWithLatencyCompensation) {
  namespace sc = stride::core;
  sc::Controller c(std::string(STRIDE_SOURCE_DIR) + "/configs/sweeps/hrp2_walking_latency1.xml");
  c.setActive("hand", false);
  sc::RobotState s = c.initialState();
  const auto n = stride::testing::countUpdateAllocations(c, s, 1.8, 0.005);
  ASSERT_FALSE(::testing::Test::HasFailure());
  EXPECT_EQ(n.later, 0) << "heap allocations inside Controller::update after the first cycle ("
                        << n.first_cycle << " in the first)";
}

/// Walking in place as walk_in_place.xml sets it up: the hand off, the footstep anchor on.
TEST(WalkingPluginAllocation, NoHeapAllocationInUpdateWithTheFootstepAnchor) {
  namespace sc = stride::core;
  sc::Controller c(std::string(STRIDE_SOURCE_DIR) + "/configs/hrp2_walking.xml");
  c.setActive("hand", false);
  c.setActive("anchor", true);
  sc::RobotState s = c.initialState();
  const auto n = stride::testing::countUpdateAllocations(c, s, 1.8, 0.005);
  ASSERT_FALSE(::testing::Test::HasFailure());
  EXPECT_EQ(n.later, 0) << "heap allocations inside Controller::update after the first cycle ("
                        << n.first_cycle << " in the first)";
}

}  // namespace
