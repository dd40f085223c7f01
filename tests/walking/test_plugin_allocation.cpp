// Controller::update with the HRP-2 walking hierarchy allocates nothing once the first cycle has run, across
// lift-off, swing, the touchdown freeze and touchdown (blocks and rows change size). Every malloc-family call
// is counted (shared interposer, covers operator new); the integration between cycles is outside the count.
#include <stride/testing/update_allocations.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace {
int* volatile sink = nullptr;  // volatile: the compiler cannot elide the new/delete pair

namespace sc = stride::core;

/// Walks 1.8 s (standing start, first swing 0.2-0.9 s, second from 1.0 s) on `file` (in configs/) with the
/// terms switched as given, and expects no allocation after the first cycle.
/// `base_velocity_y` [m/s] starts the robot moving sideways (a push before the first cycle). Returns the
/// controller after the walk.
std::unique_ptr<sc::Controller> expectNoAllocationWhileWalking(const std::string& file, const std::vector<std::pair<std::string, bool>>& active,
                                    double base_velocity_y = 0.0) {
  auto c = std::make_unique<sc::Controller>(std::string(STRIDE_SOURCE_DIR) + "/configs/" + file);
  for (const auto& [term, on] : active) c->setActive(term, on);
  sc::RobotState s = c->initialState();
  s.v(1) = base_velocity_y;
  const auto n = stride::testing::countUpdateAllocations(*c, s, 1.8, 0.005);
  EXPECT_FALSE(::testing::Test::HasFailure());
  EXPECT_EQ(n.later, 0) << "heap allocations inside Controller::update after the first cycle (" << n.first_cycle
                        << " in the first)";
  return c;
}

TEST(WalkingPluginAllocation, NoHeapAllocationInUpdateWhileWalking) {
  {
    stride::testing::AllocationCounter counter;
    sink = new int(3);
    delete sink;
    ASSERT_EQ(counter.count(), 1);
  }
  expectNoAllocationWhileWalking("hrp2_walking.xml", {{"hand", false}});
}

/// With latency compensation (the state predicted one period ahead each cycle).
TEST(WalkingPluginAllocation, NoHeapAllocationInUpdateWithLatencyCompensation) {
  expectNoAllocationWhileWalking("sweeps/hrp2_walking_latency1.xml", {{"hand", false}});
}

/// Walking in place as walk_in_place.xml sets it up: the hand off, the footstep anchor on.
TEST(WalkingPluginAllocation, NoHeapAllocationInUpdateWithTheFootstepAnchor) {
  expectNoAllocationWhileWalking("hrp2_walking.xml", {{"hand", false}, {"anchor", true}});
}

/// With step-timing adaptation, started with a sideways velocity toward the first swing foot so that
/// the nominal timing has no recovery and the earlier touchdowns are tried (and one is taken).
TEST(WalkingPluginAllocation, NoHeapAllocationInUpdateWithAdaptiveStepTiming) {
  const auto c = expectNoAllocationWhileWalking("hrp2_walking_adaptive_timing.xml", {{"hand", false}}, 0.15);
  EXPECT_GT(c->signal("preview.touchdown_advance")(1), 0.0) << "no touchdown was advanced: the test tried nothing";
}

}  // namespace
