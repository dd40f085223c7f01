// The discretised velocity damper in closed form: a 1-D point driven toward a wall at the largest
// allowed rate and beyond never crosses the margin, within periods as well as at their ends.
#include <stride/collision/damper.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using namespace stride::collision;

TEST(CollisionDamper, BoundMakesTheDamperHoldAtTheEndOfThePeriod) {
  const DamperSettings s{0.02, 0.10, 0.3, 0.005};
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

TEST(CollisionDamper, RejectsBadSettings) {
  EXPECT_THROW(validate({0.02, 0.01, 0.2, 0.005}), std::invalid_argument);  // influence ≤ margin
  EXPECT_THROW(validate({0.02, 0.1, 0.0, 0.005}), std::invalid_argument);   // ξ = 0
  EXPECT_THROW(validate({0.02, 0.1, 0.2, 0.0}), std::invalid_argument);     // T = 0
  EXPECT_THROW(validate({0.0, 0.001, 1.0, 0.005}), std::invalid_argument);  // c T = 5 ≥ 2
  EXPECT_NO_THROW(validate({0.02, 0.1, 0.2, 0.005}));
}

}  // namespace
