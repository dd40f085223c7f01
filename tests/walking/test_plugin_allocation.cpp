// Controller::update with the HRP-2 walking hierarchy allocates nothing once the first cycle has run, across
// lift-off, swing, the touchdown freeze and touchdown (blocks and rows change size). Every malloc-family call
// is counted (shared interposer, covers operator new); the integration between cycles is outside the count.
#include <stride/plugins/support_state.hpp>
#include <stride/testing/update_allocations.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace {
int* volatile sink = nullptr;  // volatile: the compiler cannot elide the new/delete pair

namespace sc = stride::core;

/// Walks 1.8 s by default (standing start, first swing 0.2-0.9 s, second from 1.0 s) on `file` (in configs/) with the
/// terms switched as given, and expects no allocation after the first cycle.
/// `base_velocity` [m/s] (x, y) starts the robot moving (a push before the first cycle). Returns the
/// controller after the walk.
std::unique_ptr<sc::Controller> expectNoAllocationWhileWalking(const std::string& file,
                                                               const std::vector<std::pair<std::string, bool>>& active,
                                                               const Eigen::Vector2d& base_velocity = Eigen::Vector2d::Zero(),
                                                               double duration = 1.8) {
  auto c = std::make_unique<sc::Controller>(std::string(STRIDE_SOURCE_DIR) + "/configs/" + file);
  for (const auto& [term, on] : active) c->setActive(term, on);
  sc::RobotState s = c->initialState();
  s.v.head<2>() = base_velocity;
  const auto n = stride::testing::countUpdateAllocations(*c, s, duration, 0.005);
  EXPECT_EQ(n.failure, "");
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
/// the nominal timing has no recovery and the earlier touchdowns are tried (and one is taken). 0.2 m/s:
/// at 0.15 m/s the recovery without joint velocity limits swung the left shoulder roll at 1.18 × its URDF
/// velocity; held to it, the nominal timing recovers and nothing is advanced.
TEST(WalkingPluginAllocation, NoHeapAllocationInUpdateWithAdaptiveStepTiming) {
  const auto c = expectNoAllocationWhileWalking("hrp2_walking_adaptive_timing.xml", {{"hand", false}}, Eigen::Vector2d(0.0, 0.2));
  EXPECT_GT(c->signal("preview.touchdown_advance")(1), 0.0) << "no touchdown was advanced: the test tried nothing";
}

/// Steps on demand, started with a forward velocity beyond what standing holds: it stands, steps and
/// stands again within the run (demandStep and stand() switch the schedule's horizons in place). 0.25 m/s:
/// at 0.3 m/s the recovery without joint velocity limits swung the right shoulder roll at 1.43 × its URDF
/// velocity; held to it, the robot does not stand again by 4 s (its support 11 cm from the soles' middle).
TEST(WalkingPluginAllocation, NoHeapAllocationInUpdateWithStepsOnDemand) {
  const auto c = expectNoAllocationWhileWalking("hrp2_walking_on_demand.xml", {{"hand", false}}, Eigen::Vector2d(0.25, 0.0), 4.0);
  const auto& robot = c->component<sc::RobotModel>("robot");
  const auto sole = [&](const char* f) { return robot.data().frame_translation[robot.model().frameId(f)].head<2>(); };
  const Eigen::Vector2d mid = 0.5 * (sole("l_sole") + sole("r_sole"));
  EXPECT_GT((mid - c->initialState().q.head<2>()).norm(), 0.05) << "it did not step";
  // Standing, the support footstep is the soles' mid frame as measured when it stood (a sole would be 0.095 m away).
  EXPECT_LT((Eigen::Vector2d(c->signal("preview.support")) - mid).norm(), 0.03) << "not standing again";
}

}  // namespace
