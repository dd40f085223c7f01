// Controller::update with the HRP-2 walking hierarchy allocates nothing once the first cycle has run, across
// lift-off, swing, the touchdown freeze and touchdown (blocks and rows change size). Every malloc-family call
// is counted (shared interposer, covers operator new); the integration between cycles is outside the count.
#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/model/configuration.hpp>
#include <stride/testing/allocation_counter.hpp>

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
  const auto& robot = c.component<sc::RobotModel>("robot");
  sc::RobotState s = c.initialState();
  Eigen::VectorXd q_next(s.q.size()), qdd(s.v.size());
  constexpr double dt = 0.005;
  {
    stride::testing::AllocationCounter counter;
    sink = new int(3);
    delete sink;
    ASSERT_EQ(counter.count(), 1);
  }
  long first_cycle = 0, allocations = 0;
  for (int i = 0; i * dt < 1.8; ++i) {  // standing start, first swing (0.2-0.9 s), second swing from 1.0 s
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
  EXPECT_EQ(allocations, 0) << "heap allocations inside Controller::update after the first cycle ("
                            << first_cycle << " in the first)";
}

}  // namespace
