// The recovery monitor of the host (sim/host/src/recovery.hpp) on trajectories whose answer is known, and
// the distance of a point to a convex polygon against closed forms.
#include "recovery.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using stride::sim::detail::distanceOutsideConvex;
using stride::sim::detail::RecoveryMonitor;

// The square [0, 1]², counter-clockwise.
const std::vector<Eigen::Vector2d> kSquare{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
constexpr double kPeriod = 0.005;

TEST(Recovery, DistanceToAConvexPolygonIsZeroInsideAndEuclideanOutside) {
  EXPECT_EQ(distanceOutsideConvex(kSquare, {0.5, 0.5}), 0.0);
  EXPECT_EQ(distanceOutsideConvex(kSquare, {1.0, 0.3}), 0.0);              // on an edge
  EXPECT_NEAR(distanceOutsideConvex(kSquare, {1.25, 0.5}), 0.25, 1e-15);   // beside an edge
  EXPECT_NEAR(distanceOutsideConvex(kSquare, {-0.3, -0.4}), 0.5, 1e-15);   // beyond a corner: 3-4-5
  EXPECT_TRUE(std::isinf(distanceOutsideConvex({}, {0, 0})));
}

/// Feeds `m` cycles from t0 to t1 (excluded) with a capture point and speed given by functions of t.
template <class Cp, class Speed>
void feed(RecoveryMonitor& m, double t0, double t1, Cp cp, Speed speed, std::vector<double> touchdowns = {}) {
  for (long k = std::lround(t0 / kPeriod); k < std::lround(t1 / kPeriod); ++k) {
    const double t = static_cast<double>(k) * kPeriod;
    bool td = false;
    for (double s : touchdowns) td = td || std::abs(s - t) < 0.5 * kPeriod;
    m.cycle(t, cp(t), speed(t), kSquare, td, t == 2.0 ? 3.0 : 0.1);
  }
}

TEST(Recovery, ARobotThatStaysInsideSettlesOneWindowAfterThePulse) {
  RecoveryMonitor m(2.0, 2.1, 1.6, 0.05, 0.01);
  feed(m, 0.0, 6.0, [](double) { return Eigen::Vector2d(0.5, 0.5); }, [](double) { return 0.2; }, {1.0, 2.5, 3.3, 4.1});
  const auto& r = m.report();
  EXPECT_TRUE(r.settled);
  EXPECT_NEAR(r.settle_time, 2.1, 1e-9);       // the pulse acts until 2.1
  EXPECT_NEAR(r.speed_band, 0.25, 1e-12);      // 0.2 before the push + 0.05
  EXPECT_EQ(r.steps_to_recover, 0);            // settled from the pulse's end: every touch-down comes after
  EXPECT_EQ(r.max_capture_point_error, 0.0);
  EXPECT_DOUBLE_EQ(r.peak_cycle_ms, 3.0);      // the push cycle's, not earlier ones
}

TEST(Recovery, TheCapturePointOutsideDelaysSettlingUntilItComesBack) {
  RecoveryMonitor m(2.0, 2.001, 1.6, 0.05, 0.01);
  // Out by 0.3 m until 3.0, then back inside.
  feed(m, 0.0, 6.0, [](double t) { return Eigen::Vector2d(t >= 2.0 && t < 3.0 ? 1.3 : 0.5, 0.5); }, [](double) { return 0.1; },
       {2.4, 3.2});
  const auto& r = m.report();
  EXPECT_TRUE(r.settled);
  EXPECT_NEAR(r.settle_time, 3.0 - kPeriod, 1e-9);  // the last cycle out
  EXPECT_NEAR(r.max_capture_point_error, 0.3, 1e-12);
  EXPECT_EQ(r.steps_to_recover, 1);
}

TEST(Recovery, SpeedAboveThePrePushBandIsNotSettled) {
  RecoveryMonitor m(2.0, 2.001, 1.6, 0.05, 0.01);
  // Faster after the push for good: never settled.
  feed(m, 0.0, 8.0, [](double) { return Eigen::Vector2d(0.5, 0.5); }, [](double t) { return t < 2.0 ? 0.1 : 0.16; }, {3.0, 4.0});
  EXPECT_FALSE(m.report().settled);
  EXPECT_EQ(m.report().steps_to_recover, 2);
  // Within the margin: settled.
  RecoveryMonitor n(2.0, 2.001, 1.6, 0.05, 0.01);
  feed(n, 0.0, 8.0, [](double) { return Eigen::Vector2d(0.5, 0.5); }, [](double t) { return t < 2.0 ? 0.1 : 0.149; });
  EXPECT_TRUE(n.report().settled);
}

TEST(Recovery, ACapturePointWithinTheMarginCountsAsInside) {
  RecoveryMonitor m(2.0, 2.001, 1.6, 0.05, 0.01);
  feed(m, 0.0, 6.0, [](double) { return Eigen::Vector2d(1.009, 0.5); }, [](double) { return 0.1; });
  EXPECT_TRUE(m.report().settled);
  EXPECT_NEAR(m.report().max_capture_point_error, 0.009, 1e-12);
}

}  // namespace
