#pragma once
/// \file
/// Velocity damper at the acceleration level (Faverjon & Tournassoud 1987; Kanoun, Lamiraux & Wieber
/// 2011 for its use in a task hierarchy), discretised over one control period.
///
/// The velocity damper keeps a distance d ≥ d_s (the margin) once it is inside the influence distance d_i:
///     ḋ ≥ −ξ (d − d_s) / (d_i − d_s) = −c (d − d_s),   c = ξ / (d_i − d_s)   [1/s],
/// ξ being the largest approach speed allowed at d = d_i. The controller commands an acceleration that is
/// held for one period T, so the damper is imposed at the end of the period on the predicted state
///     ḋ⁺ = ḋ + T d̈,   d⁺ = d + T ḋ + T²/2 d̈:
///     ḋ⁺ ≥ −c (d⁺ − d_s)   ⇔   d̈ ≥ −[c (d − d_s) + (1 + c T) ḋ] / (T (1 + c T / 2)).
/// Why this form rather than d̈ ≥ −k_v ḋ − k_p (d − d_s): it has one gain with a meaning (the approach
/// speed at the influence border), it is exactly invariant in discrete time, and it never brakes before
/// it has to. Invariance (tested in closed form): if d ≥ d_s and ḋ ≥ −c (d − d_s) at the start of a period
/// and cT < 2, then with any d̈ satisfying the bound the distance stays ≥ d_s during the whole period
/// (it is a parabola in time whose minimum is ≥ (d − d_s)(1 − cT/2) ≥ 0 above d_s) and the damper holds
/// at its end. Outside the influence zone (d ≥ d_i) the bound is −∞: the row keeps its place in the
/// hierarchy (fixed shape) but constrains nothing.

#include <limits>

namespace stride::collision {

/// Parameters of the damper. Units m, m/s, s.
struct DamperSettings {
  double margin = 0.02;          ///< d_s, the distance to keep (m, ≥ 0)
  double influence = 0.10;       ///< d_i, where the damper starts acting (m, > margin)
  double approach_speed = 0.2;   ///< ξ, the largest approach speed at d = d_i (m/s, > 0)
  double period = 0.005;         ///< T, the control period the command is held for (s, > 0, c T < 2)
};

/// Throws std::invalid_argument naming the first parameter out of range (and c T < 2).
void validate(const DamperSettings& s);

/// The gain c = ξ / (d_i − d_s) [1/s].
double damperGain(const DamperSettings& s);

/// Lower bound on d̈ of the discretised damper for distance d and its rate ḋ (above); −∞ when d ≥ d_i.
double damperAccelerationLowerBound(double d, double d_dot, const DamperSettings& s);

}  // namespace stride::collision
