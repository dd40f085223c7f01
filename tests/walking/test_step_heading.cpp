// Predetermined footstep headings (step_heading.hpp, the extension of the fixed orientation): the yaws
// against an explicit step-by-step turn, angle wrapping, a footstep on the ground, a frozen landing heading.
#include "stride/walking/step_heading.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sw = stride::walking;

namespace {

sw::PreviewHorizon horizonAt(double t) {
  const sw::StepSchedule schedule;  // D0 0.2 s, steps 0.8 s, N = 16 of 0.1 s
  sw::PreviewHorizon h;
  schedule.reserve(h);
  schedule.horizon(t, h);
  return h;
}

TEST(StepHeading, WrapAngleIntoMinusPiPi) {
  EXPECT_NEAR(sw::wrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-15);
  EXPECT_NEAR(sw::wrapAngle(-3 * M_PI / 2), M_PI / 2, 1e-15);
  EXPECT_NEAR(sw::wrapAngle(M_PI), M_PI, 1e-15);
  EXPECT_NEAR(sw::wrapAngle(-M_PI), M_PI, 1e-15);
  EXPECT_NEAR(sw::wrapAngle(0.3 + 4 * M_PI), 0.3, 1e-14);
}

// Single support at 0.5 s: K = 2, both footsteps free. A reference 1 rad away is approached by at most
// max_turn per footstep; a reference within reach is taken exactly and kept.
TEST(StepHeading, TurnsTowardTheReferenceAtMostMaxTurnPerStep) {
  const sw::PreviewHorizon h = horizonAt(0.5);
  ASSERT_EQ(h.steps, 2);
  ASSERT_FALSE(h.step_on_ground[0]);
  sw::StepYaws yaws;
  sw::stepHeadings(h, 0.2, 1.2, 0.3, false, 0.0, yaws);
  ASSERT_EQ(yaws.size(), 2);
  EXPECT_DOUBLE_EQ(yaws(0), 0.5);
  EXPECT_DOUBLE_EQ(yaws(1), 0.8);
  sw::stepHeadings(h, 0.2, 0.3, 0.3, false, 0.0, yaws);
  EXPECT_DOUBLE_EQ(yaws(0), 0.3);
  EXPECT_DOUBLE_EQ(yaws(1), 0.3);
  sw::stepHeadings(h, 0.2, -1.0, 0.3, false, 0.0, yaws);  // turning right
  EXPECT_DOUBLE_EQ(yaws(0), -0.1);
  EXPECT_DOUBLE_EQ(yaws(1), -0.4);
  // Across ±π: from 3.0 rad toward −3.0 rad is a turn of +0.283 rad (left), not −6 rad.
  sw::stepHeadings(h, 3.0, -3.0, 0.2, false, 0.0, yaws);
  EXPECT_NEAR(yaws(0), 3.2, 1e-15);
  EXPECT_NEAR(sw::wrapAngle(yaws(1)), -3.0, 1e-12);
  // max_turn = 0: the paper's fixed orientation.
  sw::stepHeadings(h, 0.2, 1.2, 0.0, false, 0.0, yaws);
  EXPECT_DOUBLE_EQ(yaws(0), 0.2);
  EXPECT_DOUBLE_EQ(yaws(1), 0.2);
  EXPECT_THROW(sw::stepHeadings(h, 0.2, 1.2, -0.1, false, 0.0, yaws), std::invalid_argument);
}

TEST(StepHeading, FootOnTheGroundAndFrozenLandingKeepTheirYaw) {
  const sw::PreviewHorizon start = horizonAt(0.05);  // initial double support: footstep 1 is on the ground
  ASSERT_TRUE(start.step_on_ground[0]);
  sw::StepYaws yaws;
  sw::stepHeadings(start, 0.1, 1.0, 0.3, false, 0.0, yaws);
  EXPECT_DOUBLE_EQ(yaws(0), 0.1);
  EXPECT_DOUBLE_EQ(yaws(1), 0.4);
  const sw::PreviewHorizon swing = horizonAt(0.5);
  sw::stepHeadings(swing, 0.1, 1.0, 0.3, true, 0.25, yaws);  // landing frozen at 0.25 rad
  EXPECT_DOUBLE_EQ(yaws(0), 0.25);
  EXPECT_DOUBLE_EQ(yaws(1), 0.55);
}

}  // namespace
