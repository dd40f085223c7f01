// Controller::update with the whole-body plugins allocates nothing once the first cycle has run, including
// across support changes (the wrench block and the contact rows change size). Counted with a replaced global
// operator new, as in the core's allocation test.
#include <atomic>
#include <cstdlib>
#include <new>

#include "plugin_support.hpp"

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

namespace stride::wholebody::plugin_test {
namespace {

TEST(WholebodyPluginAllocation, NoHeapAllocationInUpdateAfterTheFirstCycle) {
  // Every type at once; com_coupling's block comes from the fixture component.
  const std::string xml =
      header("    <component name=\"support\" type=\"fixed_support\"/>\n"
             "    <component name=\"contacts\" type=\"contact_wrenches\" schedule=\"support\"/>\n"
             "    <component name=\"preview\" type=\"com_acc_block\"/>\n") +
      "  <hierarchy>\n"
      "    <level name=\"bounds\">\n"
      "      <term type=\"friction_cone\"/>\n"
      "      <term type=\"joint_acceleration_limits\"/>\n"
      "    </level>\n"
      "    <level name=\"whole_body\">\n"
      "      <term type=\"newton_euler\"/>\n"
      "      <term type=\"contact_wrench_limits\"/>\n"
      "      <term type=\"contact_maintenance\" kd=\"1\"/>\n"
      "      <term type=\"joint_torque_limits\"/>\n"
      "      <term type=\"com_coupling\"/>\n"
      "      <term type=\"com_height\"/>\n"
      "    </level>\n"
      "    <level name=\"objectives\">\n"
      "      <term name=\"hand\" type=\"frame_position\" frame=\"r_hand\" target=\"0.3 -0.3 0.8\" max_velocity=\"0.3\"/>\n"
      "      <term type=\"frame_orientation\" frame=\"torso\"/>\n"
      "      <term type=\"joint_pd\" kp_groups=\"RLEG_=0 LLEG_=0\"/>\n"
      "    </level>\n"
      "  </hierarchy>\n</stride>\n";
  core::Controller c(writeFile("allocation.xml", xml));
  core::RobotState s = c.initialState();
  ASSERT_NE(c.update(s, 0.0).status, core::CycleStatus::Fallback);

  counting = true;
  sink = new int(3);
  delete sink;
  counting = false;
  ASSERT_EQ(allocations.load(), 1);
  allocations = 0;

  double t = 0.0;
  for (const char* support : {"both", "right_sole", "both", "left_sole", "both"}) {
    c.setParameterText("support", "surfaces", support);  // the host's call, outside the count
    for (int k = 0; k < 4; ++k) {
      t += 0.005;
      s.v[6] = 0.01 * k;
      counting = true;
      const auto& r = c.update(s, t);
      counting = false;
      ASSERT_NE(r.status, core::CycleStatus::Fallback) << r.message;
    }
  }
  EXPECT_EQ(allocations.load(), 0) << "heap allocations inside Controller::update";
}

}  // namespace
}  // namespace stride::wholebody::plugin_test
