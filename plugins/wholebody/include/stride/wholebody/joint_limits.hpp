#pragma once
/// \file
/// Joint position limits turned into bounds on the joint accelerations (paper eq. 9).

#include <Eigen/Core>

#include "stride/model/model.hpp"
#include "stride/wholebody/contact.hpp"

namespace stride::wholebody {

/// Parameters of eq. 9.
struct JointLimitParameters {
  /// T (s): the limits are imposed on q' + T q̇' + T²/2 q̈'. The publications do not give T; 0.1 s (one preview
  /// sample) is the default. Must be > 0.
  double horizon = 0.1;
  /// a_max (rad/s² or m/s²): every bound is also clipped into [−a_max, a_max] (the snapshot uses 50).
  /// kInfinity = no clipping. Must be > 0.
  double max_acceleration = kInfinity;
};

/// Simple bounds on the nj joint accelerations q̈' (eq. 9):
///   lb_raw = 2 (q_min − q' − T q̇') / T²,   ub_raw = 2 (q_max − q' − T q̇') / T²,
///   lb = clamp(lb_raw, −a_max, a_max),     ub = clamp(ub_raw, −a_max, a_max).
/// lb_raw ≤ ub_raw always (q_min ≤ q_max) and clamping is monotone, so lb ≤ ub always, even when the state
/// already violates a limit: e.g. q' > q_max gives ub_raw < 0 (the joint is driven back); if even that needs
/// more than a_max, both bounds are clamped to −a_max: the strongest admissible return, never an empty box.
/// Joints without a limit (continuous, ±∞ sides) get ±a_max on that side.
/// q: nq, v: nv; lb, ub: nj (entry j for joint j, i.e. variable 6 + j of q̈).
/// Throws std::invalid_argument for T ≤ 0, a_max ≤ 0 or wrong sizes.
void jointAccelerationBounds(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& v, const JointLimitParameters& parameters,
                             Eigen::Ref<Eigen::VectorXd> lb, Eigen::Ref<Eigen::VectorXd> ub);

}  // namespace stride::wholebody
