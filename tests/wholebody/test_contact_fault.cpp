// The check of a contact the controller assumes (stride/wholebody/contact_check.hpp) and contact_wrenches'
// signals <surface>_sole_speed and <surface>_missing, in closed form: a sole in support that moves is
// reported missing after missing_contact_cycles cycles, a still one never. Registered with the prefix
// `wholebody_fault.` (`ctest -R fault`).
#include <cmath>
#include <limits>

#include "plugin_support.hpp"

namespace stride::wholebody::plugin_test {
namespace {

using core::Controller;
using core::CycleStatus;
using core::RobotState;

TEST(ContactCheck, CornerSpeedIsTheFastestCornerInClosedForm) {
  ContactParameters rectangle;
  rectangle.x_min = -0.1;
  rectangle.x_max = 0.2;
  rectangle.y_min = -0.05;
  rectangle.y_max = 0.05;
  Vector6 twist;
  twist << 0.1, 0.0, 0.0, 0.0, 0.0, 1.0;  // v = 0.1 m/s along x, ω = 1 rad/s about z
  // Corner velocity v + ω × c = (0.1 − c_y, c_x, 0): fastest at (0.2, −0.05): (0.15, 0.2), 0.25 m/s.
  EXPECT_NEAR(soleCornerSpeed(twist, Matrix3::Identity(), rectangle), 0.25, 1e-15);
  // The sole turned 90° about z: the corners are (−c_y, c_x) in the world, fastest (0.2, ±0.05).
  const Matrix3 turned = Eigen::AngleAxisd(M_PI / 2, Vector3::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(soleCornerSpeed(twist, turned, rectangle), std::hypot(0.2, 0.05), 1e-15);
  EXPECT_EQ(soleCornerSpeed(Vector6::Zero(), turned, rectangle), 0.0);
  // Tipping about the sole's x axis at 2 rad/s: the corners at |y| = 0.05 move at 0.1 m/s.
  twist << 0.0, 0.0, 0.0, 2.0, 0.0, 0.0;
  EXPECT_NEAR(soleCornerSpeed(twist, Matrix3::Identity(), rectangle), 0.1, 1e-15);
  twist[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(soleCornerSpeed(twist, Matrix3::Identity(), rectangle)));
}

TEST(ContactCheck, AMissingContactNeedsItsCyclesOfMotionInSupport) {
  const MissingContactParameters p{.speed = 0.2, .cycles = 2};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double speeds[] = {0.3, 0.3, 0.1, 0.3, 0.3, 0.3, 0.2, nan, nan, 0.5};
  const bool support[] = {true, true, true, true, true, true, true, true, true, false};
  const int expected[] = {1, 2, 0, 1, 2, 3, 0, 1, 2, 0};  // 0.2 is not above 0.2; NaN moves; out of support: 0
  int moving = 0;
  for (int k = 0; k < 10; ++k) {
    moving = movingSupportCycles(moving, support[k], speeds[k], p);
    EXPECT_EQ(moving, expected[k]) << "cycle " << k;
    EXPECT_EQ(contactMissing(moving, p), expected[k] >= 2) << "cycle " << k;
  }
  EXPECT_EQ(movingSupportCycles(0, true, 1e9, MissingContactParameters{}), 0);  // speed ∞: never
}

/// The largest corner speed of `sole` at state s, from the oracle model (J_f v).
double cornerSpeed(const RobotState& s, const Contact& sole) {
  const Model& model = hrp2();
  Data data(model);
  forwardKinematics(model, data, s.q, s.v);
  updateFramePlacement(model, data, sole.frame);
  return soleCornerSpeed(frameVelocity(model, data, sole.frame), data.frame_rotation[static_cast<std::size_t>(sole.frame)],
                         sole.parameters);
}

TEST(ContactCheck, AStanceSoleThatMovesIsReportedMissingAndAStillOneNever) {
  Controller c(writeFile("contact_check.xml",
                         standingOnBothSoles(kHrp2, "missing_contact_speed=\"0.2\" missing_contact_cycles=\"2\"")));
  const Model& model = hrp2();
  RobotState still = c.initialState();
  // The right knee bending at 1 rad/s: the right sole swings about it (≈ 0.3 m below), the left one stays.
  RobotState knee = still;
  knee.v[Model::idxV(model.jointIndex("RLEG_JOINT3"))] = 1.0;
  // The whole robot sinking at 0.3 m/s (base velocity, joints still): both soles move at exactly 0.3 m/s.
  RobotState sinking = still;
  sinking.v[2] = -0.3;
  const Contact right = rightSole(model), left = leftSole(model);
  const double knee_speed = cornerSpeed(knee, right);
  ASSERT_GT(knee_speed, 0.2) << "the knee's motion does not move the sole enough to test";
  ASSERT_NEAR(cornerSpeed(knee, left), 0.0, 1e-12);
  ASSERT_NEAR(cornerSpeed(sinking, right), 0.3, 1e-12);
  double t = 0.0;
  auto cycle = [&](const RobotState& s) {
    ASSERT_NE(c.update(s, t).status, CycleStatus::Fallback) << c.lastResult().message;
    t += 0.005;
  };
  for (int k = 0; k < 5; ++k) {
    cycle(still);
    EXPECT_EQ(c.signal("contacts.right_sole_missing")[0], 0.0);
    EXPECT_EQ(c.signal("contacts.left_sole_missing")[0], 0.0);
    EXPECT_NEAR(c.signal("contacts.right_sole_sole_speed")[0], 0.0, 1e-12);
  }
  for (int k = 0; k < 3; ++k) {
    cycle(knee);
    EXPECT_NEAR(c.signal("contacts.right_sole_sole_speed")[0], knee_speed, 1e-9);
    EXPECT_EQ(c.signal("contacts.right_sole_missing")[0], k >= 1 ? 1.0 : 0.0) << "cycle " << k;
    EXPECT_EQ(c.signal("contacts.left_sole_missing")[0], 0.0);
  }
  cycle(still);  // still again: no longer missing
  EXPECT_EQ(c.signal("contacts.right_sole_missing")[0], 0.0);
  for (int k = 0; k < 2; ++k) cycle(sinking);
  EXPECT_EQ(c.signal("contacts.right_sole_missing")[0], 1.0);
  EXPECT_EQ(c.signal("contacts.left_sole_missing")[0], 1.0);
  EXPECT_NEAR(c.signal("contacts.left_sole_sole_speed")[0], 0.3, 1e-9);
  // Only surfaces in support are checked: the right foot lifted, its motion is the swing's.
  c.setParameterText("contacts", "surfaces", "left_sole");
  cycle(knee);
  EXPECT_EQ(c.signal("contacts.right_sole_missing")[0], 0.0);
  EXPECT_EQ(c.signal("contacts.right_sole_sole_speed")[0], 0.0);
  // The tolerance is live: above the knee's speed nothing is missing.
  c.setParameterText("contacts", "surfaces", "both");
  c.setParameterText("contacts", "missing_contact_speed", std::to_string(knee_speed + 0.01));
  for (int k = 0; k < 3; ++k) cycle(knee);
  EXPECT_EQ(c.signal("contacts.right_sole_missing")[0], 0.0);
}

TEST(ContactCheck, BadMissingContactParametersAreLocated) {
  for (const auto& [name, attribute, parameter] : std::vector<std::array<std::string, 3>>{
           {"bad_speed.xml", "missing_contact_speed=\"0\"", "missing_contact_speed"},
           {"bad_speed_sign.xml", "missing_contact_speed=\"-0.1\"", "missing_contact_speed"},
           {"bad_speed_text.xml", "missing_contact_speed=\"fast\"", "missing_contact_speed"},
           {"bad_cycles.xml", "missing_contact_cycles=\"0\"", "missing_contact_cycles"},
           {"bad_cycles_real.xml", "missing_contact_cycles=\"1.5\"", "missing_contact_cycles"}}) {
    expectLocatedLoadError(name, standingOnBothSoles(kHrp2, attribute), parameter);
  }
}

}  // namespace
}  // namespace stride::wholebody::plugin_test
