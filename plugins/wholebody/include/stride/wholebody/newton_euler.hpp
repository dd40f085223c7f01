#pragma once
/// \file
/// Newton–Euler rows of the floating base (paper eq. 2) and the contact generalized forces J_cᵀ f.

#include <span>

#include <Eigen/Core>

#include "stride/model/data.hpp"
#include "stride/model/model.hpp"
#include "stride/wholebody/contact.hpp"

namespace stride::wholebody {

/// Generalized force of the contact wrenches (nv): Σ_i J_iᵀ T_i E_i w_i, with J_i the 6×nv Jacobian of sole frame i
/// (world-aligned at the sole origin, rows [linear; angular]) and T_i E_i the worldWrenchMap. Its first 6 entries
/// are [Σ f_i; Σ ((x_i − p) × f_i + n_i)]: force and moment about the root origin p, as the root rows of rnea.
/// Needs data.frame_jacobian and data.frame_rotation of every sole (computeCycleTerms with the sole frames).
/// wrenches: 7M, contact i at 7i. out: nv.
void contactGeneralizedForce(const Model& model, const Data& data, std::span<const Contact> contacts,
                             const Eigen::Ref<const Eigen::VectorXd>& wrenches, Eigen::Ref<Eigen::VectorXd> out);

/// Newton–Euler equations of the whole robot, eq. 2: H₂ q̈ + h₂ = J_{c,2}ᵀ f, written as the 6 equality rows
///   A_qdd q̈ + A_wrench w = b,   A_qdd = H₂ (6×nv),   A_wrench = [−J_{1,2}ᵀ T₁E₁ … −J_{M,2}ᵀ T_M E_M] (6×7M),
///   b = −h₂ (6),
/// where J_{i,2} = J_i[:, 0:6] = [I₃ [p − x_i]×; 0 I₃] (root columns of the sole Jacobian), so
/// J_{i,2}ᵀ [f; n] = [f; (x_i − p) × f + n]. Rows 0-2 are the linear momentum balance (world axes), rows 3-5 the
/// angular one about the root origin p. M = contacts.size() may be 0 (flight phase).
/// Needs data.H, data.h, data.frame_jacobian and data.frame_rotation of the soles (computeCycleTerms).
void newtonEulerRows(const Model& model, const Data& data, std::span<const Contact> contacts,
                     Eigen::Ref<Eigen::MatrixXd> A_qdd, Eigen::Ref<Eigen::MatrixXd> A_wrench,
                     Eigen::Ref<Eigen::VectorXd> b);

/// Rows written by newtonEulerRows.
inline constexpr int kNewtonEulerRows = 6;

}  // namespace stride::wholebody
