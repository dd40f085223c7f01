// Controller::update with configs/hrp2_gaze.xml (the gaze and axis_direction terms, the walking preview with
// predetermined footstep headings) allocates nothing once the first cycle has run, while the robot turns toward
// a target behind it (footsteps rotating, lift-off, swing, touchdown). Every malloc-family call is counted.
#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/model/configuration.hpp>
#include <stride/testing/allocation_counter.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

TEST(GazeAllocation, NoHeapAllocationInUpdateWhileTurning) {
  namespace sc = stride::core;
  sc::Controller c(std::string(STRIDE_SOURCE_DIR) + "/configs/hrp2_gaze.xml");
  c.setParameterText("gaze", "target", "-1.732 1.0 1.3");  // 150°: behind the left shoulder
  const auto& robot = c.component<sc::RobotModel>("robot");
  sc::RobotState s = c.initialState();
  Eigen::VectorXd q_next(s.q.size()), qdd(s.v.size());
  constexpr double dt = 0.005;
  long first_cycle = 0, allocations = 0;
  for (int i = 0; i * dt < 1.8; ++i) {
    long cycle_allocations = 0;
    const sc::CycleResult* r = nullptr;
    {
      stride::testing::AllocationCounter counter;
      r = &c.update(s, i * dt);
      cycle_allocations = counter.count();
    }
    ASSERT_EQ(r->status, sc::CycleStatus::Solved) << r->message << " at t = " << i * dt;
    (i == 0 ? first_cycle : allocations) += cycle_allocations;
    qdd = c.value("qdd");
    stride::integrate(robot.model(), s.q, s.v + 0.5 * dt * qdd, dt, q_next);
    s.q = q_next;
    s.v += dt * qdd;
  }
  // The loop did turn: the gaze error fell from 150° and the base yawed left.
  EXPECT_LT(c.signal("gaze.angle_error")[0], 2.0);
  EXPECT_GT(2.0 * std::atan2(s.q[5], s.q[6]), 0.2);  // yaw of a quaternion with x, y ≈ 0
  EXPECT_EQ(allocations, 0) << "heap allocations inside Controller::update after the first cycle ("
                            << first_cycle << " in the first)";
}

}  // namespace
