// The host's trackers on synthetic inputs: fall detection, the hand error per target, the landing shift
// after a push, the drift over the last window.
#include "drift.hpp"
#include "fall_detector.hpp"
#include "footstep_plan.hpp"
#include "hand_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace stride::sim::detail {
namespace {

FallInputs standing() { return FallInputs{false, 0.8, 0.05, false}; }

TEST(FallDetection, StandingIsNoFall) { EXPECT_EQ(fallReason(standing()), nullptr); }

TEST(FallDetection, EachReasonAtItsThreshold) {
  FallInputs in = standing();
  in.com_height = FallDetector::kComHeight - 1e-6;
  EXPECT_STREQ(fallReason(in), "com_low");
  in.com_height = FallDetector::kComHeight;  // at the threshold: still standing
  EXPECT_EQ(fallReason(in), nullptr);
  in.torso_tilt = FallDetector::kTilt + 1e-6;
  EXPECT_STREQ(fallReason(in), "torso_tilt");
  in = standing();
  in.non_foot_contact = true;
  EXPECT_STREQ(fallReason(in), "non_foot_contact");
}

TEST(FallDetection, DivergedComesFirst) {
  const FallInputs in{true, 0.1, 1.0, true};
  EXPECT_STREQ(fallReason(in), "diverged");
}

TEST(FallDetection, RecordsTheFallAndAsksTheLinkOnlyForAContact) {
  FallDetector d;
  int asked = 0;
  auto link = [&] {
    ++asked;
    return std::string("RARM_LINK6");
  };
  EXPECT_FALSE(d.check(0.1, standing(), link));
  EXPECT_FALSE(d.fell());
  EXPECT_DOUBLE_EQ(d.time(), -1);
  FallInputs low = standing();
  low.com_height = 0.2;
  EXPECT_TRUE(d.check(1.5, low, link));
  EXPECT_EQ(asked, 0);
  EXPECT_TRUE(d.link().empty());
  FallDetector c;
  FallInputs touch = standing();
  touch.non_foot_contact = true;
  EXPECT_TRUE(c.check(2.0, touch, link));
  EXPECT_EQ(asked, 1);
  EXPECT_EQ(c.reason(), "non_foot_contact");
  EXPECT_EQ(c.link(), "RARM_LINK6");
  EXPECT_DOUBLE_EQ(c.time(), 2.0);
}

TEST(HandTracker, OneSpanPerTargetAndTheErrorOnceSettled) {
  HandTracker h(1.0);
  const Eigen::Vector3d a(1, 0, 1), b(0, 1, 1);
  h.cycle(0.0, a, 0.5);
  h.cycle(0.5, a, 0.1);
  h.cycle(1.0, a, 0.2);  // settled: 1 s after the start
  h.targetChanged(1.5);
  h.cycle(1.5, b, 0.9);  // not settled: just moved
  h.cycle(2.5, b, 0.3);  // settled again
  ASSERT_EQ(h.targets().size(), 2u);
  EXPECT_DOUBLE_EQ(h.targets()[0].min_error, 0.1);
  EXPECT_DOUBLE_EQ(h.targets()[0].min_error_time, 0.5);
  EXPECT_DOUBLE_EQ(h.targets()[0].error_at_end, 0.2);
  EXPECT_DOUBLE_EQ(h.targets()[1].from, 1.5);
  EXPECT_DOUBLE_EQ(h.finalError(), 0.3);
  EXPECT_DOUBLE_EQ(h.maxErrorAfterSettle(), 0.3);
}

TEST(HandTracker, NothingWithoutATarget) {
  HandTracker h(2.0);
  EXPECT_DOUBLE_EQ(h.finalError(), -1);
  EXPECT_DOUBLE_EQ(h.maxErrorAfterSettle(), -1);
  EXPECT_TRUE(h.targets().empty());
}

TEST(PushLandings, TheFirstLandingAfterThePushAgainstThePlanJustBefore) {
  // Plan as (x, y, foot) triples; plan foot 0 is l_sole = the scenario's foot 1.
  core::NamedVector plan;
  plan.owner = "preview";
  plan.name = "planned_footsteps";
  plan.data = Eigen::VectorXd::Zero(6);
  plan.size = 6;
  ScenarioOutputs outputs;  // feet r_sole l_sole, plan feet l_sole r_sole
  FootstepPlan steps(nullptr, &plan, outputs, ::testing::TempDir());
  std::vector<Push> pushes(1);
  pushes[0].time = 0.01;
  const double period = 0.005;
  PushLandings landings(pushes, period);
  long k = 0;
  auto cycle = [&](double x_next, const std::vector<Touchdown>& touchdowns) {
    const double t = static_cast<double>(k) * period;
    plan.data << x_next, 0.1, 0, 0.3, -0.1, 1;
    steps.cycle(t);
    landings.takePlans(k, t, steps);
    landings.touchdowns(t, touchdowns);
    ++k;
  };
  cycle(0.20, {});
  cycle(0.21, {});                        // t = 0.005: the plan just before the push
  cycle(0.50, {{1, {0.9, 0.9}}});         // t = 0.01: the push; a landing now is too early
  cycle(0.50, {{1, {0.9, 0.9}}});         // t = 0.015: within one period of the push, too early
  cycle(0.50, {{1, {0.25, 0.1}}});        // t = 0.02: counted
  cycle(0.50, {{1, {0.7, 0.1}}});         // later landings do not count
  const PushLanding& L = landings.landings()[0];
  ASSERT_TRUE(L.seen);
  EXPECT_DOUBLE_EQ(L.time, 0.02);
  EXPECT_EQ(L.foot, 1);
  EXPECT_DOUBLE_EQ(L.planned.x(), 0.21);
  EXPECT_NEAR(L.shift, 0.04, 1e-12);
}

TEST(Drift, TheMeanOfTheLastWindowAgainstTheStart) {
  EXPECT_TRUE(std::isnan(windowDrift({}, 10)));
  DriftTracker d(4);
  for (double x : {0.0, 1.0, 0.2, 0.4}) d.cycle({x, 0}, {0, x});
  EXPECT_NEAR(d.base(2), 0.3, 1e-12);  // mean of 0.2 and 0.4
  EXPECT_NEAR(d.com(100), 0.4, 1e-12);  // the window is at most the run
}

}  // namespace
}  // namespace stride::sim::detail
