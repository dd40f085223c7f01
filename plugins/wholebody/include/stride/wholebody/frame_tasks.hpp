#pragma once
/// \file
/// Acceleration-level tasks on a frame: position with a saturated PD (paper eq. 17), orientation (eq. 18) and the
/// swing-foot translation coupling to footstep variables (eq. 16). All rows are world-aligned at the frame origin.

#include <Eigen/Core>

#include "stride/model/data.hpp"
#include "stride/model/model.hpp"
#include "stride/wholebody/contact.hpp"

namespace stride::wholebody {

/// Gains of the saturated PD of a position task.
struct PositionGains {
  double kp = 25.0;   ///< K_p (1/s²)
  double kd = 10.0;   ///< K_d (1/s); 2√K_p = critically damped
  /// v_max (m/s): bound on the norm of the PD's desired velocity (see saturatedPD); kInfinity = none.
  double max_velocity = kInfinity;
  /// a_max (m/s²): bound on the norm of the commanded acceleration π; kInfinity = none.
  double max_acceleration = kInfinity;
};

/// Desired motion of a point: position p*, velocity ṗ* and feed-forward acceleration p̈* (world).
struct PositionReference {
  Vector3 position = Vector3::Zero();      ///< p* (m)
  Vector3 velocity = Vector3::Zero();      ///< ṗ* (m/s)
  Vector3 acceleration = Vector3::Zero();  ///< p̈* (m/s²)
};

/// The saturated PD π of eq. 17, written as a velocity-saturated PD (the desired velocity is saturated, so a far
/// target is approached at bounded speed with no overshoot from the saturation):
///   v_d = ṗ* + (K_p / K_d)(p* − p),   v_d ← v_d · min(1, v_max / ‖v_d‖),
///   π   = p̈* + K_d (v_d − ṗ),          π   ← π · min(1, a_max / ‖π‖).
/// Without saturation (v_max = a_max = ∞) this is exactly π = p̈* + K_p (p* − p) + K_d (ṗ* − ṗ).
/// K_d = 0 is allowed only with v_max = ∞ (then π = p̈* + K_p (p* − p) − 0). Norms are Euclidean over the 3 axes,
/// so the direction is kept. Throws std::invalid_argument for negative gains, non-positive limits, or K_d = 0 with
/// a finite v_max.
Vector3 saturatedPD(const PositionGains& gains, const PositionReference& reference, const Vector3& position,
                    const Vector3& velocity);

/// Frame position task, eq. 17: J_lin q̈ + J̇_lin q̇ = π, 3 rows
///   A_qdd q̈ = b,  A_qdd = J_f[0:3, :] (3×nv),  b = π − J̇_lin q̇ (3),
/// with π = saturatedPD(gains, reference, x_f, J_lin v) at the frame origin x_f. Usable for any frame (hand,
/// head, ...). Needs data.frame_translation/jacobian/bias[frame] (computeCycleTerms with `frame`). v: nv.
void framePositionTaskRows(const Model& model, const Data& data, FrameIndex frame,
                           const Eigen::Ref<const Eigen::VectorXd>& v, const PositionReference& reference,
                           const PositionGains& gains, Eigen::Ref<Eigen::MatrixXd> A_qdd,
                           Eigen::Ref<Eigen::VectorXd> b);

/// Gains and reference of an orientation task.
struct OrientationReference {
  Matrix3 rotation = Matrix3::Identity();          ///< R* (world orientation of the frame)
  Vector3 angular_velocity = Vector3::Zero();      ///< ω* (world)
  Vector3 angular_acceleration = Vector3::Zero();  ///< ω̇* (world)
  double kp = 25.0;  ///< K_p (1/s²)
  double kd = 10.0;  ///< K_d (1/s)
  /// α_max (rad/s²): bound on the norm of the commanded angular acceleration π_ω; kInfinity = none.
  double max_acceleration = kInfinity;
};

/// Frame orientation task, eq. 18 (torso; swing foot, eq. 16's zero angular part with ω* = ω̇* = 0):
///   J_ang q̈ + J̇_ang q̇ = π_ω,  π_ω = ω̇* + K_p log(R* Rᵀ) + K_d (ω* − ω),  π_ω ← π_ω · min(1, α_max / ‖π_ω‖),
///   A_qdd q̈ = b,  A_qdd = J_f[3:6, :] (3×nv),  b = π_ω − J̇_ang q̇ (3),  ω = J_ang v.
/// log(R* Rᵀ) is the world rotation vector from the current to the desired orientation (logSO3). The
/// saturation keeps the axis of π_ω (as saturatedPD's a_max does); α_max = ∞ is eq. 18 exactly. On the
/// walking hierarchy's torso a finite α_max costs balance (docs/performance.md, "The rank threshold after a
/// push").
/// Needs data.frame_rotation/jacobian/bias[frame] (computeCycleTerms with `frame`). v: nv. Throws
/// std::invalid_argument for negative gains or α_max ≤ 0.
void frameOrientationTaskRows(const Model& model, const Data& data, FrameIndex frame,
                              const Eigen::Ref<const Eigen::VectorXd>& v, const OrientationReference& reference,
                              Eigen::Ref<Eigen::MatrixXd> A_qdd, Eigen::Ref<Eigen::VectorXd> b);

/// Swing-foot translation coupling, eq. 16: J_lin q̈ + J̇_lin q̇ = s̈₀ with s̈₀ = B y + c affine in other decision
/// variables y (k of them, e.g. the next footstep Δp̂; B and c come from the swing-foot polynomial), 3 rows
///   A_qdd q̈ + A_y y = rhs,  A_qdd = J_f[0:3, :] (3×nv),  A_y = −B (3×k),  rhs = c − J̇_lin q̇ (3).
/// B: 3×k, c: 3. k = 0 is allowed (fixed target). Needs data.frame_jacobian/bias[frame] (computeCycleTerms).
void swingFootCouplingRows(const Model& model, const Data& data, FrameIndex frame,
                           const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::VectorXd>& c,
                           Eigen::Ref<Eigen::MatrixXd> A_qdd, Eigen::Ref<Eigen::MatrixXd> A_y,
                           Eigen::Ref<Eigen::VectorXd> rhs);

}  // namespace stride::wholebody
