// The discretised velocity damper in closed form: a 1-D point driven toward a wall at the largest
// allowed rate and beyond never crosses the margin, within periods as well as at their ends; inside the
// margin the pair stops approaching at a bounded rate, continuously with the damper at the margin.
#include <stride/collision/damper.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace {

using namespace stride::collision;

TEST(CollisionDamper, BoundMakesTheDamperHoldAtTheEndOfThePeriod) {
  // The damper's law itself, on states inside and outside the set it keeps: no cap (a_r = 1e300).
  const DamperSettings s{0.02, 0.10, 0.3, 0.005, 0.0, 1e300};
  const double c = damperGain(s), T = s.period;
  for (double d : {0.021, 0.05, 0.0999}) {
    for (double d_dot : {-0.3, -0.1, 0.0, 0.2}) {
      const double a = damperAccelerationLowerBound(d, d_dot, s);
      const double d1 = d + T * d_dot + 0.5 * T * T * a, v1 = d_dot + T * a;
      EXPECT_NEAR(v1, -c * (d1 - s.margin), 1e-12) << "d " << d << " d_dot " << d_dot;
    }
  }
  EXPECT_EQ(damperAccelerationLowerBound(0.1, -5.0, s), -std::numeric_limits<double>::infinity());
}

TEST(CollisionDamper, PointApproachingAWallNeverCrossesTheMargin) {
  // A point entering the influence zone at the allowed speed ξ (the invariant ḋ ≥ −c (d − d_s) holds
  // there), commanded −20 m/s² toward the wall; the damper clips it: a = max(−20, bound). Exact
  // integration of the held acceleration, and the minimum of each period's parabola is checked.
  for (double speed : {0.05, 0.2, 0.5}) {
    const DamperSettings s{0.02, 0.10, speed, 0.005};
    const double c = damperGain(s), T = s.period;
    double d = s.influence - 1e-9, v = -c * (d - s.margin), min_d = d;
    for (int k = 0; k < 4000; ++k) {
      ASSERT_GE(v, -c * (d - s.margin) - 1e-12) << "invariant lost at period " << k;
      const double a = std::max(-20.0, damperAccelerationLowerBound(d, v, s));
      double lowest = std::min(d, d + v * T + 0.5 * a * T * T);
      if (a > 0 && v < 0 && -v / a < T) lowest = std::min(lowest, d - v * v / (2 * a));
      min_d = std::min(min_d, lowest);
      d += v * T + 0.5 * a * T * T;
      v += a * T;
    }
    EXPECT_GE(min_d, s.margin - 1e-12) << "approach speed " << speed;
    EXPECT_NEAR(d, s.margin, 1e-6) << "approach speed " << speed;  // settles on the margin
  }
}

TEST(CollisionDamper, InsideTheMarginThePairStopsApproachingAtABoundedRate) {
  // d < d_s: with v_r = 0 the bound ends the period with ḋ⁺ ≥ 0 exactly (never a push out), capped at a_r.
  DamperSettings s{0.03, 0.15, 0.3, 0.005};
  const double c = damperGain(s), T = s.period;
  for (double d : {0.029, 0.0, -0.08}) {
    for (double d_dot : {-0.02, 0.0, 0.1}) {
      const double a = damperAccelerationLowerBound(d, d_dot, s);
      const double unbounded = -(1.0 + c * T) * d_dot / (T * (1.0 + 0.5 * c * T));  // ḋ⁺ = c (d⁺ − d) ... ≥ 0
      EXPECT_DOUBLE_EQ(a, std::min(unbounded, s.recovery_acceleration)) << "d " << d << " d_dot " << d_dot;
      if (d_dot >= 0) {
        EXPECT_LE(a, 0.0) << "a pair not approaching is never pushed out";
      }
    }
  }
  // Approaching fast inside the margin: the demand is a_r, not the 120 m/s² that stopping in a period takes.
  EXPECT_DOUBLE_EQ(damperAccelerationLowerBound(-0.05, -0.6, s), s.recovery_acceleration);
  // With v_r > 0 the damper's ḋ⁺ = −c (d − d_s) − c (d⁺ − d) with c (d − d_s) no lower than −v_r: the
  // separation speed demanded is min(c (d_s − d), v_r), less what the period's own motion takes.
  s.recovery_speed = 0.04;
  s.recovery_acceleration = 1e9;
  for (double d : {0.029, 0.02, -0.08}) {
    const double a = damperAccelerationLowerBound(d, 0.0, s);
    const double d1 = d + 0.5 * T * T * a, v1 = T * a;
    EXPECT_NEAR(v1, -std::max(c * (d - s.margin), -s.recovery_speed) - c * (d1 - d), 1e-12) << "d " << d;
  }
}

TEST(CollisionDamper, APairFoundInsideTheMarginIsHeldAboveTheDistanceItWasFoundAt) {
  const DamperSettings s{0.03, 0.15, 0.3, 0.005};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(updateFloor(0.05, nan, s), s.margin);      // outside: the margin
  EXPECT_EQ(updateFloor(-0.04, nan, s), -0.04);        // seen for the first time inside: found here
  EXPECT_EQ(updateFloor(-0.04, s.margin, s), -0.04);   // entering from outside (an obstacle that moved in)
  EXPECT_EQ(updateFloor(-0.01, -0.04, s), -0.04);      // shallower: the floor stays where it was found
  EXPECT_EQ(updateFloor(-0.06, -0.04, s), -0.04);      // deeper (the obstacle moved in): it stays too
  EXPECT_EQ(updateFloor(s.margin, -0.04, s), s.margin);  // out of the margin: the damper of the margin again
}

TEST(CollisionDamper, AFloorIsNoRatchet) {
  // A point found at d0 inside the margin, driven away to d0 + 4 cm, then toward the wall at −20 m/s²
  // (a = max(−20, bound), exact integration of each period): it comes back down to its floor d0, never
  // below it. Held at the margin instead (v_r = 0: stop approaching), it stays at the shallowest depth.
  const DamperSettings s{0.03, 0.15, 0.3, 0.005};
  const double T = s.period, d0 = -0.05;
  auto run = [&](bool floor_found) {
    double d = d0, v = 0.0, floor = std::numeric_limits<double>::quiet_NaN(), lowest_late = 1.0;
    for (int k = 0; k < 2000; ++k) {
      floor = updateFloor(d, floor, s);
      const double command = d < d0 + 0.04 && k < 400 ? 2.0 : -20.0;
      const double a = std::max(command, damperAccelerationLowerBound(d, v, s, floor_found ? floor : s.margin));
      double lowest = std::min(d, d + v * T + 0.5 * a * T * T);
      if (a > 0 && v < 0 && -v / a < T) lowest = std::min(lowest, d - v * v / (2 * a));
      EXPECT_GE(lowest, d0 - 1e-12) << "below the floor at period " << k;
      if (k >= 400) lowest_late = std::min(lowest_late, lowest);
      d += v * T + 0.5 * a * T * T;
      v += a * T;
    }
    return std::pair{d, lowest_late};
  };
  const auto [end_found, lowest_found] = run(true);
  EXPECT_NEAR(end_found, d0, 1e-6) << "back down to the floor it was found at";
  const auto [end_margin, lowest_margin] = run(false);
  EXPECT_GE(lowest_margin, d0 + 0.04 - 1e-9) << "held at the margin, the point never comes back deeper";
  EXPECT_NEAR(end_margin, d0 + 0.04, 0.01);
}

TEST(CollisionDamper, TheBoundIsContinuousAtTheMarginAndTheCapSparesWhatTheDamperKeeps) {
  // Just above d_s the damper of the invariance proof, just below it the bounded recovery: the same value.
  const DamperSettings s{0.03, 0.15, 0.3, 0.005};
  for (double d_dot : {-0.2, -0.01, 0.0, 0.3})
    EXPECT_NEAR(damperAccelerationLowerBound(s.margin - 1e-12, d_dot, s),
                damperAccelerationLowerBound(s.margin + 1e-12, d_dot, s), 1e-9) << "d_dot " << d_dot;
  // On the boundary of the set the damper keeps (ḋ = −c (d − d_s)) the bound is at most c ξ < a_r: the cap
  // leaves the invariance proof alone.
  const double c = damperGain(s);
  for (double d = s.margin; d < s.influence; d += 0.005) {
    DamperSettings uncapped = s;
    uncapped.recovery_acceleration = 1e300;
    const double kept = damperAccelerationLowerBound(d, -c * (d - s.margin), uncapped);
    EXPECT_LE(kept, c * s.approach_speed + 1e-12) << "d " << d;
    EXPECT_EQ(damperAccelerationLowerBound(d, -c * (d - s.margin), s), kept) << "d " << d;
  }
}

TEST(CollisionDamper, RejectsBadSettings) {
  EXPECT_THROW(validate({0.02, 0.01, 0.2, 0.005}), std::invalid_argument);  // influence ≤ margin
  EXPECT_THROW(validate({0.02, 0.1, 0.0, 0.005}), std::invalid_argument);   // ξ = 0
  EXPECT_THROW(validate({0.02, 0.1, 0.2, 0.0}), std::invalid_argument);     // T = 0
  EXPECT_THROW(validate({0.0, 0.001, 1.0, 0.005}), std::invalid_argument);  // c T = 5 ≥ 2
  EXPECT_THROW(validate({0.02, 0.1, 0.2, 0.005, -0.1, 10.0}), std::invalid_argument);  // v_r < 0
  EXPECT_THROW(validate({0.02, 0.1, 0.2, 0.005, 0.0, 0.4}), std::invalid_argument);   // a_r < c ξ = 0.5
  EXPECT_NO_THROW(validate({0.02, 0.1, 0.2, 0.005}));
}

}  // namespace
