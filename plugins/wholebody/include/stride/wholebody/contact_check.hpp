#pragma once
/// \file
/// The check of a contact the controller assumes: a sole the support state says is on the ground must not
/// move. Measured from the state alone (q, v through the model), so it holds on any robot or simulator.

#include "stride/model/spatial.hpp"
#include "stride/wholebody/contact.hpp"

namespace stride::wholebody {

/// Largest speed of the four corners of the sole rectangle [m/s]:
///
///   max_i ‖v + ω × R c_i‖,   c_i = (x, y, 0), x ∈ {x_min, x_max}, y ∈ {y_min, y_max} (sole frame),
///
/// with `twist` = [v; ω] the sole frame's velocity (world-aligned at its origin, = J_f q̇) and `rotation` R
/// the sole's orientation. A sole flat on the ground has 0; a sole sliding, sinking or tipping over an edge
/// has a corner that moves. A non-finite twist gives a non-finite speed. No allocation.
double soleCornerSpeed(const Vector6& twist, const Matrix3& rotation, const ContactParameters& rectangle);

/// When an assumed contact counts as missing: its sole's corner speed above `speed` for `cycles`
/// consecutive cycles in support.
struct MissingContactParameters {
  double speed = kInfinity;  ///< m/s, > 0; ∞: never
  int cycles = 1;            ///< ≥ 1
};

/// Consecutive cycles a support's sole has moved, after this cycle: `previous` + 1 when the surface is in
/// support and `corner_speed` is above `parameters.speed` (a NaN speed counts as moving), else 0.
int movingSupportCycles(int previous, bool in_support, double corner_speed, const MissingContactParameters& parameters);

/// Whether a support whose sole has moved for `moving_cycles` consecutive cycles counts as missing.
inline bool contactMissing(int moving_cycles, const MissingContactParameters& parameters) {
  return moving_cycles >= parameters.cycles;
}

}  // namespace stride::wholebody
