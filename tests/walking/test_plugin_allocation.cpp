// Controller::update with the HRP-2 walking hierarchy allocates nothing once the first cycle has run, across
// lift-off, swing, the touchdown freeze and touchdown (blocks and rows change size). Counted with a replaced
// global operator new; the integration between cycles is outside the count.
#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/model/configuration.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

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

namespace {

TEST(WalkingPluginAllocation, NoHeapAllocationInUpdateWhileWalking) {
  namespace sc = stride::core;
  sc::Controller c(std::string(STRIDE_SOURCE_DIR) + "/configs/hrp2_walking.xml");
  c.setActive("hand", false);
  const auto& robot = c.component<sc::RobotModel>("robot");
  sc::RobotState s = c.initialState();
  Eigen::VectorXd q_next(s.q.size()), qdd(s.v.size());
  constexpr double dt = 0.005;
  counting = true;
  sink = new int(3);
  delete sink;
  counting = false;
  ASSERT_EQ(allocations.load(), 1);
  allocations = 0;
  long first_cycle = 0;
  for (int i = 0; i * dt < 1.8; ++i) {  // standing start, first swing (0.2-0.9 s), second swing from 1.0 s
    counting = true;
    const auto& r = c.update(s, i * dt);
    counting = false;
    ASSERT_EQ(r.status, sc::CycleStatus::Solved) << r.message << " at t = " << i * dt;
    if (i == 0) {
      first_cycle = allocations.load();
      allocations = 0;
    }
    qdd = c.value("qdd");
    stride::integrate(robot.model(), s.q, s.v + 0.5 * dt * qdd, dt, q_next);
    s.q = q_next;
    s.v += dt * qdd;
  }
  EXPECT_EQ(allocations.load(), 0) << "heap allocations inside Controller::update after the first cycle ("
                                   << first_cycle << " in the first)";
}

}  // namespace
