#pragma once
/// \file
/// Joint position limits (paper eq. 9) and joint velocity limits turned into bounds on the joint accelerations.

#include <Eigen/Core>

#include "stride/model/model.hpp"
#include "stride/wholebody/contact.hpp"

namespace stride::wholebody {

/// Parameters of the joint acceleration bounds.
struct JointLimitParameters {
  /// T (s): the position limits are imposed on q' + T q̇' + T²/2 q̈' (eq. 9). The publications do not give T;
  /// 0.1 s (one preview sample) is the default. Must be > 0.
  double horizon = 0.1;
  /// a_max (rad/s² or m/s²): every bound is also clipped into [−a_max, a_max] (the snapshot uses 50).
  /// kInfinity = no clipping. Must be > 0.
  double max_acceleration = kInfinity;
  /// Also impose the joints' velocity limits v_max = Joint::velocity_limit (the URDF's `velocity`):
  /// |q̇' + h q̈'| ≤ v_max.
  bool velocity_limits = true;
  /// h (s): the time over which the commanded acceleration is held before the next command. With the
  /// command held for Δt ≤ h (zero-order hold), v_next = q̇' + Δt q̈' moves at most the fraction Δt/h of the
  /// way to the limit, so it never crosses it, and a velocity beyond the limit returns with time constant
  /// ≈ h. h = Δt (deadbeat) binds only when the next cycle would otherwise cross the limit; 0.005 s is the
  /// control period of the shipped scenarios. Must be > 0.
  double velocity_horizon = 0.005;
};

/// Simple bounds on the nj joint accelerations q̈' (rad/s² or m/s²), per joint j:
///
/// position limits (eq. 9), q_min, q_max from the URDF:
///   p_lo = 2 (q_min − q' − T q̇') / T²,   p_hi = 2 (q_max − q' − T q̇') / T²;
/// velocity limits (with `velocity_limits`), |q̇' + h q̈'| ≤ v_max:
///   v_lo = (−v_max − q̇') / h,            v_hi = (v_max − q̇') / h;
/// the position bounds clamped into the velocity interval, then into [−a_max, a_max]:
///   lb = clamp(clamp(p_lo, v_lo, v_hi), −a_max, a_max),
///   ub = clamp(clamp(p_hi, v_lo, v_hi), −a_max, a_max).
///
/// Where both intervals overlap this is their intersection. Where they do not — only when the state
/// already violates a limit (for h ≤ T/2, a state within both limits always has a common point) — the
/// velocity limit wins: the box collapses onto the end of [v_lo, v_hi] nearest the position interval, i.e.
/// the joint moves toward its position range at v_max and no faster. The velocity limit is the actuator's
/// and applies at the next cycle; eq. 9 is a prediction under an acceleration held for T, which e.g. forbids
/// braking a joint that leaves its upper stop fast (braking would bring it back over the stop within T)
/// although braking to v_max is what the joint needs.
/// p_lo ≤ p_hi (q_min ≤ q_max), v_lo < v_hi (v_max > 0) and clamping is monotone, so lb ≤ ub always, even
/// when the state violates a limit; if even the strongest return needs more than a_max, both bounds are
/// −a_max or +a_max: the strongest admissible return, never an empty box.
/// Joints without a position limit (continuous, ±∞ sides) are bounded by their velocity limit alone; without
/// a velocity limit (v_max = ∞) by eq. 9 alone; without either, by ±a_max.
/// q: nq, v: nv; lb, ub: nj (entry j for joint j, i.e. variable 6 + j of q̈). No allocation.
/// Throws std::invalid_argument for T ≤ 0, h ≤ 0, a_max ≤ 0 or wrong sizes.
void jointAccelerationBounds(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& v, const JointLimitParameters& parameters,
                             Eigen::Ref<Eigen::VectorXd> lb, Eigen::Ref<Eigen::VectorXd> ub);

}  // namespace stride::wholebody
