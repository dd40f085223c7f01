// footstep_anchor through the Controller: its rows against the library's footstep maps (rebuilt from the same
// inputs), the anchor it takes when none is given, a live change of it, and a malformed one.
#include "plugin_fixture.hpp"

#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/walking/preview.hpp>

#include <gtest/gtest.h>

namespace sc = stride::core;
namespace sw = stride::walking;

namespace {

/// The walking plugin alone with the anchor on a level of its own, after the objectives.
std::string anchorXml(const std::string& attributes) {
  std::string xml = sw::testing::previewOnlyXml();
  const std::string end = "    </level>\n  </hierarchy>";
  xml.replace(xml.rfind(end), end.size(),
              "    </level>\n    <level name=\"anchor\">\n      <term name=\"anchor\" type=\"footstep_anchor\" " +
                  attributes + "/>\n    </level>\n  </hierarchy>");
  return xml;
}

int offsetOf(const sc::Controller& c, const std::string& block) {
  for (const auto& v : c.variables())
    if (v.name == block) return v.offset;
  return -1;
}

Eigen::Vector2d solesMidpoint(const sc::RobotModel& robot) {
  const auto& d = robot.data();
  const auto& m = robot.model();
  return 0.5 * (d.frame_translation[m.frameId("l_sole")].head<2>() + d.frame_translation[m.frameId("r_sole")].head<2>());
}

/// The anchor level (the last) is ½ (A_j + A_{j−1}) Δp̂ = a − ½ (b_j + b_{j−1}), j = 1..K, with A, b the
/// library's world footstep maps; nothing on the other blocks.
void expectAnchorRows(const sc::Controller& c, const sw::PointMassPreview& p, const Eigen::Vector2d& a) {
  const auto& L = c.hierarchy().levels.back();
  const int K = p.steps(), fs = offsetOf(c, "footsteps"), first = p.stepColumn(1);
  ASSERT_EQ(L.rows, 2 * K);
  for (int j = 1; j <= K; ++j) {
    const Eigen::MatrixXd A = 0.5 * (p.footstepMatrix(j) + p.footstepMatrix(j - 1)).middleCols(first, 2 * K);
    const Eigen::Vector2d rhs = a - 0.5 * (p.footstepOffset(j) + p.footstepOffset(j - 1));
    const int r = 2 * (j - 1);
    EXPECT_LT((L.A.block(r, fs, 2, 2 * K) - A).norm(), 1e-12) << "footstep " << j;
    EXPECT_LT((L.lb.segment<2>(r) - rhs).norm(), 1e-12) << "footstep " << j;
    EXPECT_LT((L.ub.segment<2>(r) - L.lb.segment<2>(r)).norm(), 1e-15);
    EXPECT_LT(L.A.row(r).head(fs).norm() + L.A.row(r + 1).head(fs).norm(), 1e-15) << "only footsteps";
  }
  EXPECT_GT(L.A.topRows(2 * K).norm(), 0.5);  // the rows do depend on the footsteps
}

class FootstepAnchor : public ::testing::TestWithParam<double> {};

TEST_P(FootstepAnchor, RowsAreTheMidpointsOfTheLibraryFootsteps) {
  const double t = GetParam();
  sc::Controller c(sw::testing::writeConfig("anchor.xml", anchorXml("position=\"0.03 -0.02\"")));
  c.assemble(c.initialState(), t);
  const sw::testing::Oracle o(c.component<sc::RobotModel>("robot"), t);
  ASSERT_GE(o.preview.steps(), 1);
  expectAnchorRows(c, o.preview, Eigen::Vector2d(0.03, -0.02));
}

INSTANTIATE_TEST_SUITE_P(Phases, FootstepAnchor, ::testing::Values(0.0, 0.5, 0.85), [](const auto& info) {
  return std::string(info.param == 0.0 ? "InitialDouble" : info.param == 0.5 ? "SingleSupport" : "SingleSupportLate");
});

TEST(FootstepAnchorDefault, IsTheSolesMidpointWhenItBecomesActive) {
  sc::Controller c(sw::testing::writeConfig("anchor_default.xml", anchorXml("")));
  const sc::RobotState s = c.initialState();
  c.update(s, 0.0);
  const Eigen::Vector2d mid = solesMidpoint(c.component<sc::RobotModel>("robot"));
  EXPECT_LT((c.signal("anchor.anchor") - mid).norm(), 1e-12);
  const sw::testing::Oracle o(c.component<sc::RobotModel>("robot"), 0.0);
  expectAnchorRows(c, o.preview, mid);
}

TEST(FootstepAnchorDefault, ALiveChangeMovesItAndEmptyingItTakesTheSolesAgain) {
  sc::Controller c(sw::testing::writeConfig("anchor_live.xml", anchorXml("")));
  const sc::RobotState s = c.initialState();
  c.update(s, 0.0);
  c.setParameterText("anchor", "position", "0.5 0.25");
  c.update(s, 0.005);
  EXPECT_LT((c.signal("anchor.anchor") - Eigen::Vector2d(0.5, 0.25)).norm(), 1e-15);
  c.setParameterText("anchor", "position", "");
  c.update(s, 0.01);
  EXPECT_LT((c.signal("anchor.anchor") - solesMidpoint(c.component<sc::RobotModel>("robot"))).norm(), 1e-12);
}

TEST(FootstepAnchorDefault, SwitchedOnAgainItTakesWhereTheRobotStandsThen) {
  sc::Controller c(sw::testing::writeConfig("anchor_switch.xml", anchorXml("")));
  sc::RobotState s = c.initialState();
  c.update(s, 0.0);
  c.setActive("anchor", false);
  s.q[0] += 0.4;  // the floating base moved 0.4 m along x while the term was off
  s.q[1] -= 0.1;
  c.update(s, 0.005);
  c.setActive("anchor", true);
  c.update(s, 0.01);
  const Eigen::Vector2d mid = solesMidpoint(c.component<sc::RobotModel>("robot"));
  EXPECT_GT(mid.x(), 0.3);
  EXPECT_LT((c.signal("anchor.anchor") - mid).norm(), 1e-12);
}

TEST(FootstepAnchorDefault, APositionOfThreeNumbersIsRefusedWithItsFile) {
  const std::string m = sw::testing::loadError("anchor_bad.xml", anchorXml("position=\"1 2 3\""));
  EXPECT_NE(m.find("anchor_bad.xml"), std::string::npos) << m;
  EXPECT_NE(m.find("position"), std::string::npos) << m;
  EXPECT_NE(m.find("2 numbers"), std::string::npos) << m;
}

}  // namespace
