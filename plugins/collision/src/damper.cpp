// Velocity damper at the acceleration level (see damper.hpp).
#include <stride/collision/damper.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::collision {

void validate(const DamperSettings& s) {
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  if (!(s.margin >= 0.0) || !std::isfinite(s.margin)) bad("margin must be >= 0 and finite, got " + std::to_string(s.margin));
  if (!(s.influence > s.margin) || !std::isfinite(s.influence))
    bad("influence must be > margin (" + std::to_string(s.margin) + ") and finite, got " + std::to_string(s.influence));
  if (!(s.approach_speed > 0.0) || !std::isfinite(s.approach_speed))
    bad("approach_speed must be > 0 and finite, got " + std::to_string(s.approach_speed));
  if (!(s.period > 0.0) || !std::isfinite(s.period)) bad("period must be > 0 and finite, got " + std::to_string(s.period));
  if (!(s.recovery_speed >= 0.0) || !std::isfinite(s.recovery_speed))
    bad("recovery_speed must be >= 0 and finite, got " + std::to_string(s.recovery_speed));
  if (!(s.recovery_acceleration >= damperGain(s) * s.approach_speed))
    bad("recovery_acceleration must be >= approach_speed^2 / (influence - margin) = " +
        std::to_string(damperGain(s) * s.approach_speed) + " (the most the damper asks of a state it keeps), got " +
        std::to_string(s.recovery_acceleration));
  if (!(damperGain(s) * s.period < 2.0))
    bad("approach_speed / (influence - margin) * period must be < 2 (got " + std::to_string(damperGain(s) * s.period) +
        "): lower approach_speed or widen the influence zone");
}

double damperGain(const DamperSettings& s) { return s.approach_speed / (s.influence - s.margin); }

double updateFloor(double d, double previous, const DamperSettings& s) {
  if (d >= s.margin) return s.margin;
  // Entering the margin (the last cycle's floor was the margin, or there was none): found here.
  if (!(previous < s.margin)) return d;
  return previous;
}

double damperAccelerationLowerBound(double d, double d_dot, const DamperSettings& s, double floor) {
  if (d >= s.influence) return -std::numeric_limits<double>::infinity();
  const double c = damperGain(s), T = s.period;
  // c (d − d_f) is minus the separation speed demanded at the end of the period: below the floor at most v_r.
  const double approach = std::max(c * (d - floor), -s.recovery_speed);
  const double bound = -(approach + (1.0 + c * T) * d_dot) / (T * (1.0 + 0.5 * c * T));
  return std::min(bound, s.recovery_acceleration);
}

}  // namespace stride::collision
