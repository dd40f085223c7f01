#pragma once
/// \file
/// Work space and results of the rigid-body algorithms; sized once from a Model, then reused allocation-free.

#include <vector>

#include <Eigen/Core>

#include "stride/model/model.hpp"
#include "stride/model/spatial.hpp"

namespace stride {

/// Everything the algorithms compute. Spatial quantities are in world axes about the world origin
/// (see spatial.hpp). Members are filled by the algorithm named in their comment.
struct Data {
  /// Allocates every buffer for `model`; no algorithm allocates afterwards.
  explicit Data(const Model& model);

  // --- forwardKinematics -----------------------------------------------------------------------------
  std::vector<Matrix3> body_rotation;      ///< ⁰R_b, world orientation of each body frame
  std::vector<Vector3> body_translation;   ///< ⁰p_b, world position of each body frame origin (m)
  std::vector<Matrix3> frame_rotation;     ///< ⁰R_f of each frame
  std::vector<Vector3> frame_translation;  ///< ⁰p_f of each frame (m)
  std::vector<Vector6> motion_subspace;    ///< S_j (per joint): [p × a; a] revolute, [a; 0] prismatic; a world axis
  std::vector<Vector6> body_velocity;      ///< V_b = [v_O; ω] spatial velocity (when v given)
  std::vector<Vector6> body_acceleration;  ///< A_b spatial acceleration for the given q̈ (q̈ = 0: the bias)

  // --- dynamics --------------------------------------------------------------------------------------
  std::vector<SpatialInertia> body_inertia;       ///< Y_b about the world origin
  std::vector<SpatialInertia> composite_inertia;  ///< Yᶜ_b = Σ_{k ∈ subtree(b)} Y_k (crba)
  std::vector<Vector6> body_force;                ///< f_b, net force transmitted by the joint of b (rnea)
  std::vector<Vector6> composite_force;           ///< Yᶜ_b S_j (crba)
  Eigen::MatrixXd H;    ///< nv×nv joint-space inertia matrix (crba); symmetric, both triangles filled
  Eigen::VectorXd h;    ///< nv bias C(q,q̇)q̇ + g(q) (nonLinearEffects)
  Eigen::VectorXd tau;  ///< nv generalized forces (rnea)
  Eigen::VectorXd ddq;  ///< nv accelerations (forwardDynamics)
  /// Tree-sparse factorization H = Lᵀ D L of forwardDynamics: D on the diagonal, the unit lower-triangular L
  /// below it; entries outside the ancestor pattern of H stay 0 (no fill-in).
  Eigen::MatrixXd H_factor;
  std::vector<int> dof_parent;  ///< λ(i): parent velocity index of i in the tree (root block a chain), −1 for 0

  // --- centre of mass --------------------------------------------------------------------------------
  double mass = 0.0;                    ///< total mass (kg)
  Vector3 com = Vector3::Zero();        ///< c, world position of the centre of mass (m)
  Matrix3X com_jacobian;                ///< 3×nv J_com, ċ = J_com v
  Vector3 com_bias = Vector3::Zero();   ///< J̇_com q̇, c̈ = J_com v̇ + J̇_com q̇

  // --- frames ----------------------------------------------------------------------------------------
  std::vector<Matrix6X> frame_jacobian;  ///< per frame 6×nv J_f (filled for the frames asked for)
  std::vector<Vector6> frame_bias;       ///< per frame J̇_f q̇ = [classical linear; angular] acceleration at q̈=0
};

}  // namespace stride
