// Controller::update with the whole-body plugins allocates nothing once the first cycle has run, including
// across support changes (the wrench block and the contact rows change size). Every malloc-family call is
// counted (shared interposer, covers operator new), as in the core's allocation test.
#include <stride/testing/allocation_counter.hpp>

#include "plugin_support.hpp"

namespace {
int* volatile sink = nullptr;  // volatile: the compiler cannot elide the new/delete pair
}  // namespace

namespace stride::wholebody::plugin_test {
namespace {

TEST(WholebodyPluginAllocation, NoHeapAllocationInUpdateAfterTheFirstCycle) {
  // Every type at once; com_coupling's block comes from the fixture component.
  const std::string xml =
      header("    <component name=\"support\" type=\"fixed_support\"/>\n"
             "    <component name=\"contacts\" type=\"contact_wrenches\" schedule=\"support\" max_torque_rate=\"1\"/>\n"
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

  {
    stride::testing::AllocationCounter counter;
    sink = new int(3);
    delete sink;
    ASSERT_EQ(counter.count(), 1);
  }

  // The torque guard rate-limits every cycle from the second (1 N m/s); the right shoulder pitch moves above
  // its velocity limit (3.8 rad/s), so its velocity bound binds.
  s.v[Model::idxV(hrp2().jointIndex("RARM_JOINT0"))] = 4.5;
  long allocations = 0;
  double t = 0.0;
  for (const char* support : {"both", "right_sole", "both", "left_sole", "both"}) {
    c.setParameterText("support", "surfaces", support);  // the host's call, outside the count
    for (int k = 0; k < 4; ++k) {
      t += 0.005;
      s.v[6] = 0.01 * k;
      stride::testing::AllocationCounter counter;
      const auto& r = c.update(s, t);
      allocations += counter.count();
      ASSERT_NE(r.status, core::CycleStatus::Fallback) << r.message;
      ASSERT_GT(c.signal("contacts.tau_rate_limited")[0], 0.0);
    }
  }
  // A sole in support that moves (the whole robot sinking at 0.5 m/s): the contact check reports both
  // soles missing from the second cycle on, without allocating either.
  s.v.setZero();
  s.v[2] = -0.5;
  for (int k = 0; k < 3; ++k) {
    t += 0.005;
    stride::testing::AllocationCounter counter;
    const auto& r = c.update(s, t);
    allocations += counter.count();
    ASSERT_NE(r.status, core::CycleStatus::Fallback) << r.message;
  }
  EXPECT_EQ(c.signal("contacts.right_sole_missing")[0], 1.0) << "the missing-contact path did not run";
  EXPECT_EQ(allocations, 0) << "heap allocations inside Controller::update";
}

}  // namespace
}  // namespace stride::wholebody::plugin_test
