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
///
/// Inside the margin (d < d_s: an obstacle perceived too close, a pole through the body at the start) the
/// damper would demand the separation speed c (d_s − d) within one period — for d_s − d = 0.08 m and
/// c = 2.5/s, 0.2 m/s in 5 ms, 40 m/s² — which the rest of the body pays for: HRP-2 with a pole through its
/// right shoulder fell in 0.56 s. A pair found inside the margin is held instead above the distance it was
/// found at, d_f (the floor, `updateFloor`), until it leaves the margin: the damper law with d_f for d_s.
/// It may come and go between d_f and d_s as the other tasks need — the walk swings the chest toward a
/// pole through it and back every step — and is never deeper than it was found. Holding the pair at its
/// current depth instead (stop approaching, every cycle) is a ratchet: each shallower cycle becomes the
/// new limit, and the body stays pinned where it happened to be least deep (a pole through HRP-2's chest:
/// the hand ended 0.33–0.45 m from a target it reaches within 2.5 cm with the floor). Below its floor (an
/// obstacle that moved in) the separation speed at the end of the period is at least min(c (d_f − d), v_r)
/// (`recovery_speed`, default 0: stop approaching, no push out), and the bound on d̈ is at most a_r
/// (`recovery_acceleration`) everywhere. The cap never binds on a state the damper keeps: there ḋ ≥ −c (d − d_f), so the bound is
/// at most c² (d − d_f) / (1 + cT/2) ≤ c ξ ≤ a_r (validate requires a_r ≥ c ξ); it binds only on states
/// the damper did not make — approaching faster than allowed, as when an obstacle appears — and the bound
/// stays continuous in d and ḋ. Why v_r = 0 by default: a separation demand is paid for by the whole body
/// whenever the link cannot move away (a stance leg through a pole, measured: falls for most v_r > 0 and
/// a_r tried); stopping the approach is always possible.

#include <limits>

namespace stride::collision {

/// Parameters of the damper. Units m, m/s, s.
struct DamperSettings {
  double margin = 0.02;          ///< d_s, the distance to keep (m, ≥ 0)
  double influence = 0.10;       ///< d_i, where the damper starts acting (m, > margin)
  double approach_speed = 0.2;   ///< ξ, the largest approach speed at d = d_i (m/s, > 0)
  double period = 0.005;         ///< T, the control period the command is held for (s, > 0, c T < 2)
  double recovery_speed = 0.0;   ///< v_r, the separation speed demanded below the floor at most (m/s, ≥ 0)
  /// a_r, the largest d̈ demanded (m/s², > 0): it stops a 1 m/s approach in 0.1 s.
  double recovery_acceleration = 10.0;
};

/// Throws std::invalid_argument naming the first parameter out of range (and c T < 2, a_r ≥ c ξ).
void validate(const DamperSettings& s);

/// The gain c = ξ / (d_i − d_s) [1/s].
double damperGain(const DamperSettings& s);

/// The floor d_f a pair is held above this cycle, from its distance d and the floor of the last cycle
/// (`previous`; NaN for a pair seen for the first time or whose obstacle slot was empty): d_s while the
/// pair is outside the margin (d ≥ d_s); for a pair found inside it, the distance it was found at, kept
/// until it leaves the margin — also when its obstacle moves (perception updates obstacles every cycle).
/// Always ≤ d_s.
double updateFloor(double d, double previous, const DamperSettings& s);

/// Lower bound on d̈ of the discretised damper for distance d and its rate ḋ, held above `floor`
/// (d_s, or a lower floor from updateFloor); −∞ when d ≥ d_i, at most a_r.
double damperAccelerationLowerBound(double d, double d_dot, const DamperSettings& s, double floor);

/// The same held above the margin d_s.
inline double damperAccelerationLowerBound(double d, double d_dot, const DamperSettings& s) {
  return damperAccelerationLowerBound(d, d_dot, s, s.margin);
}

}  // namespace stride::collision
