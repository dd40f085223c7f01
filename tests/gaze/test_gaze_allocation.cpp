// Controller::update with configs/hrp2_gaze.xml (the gaze and axis_direction terms, the walking preview with
// predetermined footstep headings) allocates nothing once the first cycle has run, while the robot turns toward
// a target behind it (footsteps rotating, lift-off, swing, touchdown). Every malloc-family call is counted.
#include <stride/testing/update_allocations.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

TEST(GazeAllocation, NoHeapAllocationInUpdateWhileTurning) {
  namespace sc = stride::core;
  sc::Controller c(std::string(STRIDE_SOURCE_DIR) + "/configs/hrp2_gaze.xml");
  c.setParameterText("gaze", "target", "-1.732 1.0 1.3");  // 150°: behind the left shoulder
  sc::RobotState s = c.initialState();
  const auto n = stride::testing::countUpdateAllocations(c, s, 1.8, 0.005);
  ASSERT_EQ(n.failure, "");
  // The loop did turn: the gaze error fell from 150° and the base yawed left.
  EXPECT_LT(c.signal("gaze.angle_error")[0], 2.0);
  EXPECT_GT(2.0 * std::atan2(s.q[5], s.q[6]), 0.2);  // yaw of a quaternion with x, y ≈ 0
  EXPECT_EQ(n.later, 0) << "heap allocations inside Controller::update after the first cycle ("
                        << n.first_cycle << " in the first)";
}

}  // namespace
