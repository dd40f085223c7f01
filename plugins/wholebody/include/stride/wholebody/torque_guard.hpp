#pragma once
/// \file
/// The guard on the joint torques a controller sends: clamped into the URDF's effort limits and, optionally,
/// into a largest change per second.

#include <limits>

#include <Eigen/Core>

#include "stride/model/model.hpp"

namespace stride::wholebody {

/// What the guard does.
struct TorqueGuardParameters {
  /// Clamp every τ_j into [−τ_max,j, τ_max,j], τ_max,j = Joint::effort_limit (URDF `effort`; ∞ without one).
  bool effort_limits = true;
  /// r (N·m/s or N/s): the largest change of any τ_j per second; ∞ = none. Must be > 0.
  double max_rate = std::numeric_limits<double>::infinity();
};

/// What one call of guardTorques changed.
struct TorqueGuardReport {
  int effort_clamped = 0;        ///< joints whose requested |τ_j| was above τ_max,j
  int rate_limited = 0;          ///< joints the rate limit held away from the effort-clamped request
  double max_effort_ratio = 0;   ///< largest |τ_j| / τ_max,j before the guard (0 if no joint has an effort)
  JointIndex worst_joint = -1;   ///< the joint of max_effort_ratio when it is > 1, else −1
};

/// Guards the nj joint torques τ (N·m or N), per joint j, with τ_max,j = Joint::effort_limit and r =
/// parameters.max_rate:
///
///   τ_j ← clamp(τ_j, τ_prev,j − r Δt, τ_prev,j + r Δt)   (when Δt > 0, r < ∞ and τ_prev,j is finite)
///   τ_j ← clamp(τ_j, −τ_max,j, τ_max,j)                  (when parameters.effort_limits)
///
/// Δt (s): time since τ_prev was sent; 0 (the first command) = nothing to compare with, no rate limit.
/// τ_prev (nj) is the previous guarded command, so |τ_prev,j| ≤ τ_max,j and the two intervals always
/// meet: the result is within both. A joint counts as effort_clamped when its request is above τ_max,j
/// (whatever the rate limit did), as rate_limited when the result differs from the request clamped to the
/// effort alone (the rate limit held it back).
/// A non-finite τ_j is left as it is (the caller's checks must see it; clamping would hide it).
/// max_effort_ratio is reported with or without effort_limits.
/// Throws std::invalid_argument for wrong sizes, r ≤ 0 or Δt < 0. No allocation.
TorqueGuardReport guardTorques(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& previous,
                               const TorqueGuardParameters& parameters, double dt, Eigen::Ref<Eigen::VectorXd> tau);

}  // namespace stride::wholebody
