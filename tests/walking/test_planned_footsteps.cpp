// The preview's `planned_footsteps` signal: every planned footstep in landing order as (x, y, surface), the
// world positions rebuilt here from the footstep variables (p_j = p_{j-1} + Δp̂_j, all yaws 0 in
// half-sitting) and the surfaces from the step order (the first support foot is the right one when the left
// swings first; then they alternate).
#include "plugin_fixture.hpp"

#include <stride/core/controller.hpp>

#include <gtest/gtest.h>

namespace sc = stride::core;
namespace sw = stride::walking;

namespace {

void expectPlanMatchesTheVariables(sc::Controller& c, double t, int first_surface) {
  sc::RobotState s = c.initialState();
  const auto& r = c.update(s, t);
  ASSERT_EQ(r.status, sc::CycleStatus::Solved) << r.message;
  const Eigen::VectorXd steps = c.value("footsteps");  // Δp̂_1..K
  const Eigen::VectorXd plan = c.signal("preview.planned_footsteps");
  const int K = static_cast<int>(steps.size() / 2);
  ASSERT_GE(K, 1);
  ASSERT_EQ(plan.size(), 3 * K) << "t = " << t;
  Eigen::Vector2d p = c.signal("preview.support");
  for (int j = 0; j < K; ++j) {
    p += steps.segment<2>(2 * j);
    EXPECT_LT((plan.segment<2>(3 * j) - p).norm(), 1e-12) << "step " << j + 1 << " at t = " << t;
    EXPECT_EQ(plan(3 * j + 2), (first_surface + j) % 2) << "step " << j + 1 << " at t = " << t;
  }
  EXPECT_LT((plan.head<2>() - c.signal("preview.next_footstep")).norm(), 1e-12);
}

TEST(WalkingComponents, PlannedFootstepsListEveryStepWithItsFoot) {
  {
    sc::Controller c(sw::testing::writeConfig("plan_start.xml", sw::testing::previewOnlyXml()));
    expectPlanMatchesTheVariables(c, 0.0, 1);  // standing start: the right foot (on the ground), then the left
  }
  sc::Controller c(sw::testing::writeConfig("plan_swing.xml", sw::testing::previewOnlyXml()));
  expectPlanMatchesTheVariables(c, 0.5, 0);  // the left foot swings until 0.9 s, then the right one
}

}  // namespace
