// Scenario files: the shipped ones parse to what they say; every kind of mistake is reported with the
// file, the line and what was expected.
#include <stride/sim/scenario.hpp>
#include <stride/testing/scratch_file.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using stride::sim::loadScenario;
using stride::sim::ScenarioError;

std::string writeTemp(const std::string& name, const std::string& text) {
  return stride::testing::writeScratchFile(name, text);
}

/// Loads `text` and returns the error message (fails the test if it loads).
std::string errorOf(const std::string& name, const std::string& text) {
  const std::string path = writeTemp(name, text);
  try {
    loadScenario(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << name << " was accepted";
  return "";
}

const char* kHead = "<?xml version=\"1.0\"?>\n<scenario>\n";  // the element on line 2

TEST(ScenarioParse, ShippedReachPushMatchesThePaper) {
  const auto sc = loadScenario(std::string(STRIDE_SCENARIO_DIR) + "/reach_push.xml");
  EXPECT_EQ(sc.name, "reach_push");
  EXPECT_EQ(sc.engine, stride::sim::EngineKind::Ode);
  EXPECT_DOUBLE_EQ(sc.duration, 15.0);
  EXPECT_DOUBLE_EQ(sc.control_period, 0.005);
  EXPECT_EQ(fs::path(sc.hierarchy).filename(), "hrp2_walking.xml");
  ASSERT_EQ(sc.timeline.size(), 5u);
  // The schedule starts at 0.2 s (0.4 s of standing before the first lift-off, the authors' timing).
  EXPECT_EQ(sc.timeline[0].object, "schedule");
  EXPECT_EQ(sc.timeline[0].parameter, "start_time");
  EXPECT_EQ(sc.timeline[0].value, "0.2");
  EXPECT_DOUBLE_EQ(sc.timeline[2].time, 4.6);
  EXPECT_DOUBLE_EQ(sc.timeline[3].time, 6.25);
  EXPECT_DOUBLE_EQ(sc.timeline[4].time, 8.0);
  EXPECT_EQ(sc.timeline[1].value, "1.2 -0.85 0.9");
  EXPECT_EQ(sc.outputs.footstep_plan, "preview.planned_footsteps");
  EXPECT_EQ(sc.outputs.plan_feet, (std::vector<std::string>{"l_sole", "r_sole"}));
  ASSERT_EQ(sc.pushes.size(), 2u);
  EXPECT_DOUBLE_EQ(sc.pushes[0].time, 2.5);
  EXPECT_EQ(sc.pushes[0].impulse, Eigen::Vector3d(0, 15, 0));
  // In ODE the impact is a single-step impulse: duration = the 1 ms simulation step.
  EXPECT_DOUBLE_EQ(sc.sim_step, 0.001);
  EXPECT_DOUBLE_EQ(sc.pushes[0].duration, sc.sim_step);
  EXPECT_DOUBLE_EQ(sc.pushes[1].duration, sc.sim_step);
  EXPECT_EQ(sc.pushes[1].impulse, Eigen::Vector3d(-15, 0, 0));
  EXPECT_EQ(sc.pushes[1].body, "torso");
}

TEST(ScenarioParse, DefaultsAndRelativePaths) {
  const std::string path = writeTemp("defaults.xml", std::string(kHead) +
                                                         "  <controller hierarchy=\"h.xml\"/>\n"
                                                         "  <simulation duration=\"2\"/>\n</scenario>\n");
  const auto sc = loadScenario(path);
  EXPECT_EQ(sc.name, "defaults");
  EXPECT_EQ(sc.engine, stride::sim::EngineKind::Ode);
  EXPECT_DOUBLE_EQ(sc.control_period, 0.005);
  EXPECT_DOUBLE_EQ(sc.sim_step, 0.001);
  EXPECT_EQ(sc.hierarchy, (fs::path(path).parent_path() / "h.xml").string());
  EXPECT_EQ(sc.robot, "robot");
  EXPECT_EQ(sc.torque_output, "dynamics.tau");
  EXPECT_TRUE(sc.pushes.empty());
}

// A saved live session reads its hierarchies' includes from copies: <include file copy> in <controller> and
// <reload>, paths relative to the scenario; any other child, or a missing attribute, is located.
TEST(ScenarioParse, IncludeCopiesOfTheControllerAndOfAReload) {
  const std::string path = writeTemp("includes.xml", std::string(kHead) +
                                     "  <controller hierarchy=\"h0.xml\" as=\"cfg/top.xml\">\n"
                                     "    <include file=\"cfg/parts.xml\" copy=\"h0.include_1.xml\"/>\n"
                                     "  </controller>\n"
                                     "  <simulation duration=\"2\"/>\n"
                                     "  <timeline><reload time=\"1\" hierarchy=\"r1.xml\" as=\"cfg/top.xml\">\n"
                                     "    <include file=\"cfg/parts.xml\" copy=\"r1.include_1.xml\"/>\n"
                                     "    <include file=\"cfg/more.xml\" copy=\"r1.include_2.xml\"/>\n"
                                     "  </reload></timeline>\n</scenario>\n");
  const auto sc = loadScenario(path);
  const fs::path dir = fs::path(path).parent_path();
  ASSERT_EQ(sc.hierarchy_includes.size(), 1u);
  EXPECT_EQ(sc.hierarchy_includes[0].file, (dir / "cfg/parts.xml").string());
  EXPECT_EQ(sc.hierarchy_includes[0].copy, (dir / "h0.include_1.xml").string());
  ASSERT_EQ(sc.reloads.size(), 1u);
  ASSERT_EQ(sc.reloads[0].includes.size(), 2u);
  EXPECT_EQ(sc.reloads[0].includes[1].copy, (dir / "r1.include_2.xml").string());
  auto m = errorOf("include_child.xml", std::string(kHead) + "  <controller hierarchy=\"h.xml\">\n    <inclde file=\"a\" copy=\"b\"/>\n"
                                        "  </controller>\n  <simulation duration=\"1\"/>\n</scenario>\n");
  EXPECT_NE(m.find("include_child.xml:4: <inclde>: unknown element; expected <include file=\"...\" copy=\"...\">"), std::string::npos) << m;
  m = errorOf("include_attr.xml", std::string(kHead) + "  <controller hierarchy=\"h.xml\">\n    <include file=\"a\"/>\n"
                                  "  </controller>\n  <simulation duration=\"1\"/>\n</scenario>\n");
  EXPECT_NE(m.find("include_attr.xml:4: <include>"), std::string::npos) << m;
  EXPECT_NE(m.find("copy"), std::string::npos) << m;
}

TEST(ScenarioParse, SyntaxErrorNamesTheLine) {
  const auto m = errorOf("syntax.xml", std::string(kHead) + "  <controller hierarchy=\"h.xml\">\n</scenario>\n");
  EXPECT_NE(m.find("syntax.xml:"), std::string::npos) << m;
  EXPECT_NE(m.find("syntax error"), std::string::npos) << m;
}

TEST(ScenarioParse, UnknownElementAndAttribute) {
  auto m = errorOf("elem.xml", std::string(kHead) + "  <controller hierarchy=\"h.xml\"/>\n  <simulaton duration=\"1\"/>\n</scenario>\n");
  EXPECT_NE(m.find("elem.xml:4: <simulaton>: unknown element"), std::string::npos) << m;
  m = errorOf("attr.xml", std::string(kHead) + "  <controller hierarchy=\"h.xml\" robt=\"r\"/>\n  <simulation duration=\"1\"/>\n</scenario>\n");
  EXPECT_NE(m.find("attr.xml:3: <controller>: unknown attribute 'robt'"), std::string::npos) << m;
  EXPECT_NE(m.find("robot"), std::string::npos) << m;  // lists the expected ones
}

TEST(ScenarioParse, BadValues) {
  auto m = errorOf("num.xml", std::string(kHead) + "  <controller hierarchy=\"h.xml\"/>\n  <simulation duration=\"ten\"/>\n</scenario>\n");
  EXPECT_NE(m.find("num.xml:4: <simulation>: attribute 'duration': expected a finite number, got 'ten'"), std::string::npos) << m;
  m = errorOf("engine.xml", std::string(kHead) + "  <controller hierarchy=\"h.xml\"/>\n  <simulation engine=\"mujoco\" duration=\"1\"/>\n</scenario>\n");
  EXPECT_NE(m.find("engine.xml:4: <simulation>: attribute 'engine'"), std::string::npos) << m;
  EXPECT_NE(m.find("ode or ideal"), std::string::npos) << m;
  m = errorOf("period.xml", std::string(kHead) + "  <controller hierarchy=\"h.xml\"/>\n  <simulation duration=\"1\" period=\"0.0025\"/>\n</scenario>\n");
  EXPECT_NE(m.find("period.xml:4: <simulation>: attribute 'period': expected a whole multiple"), std::string::npos) << m;
  m = errorOf("neg.xml", std::string(kHead) + "  <controller hierarchy=\"h.xml\"/>\n  <simulation duration=\"-1\"/>\n</scenario>\n");
  EXPECT_NE(m.find("neg.xml:4:"), std::string::npos) << m;
  EXPECT_NE(m.find("> 0"), std::string::npos) << m;
  m = errorOf("push.xml", std::string(kHead) +
                              "  <controller hierarchy=\"h.xml\"/>\n  <simulation duration=\"1\"/>\n  <pushes>\n"
                              "    <push time=\"0.5\" body=\"torso\" impulse=\"0 15\"/>\n  </pushes>\n</scenario>\n");
  EXPECT_NE(m.find("push.xml:6: <push>: attribute 'impulse': expected three numbers, got '0 15'"), std::string::npos) << m;
  m = errorOf("set.xml", std::string(kHead) +
                             "  <controller hierarchy=\"h.xml\"/>\n  <simulation duration=\"1\"/>\n  <timeline>\n"
                             "    <set time=\"1\" object=\"hand\" value=\"1 2 3\"/>\n  </timeline>\n</scenario>\n");
  EXPECT_NE(m.find("set.xml:6: <set>: missing attribute 'parameter'"), std::string::npos) << m;
  m = errorOf("planfeet.xml", std::string(kHead) +
                                  "  <controller hierarchy=\"h.xml\"/>\n  <simulation duration=\"1\"/>\n"
                                  "  <outputs feet=\"r_sole l_sole\" footstep_plan=\"preview.planned_footsteps\" "
                                  "plan_feet=\"l_sole r_foot\"/>\n</scenario>\n");
  EXPECT_NE(m.find("planfeet.xml:5: <outputs>: attribute 'plan_feet': frame 'r_foot' is not one of 'feet'"),
            std::string::npos) << m;
}

// Found by fuzzing (tests/fuzz/regressions/scenario): "0.1e308.30 1.6" read as the three numbers 1e307, .30
// and 1.6, and a capsule from the origin to there got an infinite length and a NaN orientation.
TEST(ScenarioParse, VectorsAreWholeNumbersAndShapesStayFinite) {
  const std::string head = std::string(kHead) + "  <controller hierarchy=\"h.xml\"/>\n  <simulation duration=\"1\"/>\n";
  auto m = errorOf("glued.xml", head + "  <pushes>\n    <push time=\"0.5\" body=\"torso\" impulse=\"1.5.3 2\"/>\n"
                                       "  </pushes>\n</scenario>\n");
  EXPECT_NE(m.find("glued.xml:6: <push>: attribute 'impulse': expected three numbers, got '1.5.3 2'"), std::string::npos) << m;
  m = errorOf("four.xml", head + "  <pushes>\n    <push time=\"0.5\" body=\"torso\" impulse=\"1 2 3 4\"/>\n"
                                 "  </pushes>\n</scenario>\n");
  EXPECT_NE(m.find("four.xml:6: <push>: attribute 'impulse': expected three numbers"), std::string::npos) << m;
  m = errorOf("far.xml", head + "  <obstacles>\n    <capsule a=\"0 0 0\" b=\"1e307 -1e307 1e307\" radius=\"0.05\"/>\n"
                                "  </obstacles>\n</scenario>\n");
  EXPECT_NE(m.find("far.xml:6: <capsule>: the shape's size or pose is not finite"), std::string::npos) << m;
}

TEST(ScenarioParse, MissingAndRepeatedElements) {
  auto m = errorOf("nocontroller.xml", std::string(kHead) + "  <simulation duration=\"1\"/>\n</scenario>\n");
  EXPECT_NE(m.find("nocontroller.xml:2: <scenario>: missing element <controller"), std::string::npos) << m;
  m = errorOf("twice.xml", std::string(kHead) + "  <controller hierarchy=\"h.xml\"/>\n  <simulation duration=\"1\"/>\n"
                                                "  <simulation duration=\"2\"/>\n</scenario>\n");
  EXPECT_NE(m.find("twice.xml:5: <simulation>: given twice"), std::string::npos) << m;
  m = errorOf("root.xml", "<?xml version=\"1.0\"?>\n<stride/>\n");
  EXPECT_NE(m.find("root.xml:2: <stride>: the root element must be <scenario>"), std::string::npos) << m;
  try {
    loadScenario("/nonexistent/none.xml");
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/none.xml"), std::string::npos);
  }
}

}  // namespace
