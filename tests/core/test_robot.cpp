// The built-in robot component on the HRP-2-like description: frames checked against the URDF, the
// description's default posture as initial state, state-size errors reported as a Fallback, damping safe value.
#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/model/configuration.hpp>
#include <stride/model/urdf.hpp>

#include "test_util.hpp"

using namespace stride::core;
using stride::core::test::writeFile;

namespace {

std::string robotXml(const std::string& frame, const std::string& policy = "last", const std::string& extra = "") {
  std::string target;
  for (int i = 0; i < 36; ++i) {
    if (i) target += ' ';
    target += i < 6 ? "0" : "0.5";
  }
  return std::string("<stride>\n  <plugins path=\"") + STRIDE_TEST_PLUGIN_DIR +
         "\"><library name=\"stride_toy\"/></plugins>\n"
         "  <robot description=\"" STRIDE_TEST_ROBOTS_DIR "/hrp2/hrp2.robot.xml\" damping=\"4\"/>\n"
         "  <failure policy=\"" + policy + "\"/>\n" + extra +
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
    EXPECT_NE(std::string(e.what()).find("; did you mean 'r_hand'?"), std::string::npos) << e.what();
  }
}

TEST(RobotModel, AFrameAPluginAsksForByNameGetsAHint) {
  Controller c(writeFile("hrp2_use_frame.xml", robotXml("r_hand")));
  auto& robot = const_cast<RobotModel&>(c.component<RobotModel>("robot"));
  try {
    robot.useFrame("l_soel");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.kind(), ConfigErrorKind::UnknownFrame);
    EXPECT_NE(std::string(e.what()).find("robot 'robot' has no frame 'l_soel'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("; did you mean 'l_sole'?"), std::string::npos) << e.what();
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

// ---- latency compensation (<latency periods>) ----------------------------------------------------------

namespace {

/// The hierarchy above, told that its commands act `periods` control periods late (line 4).
std::string latencyXml(const std::string& periods) {
  return robotXml("r_hand", "last", "  <latency periods=\"" + periods + "\"/>\n");
}

}  // namespace

TEST(RobotModelLatency, TheFirstCycleSeesTheMeasuredState) {
  Controller c(writeFile("hrp2_latency_first.xml", latencyXml("2")));
  RobotState s = c.initialState();
  s.v.setConstant(0.1);
  c.update(s, 0.0);
  const auto& robot = c.component<RobotModel>("robot");
  EXPECT_EQ(robot.state().q, s.q);
  EXPECT_EQ(robot.state().v, s.v);
}

/// The toy target commands q̈ = 0 on the base and 0.5 on every joint. Two periods ahead, before a second
/// command was given, both periods execute the first one: for the joints the closed form of a constant
/// acceleration, q + 2T v + ½ q̈ (2T)², v + 2T q̈; the base, at rest, stays.
TEST(RobotModelLatency, TheControllerPlansForTheStatePredictedUnderItsCommands) {
  Controller c(writeFile("hrp2_latency.xml", latencyXml("2")));
  RobotState s = c.initialState();
  s.v.tail(30).setConstant(0.1);
  const double T = 0.005;
  c.update(s, 0.0);
  ASSERT_NEAR(c.value("qdd")[10], 0.5, 1e-12);
  const auto& r = c.update(s, T);
  ASSERT_EQ(r.status, CycleStatus::Solved) << r.message;
  EXPECT_DOUBLE_EQ(r.time, T);  // the result keeps the measured instant
  const auto& robot = c.component<RobotModel>("robot");
  const RobotState& p = robot.state();
  for (int j = 7; j < 37; ++j) EXPECT_NEAR(p.q[j], s.q[j] + 2 * T * 0.1 + 0.5 * 0.5 * (2 * T) * (2 * T), 1e-14) << j;
  for (int j = 6; j < 36; ++j) EXPECT_NEAR(p.v[j], 0.1 + 2 * T * 0.5, 1e-14) << j;
  EXPECT_LT((p.q.head(7) - s.q.head(7)).norm(), 1e-15);
  EXPECT_LT(p.v.head(6).norm(), 1e-15);
}

/// Once commands were given every cycle, period i ahead executes the command of `periods − i` cycles ago:
/// with a different command each cycle the prediction is the sum over them, checked against the model's own
/// integrate() step by step.
TEST(RobotModelLatency, EachPeriodAheadExecutesTheCommandGivenThatManyCyclesBefore) {
  Controller c(writeFile("hrp2_latency_order.xml", latencyXml("2")));
  const RobotState s = c.initialState();
  const double T = 0.005;
  std::vector<Eigen::VectorXd> given;
  const char* targets[] = {"0.5", "-0.25", "1.0"};
  for (int k = 0; k < 3; ++k) {
    std::string target;
    for (int i = 0; i < 36; ++i) target += std::string(i ? " " : "") + (i < 6 ? "0.1" : targets[k]);
    c.setParameterText("t", "target", target);
    c.update(s, k * T);
    given.emplace_back(c.value("qdd"));
  }
  // Cycle 2 planned for the state two periods on: commands 0 then 1 executed over them.
  const auto& robot = c.component<RobotModel>("robot");
  Eigen::VectorXd q = s.q, v = s.v;
  for (int k = 0; k < 2; ++k) {
    q = stride::integrate(robot.model(), q, T * v + 0.5 * T * T * given[static_cast<std::size_t>(k)], 1.0);
    v += T * given[static_cast<std::size_t>(k)];
  }
  EXPECT_LT((robot.state().q - q).norm(), 1e-14);
  EXPECT_LT((robot.state().v - v).norm(), 1e-14);
  EXPECT_GT((robot.state().q - s.q).norm(), 1e-6);  // it did move
}

TEST(RobotModelLatency, PeriodsOutsideZeroToEightAreRefusedWithTheLine) {
  for (const std::string bad : {"-1", "9", "one"}) {
    try {
      Controller c(writeFile("hrp2_latency_bad.xml", latencyXml(bad)));
      ADD_FAILURE() << "no error for periods=" << bad;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.where().line, 5) << e.what();
      EXPECT_NE(std::string(e.what()).find("periods"), std::string::npos) << e.what();
    }
  }
}

namespace {
/// The message the robot description at `file` with `body` inside <robot_description> gives when read and
/// checked against HRP-2 ("" if none).
std::string descriptionError(const std::string& file, const std::string& body) {
  static const stride::Model model = stride::loadUrdf(STRIDE_TEST_ROBOTS_DIR "/hrp2/hrp2.urdf");
  const std::string path = writeFile(file, "<?xml version=\"1.0\"?>\n<robot_description>\n" + body + "\n</robot_description>\n");
  try {
    const RobotDescription d = readRobotDescription(path);
    checkAgainst(d, model);
    for (const auto& p : d.postures) postureConfiguration(p, model);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

// Written with the robot description's fuzz target (tests/fuzz): a joint angle that is not a number read as 0,
// and a posture without a name was accepted.
TEST(RobotDescription, PostureValuesAreCheckedWithTheirLine) {
  std::string m = descriptionError("q.robot.xml", "  <posture name=\"p\"><joint name=\"RLEG_JOINT3\" q=\"abc\"/></posture>");
  EXPECT_NE(m.find("q.robot.xml:3: <joint>: attribute 'q': expected a finite number, got 'abc'"), std::string::npos) << m;
  m = descriptionError("inf.robot.xml", "  <posture name=\"p\"><joint name=\"RLEG_JOINT3\" q=\"inf\"/></posture>");
  EXPECT_NE(m.find("expected a finite number, got 'inf'"), std::string::npos) << m;
  m = descriptionError("noname.robot.xml", "  <posture><joint name=\"RLEG_JOINT3\" q=\"0.1\"/></posture>");
  EXPECT_NE(m.find("noname.robot.xml:3: <posture>: needs the attribute name=\"...\""), std::string::npos) << m;
  m = descriptionError("noq.robot.xml", "  <posture name=\"p\"><joint name=\"LLEG_JOINT3\"/></posture>");
  EXPECT_NE(m.find("noq.robot.xml:3: <joint>: needs the attribute q=\"...\""), std::string::npos) << m;
  m = descriptionError("nojoint.robot.xml", "  <posture name=\"p\">\n<joint name=\"LLEG_JOINT33\" q=\"1\"/></posture>");
  EXPECT_NE(m.find("nojoint.robot.xml:4: <joint>: posture 'p' names the joint 'LLEG_JOINT33', which the URDF does not have"),
            std::string::npos) << m;
  EXPECT_NE(m.find("LLEG_JOINT3"), std::string::npos) << "did-you-mean hint: " << m;
  EXPECT_EQ(descriptionError("ok.robot.xml", "  <posture name=\"p\"><joint name=\"RLEG_JOINT3\" q=\"0.1\"/></posture>"), "");
}

// One reader, one policy: what the format does not have is refused at its line, never skipped.
TEST(RobotDescription, UnknownElementsAttributesAndDuplicatesAreErrors) {
  std::string m = descriptionError("typo.robot.xml", "  <posturee name=\"p\"/>");
  EXPECT_NE(m.find("typo.robot.xml:3: <posturee>: is not an element of <robot_description>"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'posture'"), std::string::npos) << m;
  m = descriptionError("attr.robot.xml", "  <contacts><surface name=\"s\" frame=\"r_sole\" lnk=\"RLEG_LINK5\">"
                                         "<rectangle x_min=\"-1\" x_max=\"1\" y_min=\"-1\" y_max=\"1\"/></surface></contacts>");
  EXPECT_NE(m.find("attr.robot.xml:3: <surface>: has no attribute 'lnk'"), std::string::npos) << m;
  m = descriptionError("twice.robot.xml", "  <posture name=\"p\"/>\n  <posture name=\"p\"/>");
  EXPECT_NE(m.find("twice.robot.xml:4: <posture>: 'p' is given twice"), std::string::npos) << m;
  m = descriptionError("defaults.robot.xml", "  <posture name=\"a\" default=\"true\"/>\n  <posture name=\"b\" default=\"true\"/>");
  EXPECT_NE(m.find("defaults.robot.xml:4: <posture>: a second posture marked default=\"true\" (the first is at line 3)"),
            std::string::npos) << m;
  m = descriptionError("rect.robot.xml", "  <contacts><surface name=\"s\" frame=\"r_sole\">\n"
                                         "<rectangle x_min=\"1\" x_max=\"-1\" y_min=\"-1\" y_max=\"1\"/></surface></contacts>");
  EXPECT_NE(m.find("rect.robot.xml:4: <rectangle>: needs x_min < x_max and y_min < y_max"), std::string::npos) << m;
  m = descriptionError("frame.robot.xml", "  <frames>\n<hand side=\"right\" frame=\"r_hnd\"/></frames>");
  EXPECT_NE(m.find("frame.robot.xml:4: <hand>: the URDF has no frame 'r_hnd'"), std::string::npos) << m;
  EXPECT_NE(m.find("r_hand"), std::string::npos) << "did-you-mean hint: " << m;
  m = descriptionError("link.robot.xml", "  <contacts><surface name=\"s\" frame=\"r_sole\" link=\"r_sole\">"
                                         "<rectangle x_min=\"-1\" x_max=\"1\" y_min=\"-1\" y_max=\"1\"/></surface></contacts>");
  EXPECT_NE(m.find("link.robot.xml:3: <surface>: the URDF has no moving link 'r_sole'"), std::string::npos) << m;
  m = descriptionError("axis.robot.xml", "  <frames><camera name=\"c\" frame=\"gaze\" optical_axis=\"w\"/></frames>");
  EXPECT_NE(m.find("axis.robot.xml:3: <camera>: attribute 'optical_axis': expected x, y, z, -x, -y or -z, got 'w'"),
            std::string::npos) << m;
  m = descriptionError("quat.robot.xml", "  <posture name=\"p\"><base xyz=\"0 0 1\" quaternion_xyzw=\"0 0 0 2\"/></posture>");
  EXPECT_NE(m.find("quat.robot.xml:3: <base>: attribute 'quaternion_xyzw': expected a unit quaternion"), std::string::npos) << m;
  m = descriptionError("xyz.robot.xml", "  <posture name=\"p\"><base xyz=\"0 0\"/></posture>");
  EXPECT_NE(m.find("xyz.robot.xml:3: <base>: attribute 'xyz': expected 3 finite numbers, got '0 0'"), std::string::npos) << m;
  m = descriptionError("xyz4.robot.xml", "  <posture name=\"p\"><base xyz=\"0 0 1 2\"/></posture>");
  EXPECT_NE(m.find("expected 3 finite numbers, got '0 0 1 2'"), std::string::npos) << m;
}

// The shipped description read by the one reader: every entry, its values, and its frames on the model.
TEST(RobotDescription, TheShippedHrp2DescriptionReadsWhole) {
  const RobotDescription d = readRobotDescription(STRIDE_TEST_ROBOTS_DIR "/hrp2/hrp2.robot.xml");
  EXPECT_EQ(d.name, "hrp2");
  EXPECT_NE(d.urdf.find("robots/hrp2/hrp2.urdf"), std::string::npos) << d.urdf;
  ASSERT_EQ(d.surfaces.size(), 2u);
  const DescriptionSurface* right = d.surfaceOnFrame("r_sole");
  ASSERT_NE(right, nullptr);
  EXPECT_EQ(right->name, "right_sole");
  EXPECT_EQ(right->link, "RLEG_LINK5");
  EXPECT_DOUBLE_EQ(right->x_min, -0.100);
  EXPECT_DOUBLE_EQ(right->y_max, 0.056);
  ASSERT_EQ(right->corners.size(), 4u);
  EXPECT_EQ(right->corners[0].collision, "r_sole_corner_fr");
  EXPECT_EQ(right->corners[0].xyz, Eigen::Vector3d(0.130, -0.075, 0));
  EXPECT_EQ(d.frames.size(), 7u);
  ASSERT_NE(d.defaultPosture(), nullptr);
  EXPECT_EQ(d.defaultPosture()->name, "half_sitting");
  EXPECT_EQ(d.defaultPosture()->joints.size(), 30u);
  ASSERT_TRUE(d.com_height.has_value());
  ASSERT_TRUE(d.contact_friction.has_value());
  const stride::Model model = stride::loadUrdf(d.urdf);
  EXPECT_NO_THROW(checkAgainst(d, model));
  const Eigen::VectorXd q = postureConfiguration(*d.defaultPosture(), model);
  EXPECT_DOUBLE_EQ(q[2], 0.648702);
  EXPECT_DOUBLE_EQ(q[stride::Model::idxQ(model.jointIndex("RLEG_JOINT3"))], 0.872665);
}
