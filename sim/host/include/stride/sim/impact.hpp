#pragma once
/// \file
/// Velocity jumps of a robot whose stance feet stay on the ground (the paper's eq. 23-24), used by the
/// ideal engine for pushes and to keep stance feet still.

#include <stride/model/data.hpp>
#include <stride/model/model.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <vector>

namespace stride::sim {

/// Solves the impact equations for q̇⁺ (nv) and the contact impulses r_c (6 per contact frame):
///
///     H (q̇⁺ − q̇⁻) = J_cᵀ r_c + J_dᵀ r_d,     J_c q̇⁺ = 0,
///
/// H = H(q) (nv×nv, crba; factored as Lᵀ D L on the tree, factorizeInertia), J_c the stacked 6×nv
/// Jacobians of the contact frames (rigid flat feet: linear and angular velocity zero), J_d the 3×nv
/// linear Jacobian of the pushed frame at its origin and r_d the push impulse [N·s] (world frame). With the Schur complement S = J_c H⁻¹ J_cᵀ (6k×6k):
///     r_c = −S⁻¹ J_c (q̇⁻ + H⁻¹ J_dᵀ r_d),  q̇⁺ = q̇⁻ + H⁻¹ (J_cᵀ r_c + J_dᵀ r_d).
/// With r_d = 0 this is the H-metric projection of q̇⁻ onto {J_c q̇ = 0} (a perfectly inelastic touch-down).
/// Buffers are sized for up to `max_contacts` contacts at construction.
class ImpactSolver {
 public:
  ImpactSolver(const Model& model, int max_contacts);
  /// q: nq, v_minus: nv; contacts: frame indices (≤ max_contacts); push_frame < 0 means no push.
  /// Results in velocity() (nv) and contactImpulse() (6·contacts.size(), [force; moment] per contact at
  /// its frame origin, world axes).
  void solve(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
             const Eigen::Ref<const Eigen::VectorXd>& v_minus, const std::vector<FrameIndex>& contacts,
             FrameIndex push_frame, const Eigen::Vector3d& r_d);
  const Eigen::VectorXd& velocity() const { return v_plus_; }
  Eigen::Ref<const Eigen::VectorXd> contactImpulse() const { return r_c_.head(contacts_ * 6); }

 private:
  Eigen::LDLT<Eigen::MatrixXd> s_ldlt_;
  /// X ← L⁻ᵀ X and x ← L⁻¹ x with the unit lower factor L of H = Lᵀ D L (factorizeInertia).
  static void applyInverseFactorTransposed(const Data& data, Eigen::Ref<Eigen::MatrixXd> X);
  static void applyInverseFactor(const Data& data, Eigen::Ref<Eigen::VectorXd> x);

  Eigen::MatrixXd Jc_, W_, DinvW_, S_;
  Matrix6X J_;
  Eigen::VectorXd Dinv_, rhs_, v_plus_, r_c_, tmp_;
  int contacts_ = 0;
};

/// Centre of pressure on z = 0 of the total external wrench that makes the robot move with q̈ (the ground
/// reaction of the ideal engine, whose contacts are kinematic). The unactuated rows of the dynamics fix
/// the resultant: [H q̈ + h]_base = Σ_i J_i,baseᵀ w_i = [F; N_p] with F the total force and N_p its moment
/// about the root origin p; about the world origin N = N_p + p × F and the CoP is (−N_y/F_z, N_x/F_z).
/// q: nq, v: nv, qdd: nv. Returns false (cop untouched) when F_z ≤ 1e-6 N (no support).
bool groundReactionCop(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& qdd,
                       Eigen::Vector2d& cop);

}  // namespace stride::sim
