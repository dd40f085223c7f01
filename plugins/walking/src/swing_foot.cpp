#include "stride/walking/swing_foot.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace stride::walking {

CubicGains cubicAccelerationGains(double l) {
  if (!(l > 0.0)) throw std::invalid_argument("cubicAccelerationGains: l must be > 0, got " + std::to_string(l));
  return {6.0 / (l * l), -6.0 / (l * l), -4.0 / l};
}

CubicGains cubicJerkGains(double l) {
  if (!(l > 0.0)) throw std::invalid_argument("cubicJerkGains: l must be > 0, got " + std::to_string(l));
  return {-12.0 / (l * l * l), 12.0 / (l * l * l), 6.0 / (l * l)};
}

void reserveSwingFootRows(SwingFootRows& rows, int capacity_cols) {
  rows.acceleration.reserve(3, capacity_cols);
  rows.jerk.reserve(2, capacity_cols);
}

void swingFootRows(const GaitState& gait, const PointMassPreview& preview,
                   const Eigen::Vector3d& s0, const Eigen::Vector3d& v0, double ground,
                   const SwingFootParameters& par, bool frozen, const Eigen::Vector2d& frozen_target,
                   SwingFootRows& out, FrozenCubic* plan) {
  if (!(par.min_remaining > 0.0))
    throw std::invalid_argument("swingFootRows: parameter 'min_remaining' must be > 0");
  const int n = preview.variables();
  if (out.acceleration.A.cols() < n || out.acceleration.A.rows() < 3 || out.jerk.A.rows() < 2)
    throw std::invalid_argument("swingFootRows: rows not sized; call reserveSwingFootRows first");
  out.active = gait.phase == Phase::Single && preview.steps() >= 1;
  out.frozen = frozen;
  out.acceleration.cols = out.jerk.cols = n;
  if (!out.active) {
    out.acceleration.rows = out.jerk.rows = 0;
    return;
  }
  out.acceleration.rows = 3;
  out.jerk.rows = 2;
  out.acceleration.matrix().setZero();
  out.jerk.matrix().setZero();

  if (frozen && plan) {
    if (!plan->valid || plan->step != gait.support_step) {
      // Cubic from the current state to (target, ground) at rest, over the time left (≥ 1 ms).
      const double l = std::max(gait.step_remaining, 1e-3);
      const Eigen::Vector3d target(frozen_target.x(), frozen_target.y(), ground);
      const Eigen::Vector3d delta = target - s0;
      plan->valid = true;
      plan->step = gait.support_step;
      plan->duration = l;
      plan->d = s0;
      plan->c = v0;
      plan->b = 3.0 * delta / (l * l) - 2.0 * v0 / l;
      plan->a = (v0 * l - 2.0 * delta) / (l * l * l);
    }
    const double tau = std::clamp(plan->duration - gait.step_remaining, 0.0, plan->duration);
    out.remaining_xy = out.remaining_z = gait.step_remaining;
    out.target_z = ground;
    out.acceleration.b.head<3>() = 2.0 * plan->b + 6.0 * tau * plan->a;
    out.jerk.b.head<2>() = 6.0 * plan->a.head<2>();
    return;
  }
  if (plan) plan->valid = false;

  // Horizontal: target p₁ = p₀ + R₀ Δp̂₁ (or the frozen constant), l = time to touchdown.
  const double l_xy = std::max(gait.step_remaining, par.min_remaining);
  const CubicGains ga = cubicAccelerationGains(l_xy), gj = cubicJerkGains(l_xy);
  out.remaining_xy = l_xy;
  const int c1 = preview.stepColumn(1);
  for (int a = 0; a < 2; ++a) {
    double target_const = frozen_target(a);
    if (!frozen) {
      // p₁ = p₀ + R₀ Δp̂₁: only the Δp̂₁ columns of footstep 1's map are non-zero.
      target_const = preview.footstepOffset(1)(a);
      const auto p1 = preview.footstepMatrix(1);
      out.acceleration.A.row(a).segment<2>(c1) = ga.target * p1.row(a).segment<2>(c1);
      out.jerk.A.row(a).segment<2>(c1) = gj.target * p1.row(a).segment<2>(c1);
    }
    out.acceleration.b(a) = ga.target * target_const + ga.position * s0(a) + ga.velocity * v0(a);
    out.jerk.b(a) = gj.target * target_const + gj.position * s0(a) + gj.velocity * v0(a);
  }

  // Vertical: up to the apex in the first half of the single support, down in the second half.
  const double half = 0.5 * gait.single_support_duration;
  const bool rising = gait.phase_elapsed < half;
  out.target_z = rising ? ground + par.step_height : ground;
  const double l_z = std::max(rising ? half - gait.phase_elapsed : gait.step_remaining, par.min_remaining);
  out.remaining_z = l_z;
  const CubicGains gz = cubicAccelerationGains(l_z);
  out.acceleration.b(2) = gz.target * out.target_z + gz.position * s0(2) + gz.velocity * v0(2);
}

bool TouchdownFreeze::update(const GaitState& gait, const Eigen::Vector2d& latest_next_step) {
  const bool near = gait.phase == Phase::Single && gait.step_remaining < min_remaining_;
  if (!near) {
    frozen_ = false;
    step_ = -1;
  } else if (!frozen_ || step_ != gait.support_step) {
    frozen_ = true;
    step_ = gait.support_step;
    value_ = latest_next_step;
  }
  return frozen_;
}

}  // namespace stride::walking
