// Every walking term through the Controller, against the library maps rebuilt from the same inputs:
// the rows a term writes into the assembled hierarchy must be the library's A (per block) and −b.
#include "plugin_fixture.hpp"

#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/walking/preview.hpp>
#include <stride/walking/step_schedule.hpp>
#include <stride/walking/swing_foot.hpp>
#include <stride/plugins/support_state.hpp>

#include <gtest/gtest.h>

#include <tuple>
#include <variant>
#include <vector>

#include <cmath>

namespace sc = stride::core;
namespace sw = stride::walking;

namespace {

struct Columns {
  int qdd = -1, com_acc = -1, cop = -1, footsteps = -1, nf = 0;
};

Columns columns(const sc::Controller& c) {
  Columns k;
  for (const auto& v : c.variables()) {
    if (v.name == "qdd") k.qdd = v.offset;
    if (v.name == "com_acc") k.com_acc = v.offset;
    if (v.name == "cop") k.cop = v.offset;
    if (v.name == "footsteps") {
      k.footsteps = v.offset;
      k.nf = v.size;
    }
  }
  return k;
}

/// Rows [first, first+count) of a level as (preview-layout A, lb, ub).
struct LevelRows {
  Eigen::MatrixXd A_preview, A_qdd;
  Eigen::VectorXd lb, ub;
};

LevelRows extract(const stride::hqp::GeneralLevel& L, int first, int count, const Columns& k, int N, int nv) {
  LevelRows r;
  const int n = 2 + 2 * N + k.nf;
  r.A_preview.setZero(count, n);
  r.A_preview.leftCols(2) = L.A.block(first, k.com_acc, count, 2);
  r.A_preview.middleCols(2, 2 * N) = L.A.block(first, k.cop, count, 2 * N);
  if (k.nf) r.A_preview.rightCols(k.nf) = L.A.block(first, k.footsteps, count, k.nf);
  r.A_qdd = L.A.block(first, k.qdd, count, nv);
  r.lb = L.lb.segment(first, count);
  r.ub = L.ub.segment(first, count);
  return r;
}

class WalkingTerms : public ::testing::TestWithParam<double> {};

TEST_P(WalkingTerms, RowsAreTheLibraryMaps) {
  const double t = GetParam();
  sc::Controller c(sw::testing::writeConfig("preview_only.xml", sw::testing::previewOnlyXml()));
  const sc::RobotState s = c.initialState();
  c.assemble(s, t);
  const auto& robot = c.component<sc::RobotModel>("robot");
  sw::testing::Oracle o(robot, t);
  const sw::PointMassPreview& p = o.preview;
  const int N = 16, nv = robot.model().nv;
  const Columns k = columns(c);
  ASSERT_EQ(k.nf, 2 * p.steps());
  const auto& h = c.hierarchy();
  const int n = p.variables();
  // Level 0: simple bounds (cop_bounds then footstep_bounds), every preview variable but c̈₀.
  ASSERT_TRUE(h.has_bounds);
  ASSERT_EQ(h.bounds.count, 2 * N + k.nf);
  for (int i = 0; i < 2 * N; ++i) {
    EXPECT_EQ(h.bounds.index[i], k.cop + i);
    EXPECT_DOUBLE_EQ(h.bounds.lb(i), p.lowerBounds()(2 + i));
    EXPECT_DOUBLE_EQ(h.bounds.ub(i), p.upperBounds()(2 + i));
  }
  for (int i = 0; i < k.nf; ++i) {
    EXPECT_EQ(h.bounds.index[2 * N + i], k.footsteps + i);
    EXPECT_DOUBLE_EQ(h.bounds.lb(2 * N + i), p.lowerBounds()(2 + 2 * N + i));
    EXPECT_DOUBLE_EQ(h.bounds.ub(2 * N + i), p.upperBounds()(2 + 2 * N + i));
  }
  // Capturability (eq. 14): level 2 of the file = general level 1.
  {
    const LevelRows r = extract(h.levels[1], 0, 2, k, N, nv);
    ASSERT_EQ(h.levels[1].rows, 2);
    EXPECT_LT((r.A_preview - p.capturability().matrix()).norm(), 1e-12);
    EXPECT_LT((r.lb + p.capturability().offset()).norm(), 1e-12);
    EXPECT_LT((r.ub - r.lb).norm(), 0.0 + 1e-15);
  }
  // Objectives: CoP centering (eq. 21, 2N), CoP velocity (eq. 22, 2N), then the swing rows.
  const auto& L = h.levels[2];
  {
    const LevelRows r = extract(L, 0, 2 * N, k, N, nv);
    EXPECT_LT((r.A_preview - p.copCentering().matrix()).norm(), 1e-12);
    EXPECT_LT((r.lb + p.copCentering().offset()).norm(), 1e-12);
    const LevelRows v = extract(L, 2 * N, 2 * N, k, N, nv);
    EXPECT_LT((v.A_preview - p.copVelocity().matrix()).norm(), 1e-12);
    EXPECT_LT((v.lb + p.copVelocity().offset()).norm(), 1e-12);
  }
  const bool single = o.horizon.now.phase == sw::Phase::Single;
  EXPECT_EQ(h.levels[0].rows, single ? 3 : 0);
  EXPECT_EQ(L.rows, 4 * N + (single ? 2 + 3 : 0));
  if (single) {
    // Swing foot (left swings first): eq. 16 coupling and eq. 20 jerk from the library cubic.
    const auto& d = robot.data();
    const auto f = robot.model().frameId("l_sole");
    sw::SwingFootRows sr;
    sw::reserveSwingFootRows(sr, n);
    sw::swingFootRows(o.horizon.now, p, d.frame_translation[f], Eigen::Vector3d::Zero(), 0.0, {}, false,
                      Eigen::Vector2d::Zero(), sr);
    ASSERT_TRUE(sr.active);
    const LevelRows cpl = extract(h.levels[0], 0, 3, k, N, nv);
    EXPECT_LT((cpl.A_qdd - d.frame_jacobian[f].topRows<3>()).norm(), 1e-12);
    EXPECT_LT((cpl.A_preview + sr.acceleration.matrix()).norm(), 1e-12);
    EXPECT_LT((cpl.lb - (sr.acceleration.offset() - d.frame_bias[f].head<3>())).norm(), 1e-12);
    EXPECT_GT(sr.acceleration.matrix().norm(), 1.0);  // the coupling really depends on the footstep
    const LevelRows jerk = extract(L, 4 * N, 2, k, N, nv);
    EXPECT_LT((jerk.A_preview - sr.jerk.matrix()).norm(), 1e-12);
    EXPECT_LT((jerk.lb + sr.jerk.offset()).norm(), 1e-12);
    // Orientation (eq. 18): level sole at rest → ω̇ rows = J_ω, right-hand side 0.
    const LevelRows ori = extract(L, 4 * N + 2, 3, k, N, nv);
    EXPECT_LT((ori.A_qdd - d.frame_jacobian[f].bottomRows<3>()).norm(), 1e-12);
    EXPECT_LT(ori.lb.norm(), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Phases, WalkingTerms, ::testing::Values(0.0, 0.15, 0.5, 0.85),
                         [](const auto& info) {
                           return std::string(info.param == 0.0    ? "InitialDouble"
                                              : info.param == 0.15 ? "InitialDoubleLate"
                                              : info.param == 0.5  ? "SingleSupport"
                                                                   : "SingleSupportLate");
                         });

TEST(WalkingComponents, SupportStateFollowsTheSchedule) {
  sc::Controller c(sw::testing::writeConfig("preview_only.xml", sw::testing::previewOnlyXml()));
  const sc::RobotState s = c.initialState();
  const auto& ss = c.component<stride::plugins::SupportState>("schedule");
  ASSERT_EQ(ss.surfaceCount(), 2);
  EXPECT_EQ(ss.surface(0).frame, "l_sole");
  EXPECT_EQ(ss.surface(1).frame, "r_sole");
  // Rectangles from robots/hrp2/hrp2.robot.xml <contacts>.
  EXPECT_DOUBLE_EQ(ss.surface(1).x_min, -0.100);
  EXPECT_DOUBLE_EQ(ss.surface(1).x_max, 0.130);
  EXPECT_DOUBLE_EQ(ss.surface(1).y_min, -0.075);
  EXPECT_DOUBLE_EQ(ss.surface(1).y_max, 0.056);
  EXPECT_DOUBLE_EQ(ss.surface(0).y_min, -0.056);
  EXPECT_DOUBLE_EQ(ss.surface(0).y_max, 0.075);
  c.assemble(s, 0.1);
  EXPECT_TRUE(ss.inSupport(0) && ss.inSupport(1));
  EXPECT_EQ(ss.swingSurface(), -1);
  c.assemble(s, 0.5);  // single support on the right foot, the left swings until 0.9 s
  EXPECT_FALSE(ss.inSupport(0));
  EXPECT_TRUE(ss.inSupport(1));
  EXPECT_EQ(ss.swingSurface(), 0);
  EXPECT_NEAR(ss.swingTimeLeft(), 0.4, 1e-12);
  c.assemble(s, 0.95);  // double support after the left touchdown at 0.9 s
  EXPECT_EQ(ss.swingSurface(), -1);
}

TEST(WalkingComponents, SolvesAndPublishesSignals) {
  sc::Controller c(sw::testing::writeConfig("preview_only.xml", sw::testing::previewOnlyXml()));
  sc::RobotState s = c.initialState();
  const auto& r = c.update(s, 0.0);
  ASSERT_EQ(r.status, sc::CycleStatus::Solved) << r.message;
  // Capturability satisfied, and the planned CoP at the first sample lies in the double-support box.
  EXPECT_LT(c.signal("capturability.residual").norm(), 1e-8);
  const Eigen::VectorXd cp = c.signal("preview.capture_point"), z1 = c.signal("preview.planned_cop");
  const Eigen::VectorXd support = c.signal("preview.support");
  EXPECT_LT((cp - c.component<sc::RobotModel>("robot").data().com.head<2>()).norm(), 1e-12);  // at rest
  EXPECT_LE(std::abs(z1(1) - support(1)), 0.124 + 1e-9);
  // K = 2 at t = 0: footstep 1 (the right foot, on the ground: fixed) and footstep 2 within the 1.6 s horizon.
  ASSERT_EQ(c.value("footsteps").size(), 4);
  const auto& d = c.component<sc::RobotModel>("robot").data();
  const auto& m = c.component<sc::RobotModel>("robot").model();
  const Eigen::Vector2d right_from_mid =
      d.frame_translation[m.frameId("r_sole")].head<2>() - support;
  EXPECT_LT((c.value("footsteps").head<2>() - right_from_mid).norm(), 1e-9);
}

TEST(WalkingComponents, SoleRectangleParameterOverridesTheDescription) {
  std::string xml = sw::testing::previewOnlyXml();
  xml.replace(xml.find("type=\"step_schedule\""), 20,
              "type=\"step_schedule\" left_sole_rectangle=\"-0.05 0.06 -0.03 0.04\"");
  sc::Controller c(sw::testing::writeConfig("rectangle.xml", xml));
  const auto& ss = c.component<stride::plugins::SupportState>("schedule");
  EXPECT_DOUBLE_EQ(ss.surface(0).x_min, -0.05);
  EXPECT_DOUBLE_EQ(ss.surface(0).y_max, 0.04);
  EXPECT_DOUBLE_EQ(ss.surface(1).x_max, 0.130);  // still from the description
}

TEST(WalkingComponents, BadParametersAreLocated) {
  std::string xml = sw::testing::previewOnlyXml();
  xml.replace(xml.find("type=\"step_schedule\""), 20, "type=\"step_schedule\" first_swing=\"middle\"");
  const std::string m = sw::testing::loadError("bad.xml", xml);
  EXPECT_NE(m.find("first_swing"), std::string::npos) << m;
  EXPECT_NE(m.find("bad.xml"), std::string::npos) << m;
}

/// Each bad attribute set on a component of the preview-only file: the load error names the file and the
/// parameter.
void expectLocatedErrors(const std::vector<std::tuple<std::string, std::string, std::string>>& cases) {
  for (const auto& [type, attributes, parameter] : cases) {
    std::string xml = sw::testing::previewOnlyXml();
    const std::string t = "type=\"" + type + "\"";
    xml.replace(xml.find(t), t.size(), t + " " + attributes);
    // A file of its own per parameter: ctest runs the tests that call this side by side.
    const std::string file = "bad_" + parameter + ".xml";
    const std::string m = sw::testing::loadError(file, xml);
    EXPECT_NE(m.find(parameter), std::string::npos) << attributes << ": " << m;
    EXPECT_NE(m.find(file), std::string::npos) << m;
  }
}

TEST(WalkingComponents, BadStepTimingParametersAreLocated) {
  expectLocatedErrors({{"point_mass_preview", "step_timing=\"sometimes\"", "step_timing"},
                       {"point_mass_preview", "step_timing=\"adaptive\" min_step_remaining=\"0.04\"", "min_step_remaining"},
                       {"point_mass_preview", "step_timing=\"adaptive\" timing_resolution=\"0\"", "timing_resolution"}});
}

TEST(WalkingComponents, BadOnDemandParametersAreLocated) {
  expectLocatedErrors({{"step_schedule", "gait=\"sometimes\"", "gait"},
                       {"step_schedule", "gait=\"on_demand\" step_lead=\"0.3\"", "step_lead"},
                       {"step_schedule", "gait=\"on_demand\" step_lead=\"0.05\"", "step_lead"},
                       {"point_mass_preview", "stand_margin=\"0.2\"", "stand_margin"},
                       {"point_mass_preview", "stand_stagger=\"-1\"", "stand_stagger"}});
}

TEST(WalkingComponents, RunTimeChangesOnlyOfLiveParameters) {
  sc::Controller c(sw::testing::writeConfig("live.xml", sw::testing::previewOnlyXml()));
  c.update(c.initialState(), 0.0);
  // Live: the schedule's start, the swing apex and ground, the orientation gains.
  c.setParameter("schedule", "start_time", 0.5);
  c.setParameter("preview", "step_height", 0.05);
  c.setParameter("swing_foot_orientation", "kp", 50.0);
  EXPECT_DOUBLE_EQ(std::get<double>(c.parameter("preview", "step_height")), 0.05);
  // Read at load time: refused, the message naming the object, the parameter and the rule; value kept.
  try {
    c.setParameter("preview", "max_step_turn", 0.1);
    ADD_FAILURE() << "max_step_turn changed at run time";
  } catch (const sc::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'preview.max_step_turn'"), std::string::npos) << m;
    EXPECT_NE(m.find("live"), std::string::npos) << m;
  }
  EXPECT_DOUBLE_EQ(std::get<double>(c.parameter("preview", "max_step_turn")), 0.3);
  EXPECT_THROW(c.setParameterText("schedule", "gait", "on_demand"), sc::ConfigError);
  // A live value out of its declared range is refused too.
  EXPECT_THROW(c.setParameter("preview", "step_height", -0.01), sc::ConfigError);
  EXPECT_THROW(c.setParameter("swing_foot_orientation", "kd", -1.0), sc::ConfigError);
  c.update(c.initialState(), 0.005);
}

}  // namespace
