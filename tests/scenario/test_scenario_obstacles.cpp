// <obstacles> in scenario files: the shipped reach_around_obstacle.xml parses to its pole, the obstacles'
// text reaches the controller through a t = 0 timeline entry, mistakes are located.
#include <stride/sim/scenario.hpp>
#include <stride/testing/scratch_file.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using stride::sim::loadScenario;
using stride::sim::ScenarioError;
using stride::sim::SimGeometry;

std::string errorOf(const std::string& name, const std::string& text) {
  const std::string p = stride::testing::writeScratchFile(name, text);
  try {
    loadScenario(p);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << name << " was accepted";
  return "";
}

TEST(ScenarioObstacles, ShippedPole) {
  const auto sc = loadScenario(std::string(STRIDE_SCENARIO_DIR) + "/reach_around_obstacle.xml");
  ASSERT_EQ(sc.obstacles.size(), 1u);
  const SimGeometry& pole = sc.obstacles[0];
  EXPECT_EQ(pole.kind, SimGeometry::Kind::Capsule);
  EXPECT_LT((pole.size - Eigen::Vector3d(0.05, 1.6, 0.0)).norm(), 1e-15);
  EXPECT_LT((pole.pose.translation() - Eigen::Vector3d(0.55, -0.30, 0.8)).norm(), 1e-15);
  EXPECT_LT((pole.pose.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  bool given = false;
  for (const auto& t : sc.timeline)
    if (t.object == "collision" && t.parameter == "obstacles") {
      given = true;
      EXPECT_EQ(t.time, 0.0);
      EXPECT_EQ(t.value.rfind("capsule 0.55", 0), 0u) << t.value;
    }
  EXPECT_TRUE(given);
}

TEST(ScenarioObstacles, MistakesAreLocated) {
  const std::string head =
      "<?xml version=\"1.0\"?>\n<scenario>\n  <controller hierarchy=\"h.xml\"/>\n  <simulation duration=\"1\"/>\n"
      "  <obstacles>\n";
  const std::string tail = "  </obstacles>\n</scenario>\n";
  EXPECT_NE(errorOf("cone.xml", head + "    <cone center=\"0 0 0\"/>\n" + tail).find("cone.xml:6: <cone>: unknown element"),
            std::string::npos);
  EXPECT_NE(errorOf("box.xml", head + "    <box center=\"0 0 0\" size=\"1 0 1\"/>\n" + tail)
                .find("box.xml:6: <box>: attribute 'size': expected three lengths > 0"),
            std::string::npos);
  EXPECT_NE(errorOf("radius.xml", head + "    <capsule a=\"0 0 0\" b=\"0 0 1\" radius=\"-1\"/>\n" + tail)
                .find("radius.xml:6: <capsule>: attribute 'radius': expected a value > 0"),
            std::string::npos);
  EXPECT_NE(errorOf("target.xml",
                    "<?xml version=\"1.0\"?>\n<scenario>\n  <controller hierarchy=\"h.xml\"/>\n  <simulation duration=\"1\"/>\n"
                    "  <obstacles target=\"collision\">\n" + tail)
                .find("target.xml:5: <obstacles>: attribute 'target': expected object.parameter"),
            std::string::npos);
}

}  // namespace
