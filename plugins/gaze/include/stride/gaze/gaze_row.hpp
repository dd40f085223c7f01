#pragma once
/// \file
/// Gaze (visual-servoing) task: point the optical axis of a camera frame at a 3-D point.
///
/// Notation (world frame unless stated). Camera frame f with rotation R and origin p (data.frame_rotation/
/// translation[f]); optical axis a_c (unit, camera frame); image axes u₁, u₂ (camera frame, see imageAxes)
/// so that (a_c, u₁, u₂) is right-handed and orthonormal; P = [u₁ᵀ; u₂ᵀ] (2×3). Target t (position, velocity ṫ,
/// acceleration ẗ). Direction to the target r = t − p, ρ = ‖r‖, d = r/ρ, and in the camera frame u = Rᵀd.
///
/// Error (2 rows): the rotation vector of the smallest rotation taking the optical axis onto the direction of
/// the target, in image coordinates,
///
///     e = θ · n = h(c) · P u,    c = a_cᵀu = cos θ,   θ ∈ [0, π],   h(c) = θ / sin θ,
///
/// n = P u / ‖P u‖ the unit direction of the target in the image. ‖e‖ = θ is the angle between the optical axis
/// and the target direction, whatever its size: unlike sin θ (the components of a × d, or of d in the image
/// plane), e has no second zero at d = −a and its Jacobian keeps full rank for every θ < π, so a target behind
/// the camera is turned to, not pushed away. It is undefined only at d = −a (θ = π, any n); there the error is
/// taken as π along u₁ (the direction is rotated by 1e-6 rad toward u₁ before evaluating).
///
/// Derivatives. E(u) = h(aᵀu) P u is smooth on the sphere minus −a, so with G = ∂E/∂u = h P + h' P u aᵀ (2×3)
///
///     ė = G u̇,                                 u̇ = Rᵀ(ḋ − ω × d),  ḋ = (I − d dᵀ) ṙ / ρ,  ṙ = ṫ − ṗ,
///     ë = G ü + 2 h' (aᵀu̇) P u̇ + h'' (aᵀu̇)² P u,
///     ü = Rᵀ(d̈ − ω̇ × d − 2 ω × ḋ + ω × (ω × d)),
///     d̈ = (I − d dᵀ) r̈ / ρ − 2 ḋ ρ̇ / ρ − d (ḋᵀṙ) / ρ,   ρ̇ = dᵀṙ,   r̈ = ẗ − p̈,
///
/// with ṗ, ω = J_f v and p̈, ω̇ = J_f q̈ + J̇_f q̇ (classical, world-aligned). ü is affine in q̈, hence
///
///     ë = J_e q̈ + β,   J_e = G Rᵀ [ −(I − d dᵀ) J_lin / ρ + [d]× J_ang ]  (2×nv),
///     β = ë at q̈ = 0 (frame acceleration bias, target velocity and acceleration, the curvature of E),
///
/// and ė = J_e v + G Rᵀ (I − d dᵀ) ṫ / ρ (J_e is also the velocity Jacobian).

#include <limits>

#include <Eigen/Core>

#include "stride/model/data.hpp"
#include "stride/model/model.hpp"

namespace stride::gaze {

/// The point looked at: position, velocity and acceleration (world).
struct GazeTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< t (m)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< ṫ (m/s)
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< ẗ (m/s²)
};

/// Image axes (u₁, u₂) completing the unit optical axis a_c (camera frame) to a right-handed orthonormal basis
/// (a_c, u₁, u₂): u₁ = normalize(e_z × a_c) (for a_c = x: u₁ = y, "left"; u₂ = z, "up"), or, when a_c is
/// parallel to e_z, u₁ = normalize(a_c × e_x); u₂ = a_c × u₁. Returned as the rows of P (2×3).
/// Throws std::invalid_argument when ‖axis‖ is not 1 within 1e-9.
Eigen::Matrix<double, 2, 3> imageAxes(const Eigen::Vector3d& axis);

/// Everything the gaze task needs at one state. Sized once (allocation in the constructor only).
struct GazeKinematics {
  /// jacobian is 2×nv.
  explicit GazeKinematics(int nv = 0);
  Eigen::Vector2d error = Eigen::Vector2d::Zero();       ///< e = θ n (rad), image coordinates (u₁, u₂)
  double angle = 0.0;                                    ///< θ = ‖e‖ (rad), angle between axis and target
  double distance = 0.0;                                 ///< ρ (m)
  Eigen::Vector2d error_rate = Eigen::Vector2d::Zero();  ///< ė (rad/s)
  Eigen::Matrix<double, 2, Eigen::Dynamic> jacobian;     ///< J_e (2×nv), ë = J_e q̈ + bias
  Eigen::Vector2d bias = Eigen::Vector2d::Zero();        ///< β = ë at q̈ = 0 (rad/s²)
};

/// Gaze error, its rate, Jacobian and acceleration bias (see the file comment) for camera frame `frame` with
/// unit optical axis `axis` (camera frame) and target `target`, at velocity v (nv).
/// Needs data.frame_rotation/translation/jacobian/bias[frame] (computeCycleTerms with `frame`).
/// Throws std::invalid_argument when the target is within 1e-6 m of the camera, ‖axis‖ ≠ 1, or sizes differ.
/// No allocation.
void gazeKinematics(const Model& model, const Data& data, FrameIndex frame, const Eigen::Vector3d& axis,
                    const GazeTarget& target, const Eigen::Ref<const Eigen::VectorXd>& v, GazeKinematics& out);

/// The same error, rate, Jacobian and bias for a fixed world direction instead of a point (a point at infinity:
/// d = `direction`, ḋ = d̈ = 0, so J_e = G Rᵀ [d]× J_ang and only the frame's rotation matters): aligns the
/// frame's `axis` (unit, frame coordinates) with `direction` (unit, world), 2 rows — e.g. a torso kept upright
/// (axis = direction = e_z) with its yaw left free. distance is +∞. Throws std::invalid_argument when an axis
/// is not unit or sizes differ. No allocation.
void axisDirectionKinematics(const Model& model, const Data& data, FrameIndex frame, const Eigen::Vector3d& axis,
                             const Eigen::Vector3d& direction, const Eigen::Ref<const Eigen::VectorXd>& v,
                             GazeKinematics& out);

/// Gains of the gaze PD.
struct GazeGains {
  double kp = 25.0;   ///< K_p (1/s²)
  double kd = 10.0;   ///< K_d (1/s)
  /// Bound on the norm of the desired error rate v_d (rad/s); infinity = none.
  double max_velocity = std::numeric_limits<double>::infinity();
};

/// Acceleration-level gaze row (2 rows):  J_e q̈ = π − β,
///   π = K_d (v_d − ė),  v_d = −(K_p / K_d) e · min(1, v_max / ‖(K_p / K_d) e‖)   (K_d > 0),
///   π = −K_p e                                                                  (K_d = 0, v_max = ∞),
/// i.e. π = −K_p e − K_d ė without saturation. A_qdd: 2×nv, b: 2. `k` must hold gazeKinematics of this state.
/// Throws std::invalid_argument for negative gains, v_max ≤ 0, or K_d = 0 with a finite v_max.
void gazeTaskRows(const GazeKinematics& k, const GazeGains& gains, Eigen::Ref<Eigen::MatrixXd> A_qdd,
                  Eigen::Ref<Eigen::VectorXd> b);

}  // namespace stride::gaze
