#pragma once
/// \file
/// Joint torques from the actuated rows of the dynamics (paper eq. 1, first block) and their limits.

#include <span>

#include <Eigen/Core>

#include "stride/model/data.hpp"
#include "stride/model/model.hpp"
#include "stride/wholebody/contact.hpp"

namespace stride::wholebody {

/// τ = H₁ q̈ + h₁ − J_{c,1}ᵀ f (nj): the torques that realise (q̈, w) once eq. 2 holds, with
/// J_{c,1}ᵀ f = Σ_i J_i[:, 6:]ᵀ T_i E_i w_i. qdd: nv, wrenches: 7M, tau: nj.
/// Needs data.H, data.h, data.frame_jacobian and data.frame_rotation of the soles (computeCycleTerms).
void jointTorques(const Model& model, const Data& data, std::span<const Contact> contacts,
                  const Eigen::Ref<const Eigen::VectorXd>& qdd, const Eigen::Ref<const Eigen::VectorXd>& wrenches,
                  Eigen::Ref<Eigen::VectorXd> tau);

/// Torque limits −τ_max ≤ τ ≤ τ_max (τ_max = scale · Joint::effort_limit) as nj general rows
///   lb ≤ A_qdd q̈ + A_wrench w ≤ ub,  A_qdd = H₁ (nj×nv),  A_wrench = [−J_{1,1}ᵀ T₁E₁ …] (nj×7M),
///   lb = −τ_max − h₁,  ub = τ_max − h₁   (±∞ for joints without an effort limit).
/// Needs the same data as jointTorques. scale in (0, 1] keeps a margin below the rated effort.
void torqueLimitRows(const Model& model, const Data& data, std::span<const Contact> contacts,
                     Eigen::Ref<Eigen::MatrixXd> A_qdd, Eigen::Ref<Eigen::MatrixXd> A_wrench,
                     Eigen::Ref<Eigen::VectorXd> lb, Eigen::Ref<Eigen::VectorXd> ub, double scale = 1.0);

}  // namespace stride::wholebody
