// The built-in robot component on the HRP-2-like description: frames checked against the URDF, the
// description's default posture as initial state, state-size errors reported as a Fallback, damping safe value.
#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>

#include "test_util.hpp"

using namespace stride::core;
using stride::core::test::writeFile;

namespace {

std::string robotXml(const std::string& frame, const std::string& policy = "last") {
  std::string target;
  for (int i = 0; i < 36; ++i) {
    if (i) target += ' ';
    target += i < 6 ? "0" : "0.5";
  }
  return std::string("<stride>\n  <plugins path=\"") + STRIDE_TEST_PLUGIN_DIR +
         "\"><library name=\"stride_toy\"/></plugins>\n"
         "  <robot description=\"" STRIDE_TEST_ROBOTS_DIR "/hrp2/hrp2.robot.xml\" damping=\"4\"/>\n"
         "  <failure policy=\"" + policy + "\"/>\n"
         "  <hierarchy>\n    <level name=\"a\">\n"
         "      <term name=\"t\" type=\"toy_target\" variable=\"qdd\" frame=\"" + frame + "\" target=\"" + target + "\"/>\n"
         "    </level>\n  </hierarchy>\n</stride>\n";
}

}  // namespace

TEST(RobotModel, LoadsTheDescriptionAndStartsInItsDefaultPosture) {
  Controller c(writeFile("hrp2.xml", robotXml("r_hand")));
  ASSERT_NE(c.robot(), nullptr);
  EXPECT_EQ(c.robot()->nq(), 37);
  EXPECT_EQ(c.robot()->nv(), 36);
  const RobotState s = c.initialState();
  EXPECT_NEAR(s.q[2], 0.648702, 1e-12);  // half-sitting base height of the description
  EXPECT_EQ(s.v, Eigen::VectorXd::Zero(36));
  const auto& r = c.update(s, 0.0);
  ASSERT_EQ(r.status, CycleStatus::Solved) << r.message;
  EXPECT_NEAR(c.value("qdd")[10], 0.5, 1e-12);
  EXPECT_EQ(c.variables()[0].size, 36);
}

TEST(RobotModel, FrameParametersAreCheckedAgainstTheUrdf) {
  try {
    Controller c(writeFile("hrp2_bad_frame.xml", robotXml("r_hnad")));
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.kind(), ConfigErrorKind::UnknownFrame);
    EXPECT_EQ(e.where().line, 7);
    EXPECT_NE(std::string(e.what()).find("r_hand"), std::string::npos) << e.what();  // the list of frames
  }
}

TEST(RobotModel, WrongStateSizeIsAFallbackWithTheReason) {
  Controller c(writeFile("hrp2_safe.xml", robotXml("r_hand", "safe")));
  RobotState s = c.initialState();
  s.v.setConstant(0.1);
  RobotState bad = s;
  bad.q.conservativeResize(30);
  const auto& r = c.update(bad, 0.0);
  EXPECT_EQ(r.status, CycleStatus::Fallback);
  EXPECT_NE(std::string(r.message).find("expected nq = 37"), std::string::npos) << r.message;
  const auto& ok = c.update(s, 0.005);
  EXPECT_EQ(ok.status, CycleStatus::Solved) << ok.message;
}

TEST(RobotModel, ComputesTheModelTermsOfTheState) {
  Controller c(writeFile("hrp2_frames.xml", robotXml("r_hand")));
  const auto& robot = c.component<RobotModel>("robot");
  EXPECT_TRUE(robot.hasFrame("l_sole"));
  EXPECT_FALSE(robot.hasFrame("no_such_frame"));
  c.update(c.initialState(), 0.0);
  // robots/hrp2/README.md: half-sitting CoM at (0.0096, 0, 0.8145), total mass 58 kg.
  EXPECT_NEAR(robot.data().com.x(), 0.0096, 5e-4);
  EXPECT_NEAR(robot.data().com.y(), 0.0, 1e-9);
  EXPECT_NEAR(robot.data().com.z(), 0.8145, 5e-4);
  EXPECT_NEAR(robot.data().mass, 58.0, 1e-9);
  // At rest, the bias of the equations of motion is gravity alone: h_z of the base = m g.
  EXPECT_NEAR(robot.data().h[2], 58.0 * 9.81, 1e-6);
  EXPECT_THROW(c.component<RobotModel>("blocks"), ConfigError);
}
