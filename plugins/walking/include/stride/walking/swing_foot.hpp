/// \file
/// Swing-foot acceleration (eq. 16) and jerk (eq. 20) as affine functions of the preview variables.
///
/// Per axis, the cubic s(τ) from the current state (s₀, ṡ₀) that reaches the target s_l with zero
/// velocity after the remaining time l (thesis app. "swing foot"):
///
///   s̈₀ = 6 (s_l − s₀)/l² − 4 ṡ₀/l,        s⃛ = −12 (s_l − s₀)/l³ + 6 ṡ₀/l²  (constant along the cubic).
///
/// Horizontally s_l is the world position of the next footstep p₁ = p₀ + R₀ Δp̂₁, so both are affine in
/// Δp̂₁ and l = time to touchdown. Vertically the target is ground + step_height with l = time to the
/// middle of the single support during its first half, and the ground with l = time to touchdown
/// during its second half.
///
/// Touchdown policy (the gains grow as 1/l² and 1/l³): once the time to touchdown drops below
/// `min_remaining` (default 0.05 s), the footstep adaptation is frozen — Δp̂₁ is fixed (lb = ub) to its
/// value at that instant, see TouchdownFreeze and PreviewInput::freeze_next_step — and the rows no longer
/// depend on the variables. Two ways to produce them then:
///  - with a FrozenCubic (recommended): the cubic from the state at the freeze instant to the frozen
///    target (ground height, zero velocity) over the time then left is kept, and its acceleration is
///    played at the current time (feed-forward; no feedback gain at all near touchdown);
///  - without: l is clamped to `min_remaining` in both formulas (gains ≤ 6/l_min² and 12/l_min³). Each
///    cycle then plans to arrive l_min later than it will, so the foot lands with a residual velocity.
#pragma once

#include "stride/walking/preview.hpp"
#include "stride/walking/step_schedule.hpp"

#include <Eigen/Core>

namespace stride::walking {

/// Swing-foot parameters.
struct SwingFootParameters {
  double step_height = 0.07;    ///< apex height above the ground [m]
  double min_remaining = 0.05;  ///< l_min [s]: freeze the target and clamp l below this
};

/// Coefficients of an affine function of (s_l, s₀, ṡ₀): value = target·s_l + position·s₀ + velocity·ṡ₀.
struct CubicGains {
  double target = 0.0;
  double position = 0.0;
  double velocity = 0.0;
};

/// Gains of s̈₀ for remaining time l > 0: (6/l², −6/l², −4/l).
CubicGains cubicAccelerationGains(double l);
/// Gains of the (constant) jerk for remaining time l > 0: (−12/l³, 12/l³, 6/l²).
CubicGains cubicJerkGains(double l);

/// The swing-foot rows of one cycle.
struct SwingFootRows {
  bool active = false;        ///< false outside single support (then acceleration and jerk have 0 rows)
  bool frozen = false;        ///< the target is fixed (touchdown policy)
  double remaining_xy = 0.0;  ///< l used horizontally (after clamping) [s]
  double remaining_z = 0.0;   ///< l used vertically (after clamping) [s]
  double target_z = 0.0;      ///< vertical target [m]
  AffineRows acceleration;    ///< 3 rows: s̈₀ (x, y, z) [m/s²] — the right-hand side of eq. 16
  AffineRows jerk;            ///< 2 rows: s⃛ (x, y) [m/s³] — the objective of eq. 20
};

/// Sizes `rows` for previews with up to `capacity_cols` variables (allocates).
void reserveSwingFootRows(SwingFootRows& rows, int capacity_cols);

/// The cubic kept from the freeze instant (per axis s(τ) = a τ³ + b τ² + c τ + d, τ from the freeze).
struct FrozenCubic {
  bool valid = false;
  int step = -1;                 ///< support step during which it was planned
  double duration = 0.0;         ///< time to touchdown at the freeze instant [s]
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero(),
                  c = Eigen::Vector3d::Zero(), d = Eigen::Vector3d::Zero();
};

/// Fills `out` (sized by reserveSwingFootRows; no allocation).
/// `gait`: the current gait state; `preview`: the current preview (its footstepWorld(1) gives the target);
/// `position`, `velocity`: world swing-foot state s₀, ṡ₀; `ground`: ground height [m];
/// `frozen`: use `frozen_target` (world xy) as a constant target instead of the preview's footstep.
void swingFootRows(const GaitState& gait, const PointMassPreview& preview,
                   const Eigen::Vector3d& position, const Eigen::Vector3d& velocity, double ground,
                   const SwingFootParameters& parameters, bool frozen,
                   const Eigen::Vector2d& frozen_target, SwingFootRows& out, FrozenCubic* plan = nullptr);
/// With `plan`: when frozen, (re)plans once per step at the first frozen cycle and then plays it.

/// Remembers when the footstep adaptation is frozen near touchdown and at which value.
class TouchdownFreeze {
 public:
  explicit TouchdownFreeze(double min_remaining = 0.05) : min_remaining_(min_remaining) {}
  /// Call once per cycle with the gait state and the latest Δp̂₁ (e.g. from the previous solution).
  /// Freezes when single support has less than min_remaining left; unfreezes outside single support.
  /// Returns frozen().
  bool update(const GaitState& gait, const Eigen::Vector2d& latest_next_step);
  bool frozen() const { return frozen_; }
  /// The frozen Δp̂₁ (valid while frozen()).
  const Eigen::Vector2d& value() const { return value_; }

 private:
  double min_remaining_;
  bool frozen_ = false;
  int step_ = -1;
  Eigen::Vector2d value_ = Eigen::Vector2d::Zero();
};

}  // namespace stride::walking
