#pragma once
/// \file
/// Joint-space dynamics H(q) v̇ + h(q, v) = τ of the floating-base tree (paper eq. 1–2 layout:
/// rows 0..5 unactuated, rows 6.. actuated).

#include <Eigen/Core>

#include "stride/model/data.hpp"
#include "stride/model/model.hpp"

namespace stride {

/// Joint-space inertia matrix H(q) (nv×nv, symmetric, both triangles) into data.H by the composite rigid body
/// algorithm: Yᶜ_b = Y_b + Σ children, F = Yᶜ_b S_j, H(k, j) = S_kᵀ F for the joints k on the path from b to
/// the root (only that chain is visited). Entries of joints not on a common path stay 0. Updates the body
/// placements and data.body_inertia (not the frames).
const Eigen::MatrixXd& crba(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Bias vector h = C(q, v) v + g(q) (nv) into data.h: rnea with v̇ = 0.
const Eigen::VectorXd& nonLinearEffects(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                                        const Eigen::Ref<const Eigen::VectorXd>& v);

/// Inverse dynamics τ = H(q) a + h(q, v) (nv) into data.tau by the recursive Newton–Euler algorithm:
/// f_b = Y_b (A_b − [g; 0]) + V_b ×* Y_b V_b, f_λ += f_b, τ_j = S_jᵀ f_b; root rows [f; n_O − p × f].
/// Updates body placements, velocities, accelerations, inertias and forces in data (not the frames).
/// a = [p̈; ω̇; q̈] (nv).
const Eigen::VectorXd& rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& a);

/// Forward dynamics v̇ = H⁻¹(τ − h) (nv) into data.ddq, through the tree-sparse factorization H = Lᵀ D L
/// (factorizeInertia, solveInertia). Runs nonLinearEffects and crba. tau: nv (root rows: external generalized
/// forces, usually 0).
const Eigen::VectorXd& forwardDynamics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& v,
                                       const Eigen::Ref<const Eigen::VectorXd>& tau);

/// Factorizes data.H (from crba) as H = Lᵀ D L into data.H_factor, exploiting the tree: entry (i, j) of H is
/// non-zero only when one of i, j is an ancestor of the other, and the factorization keeps that pattern.
/// Cost Σ_k depth(k)² instead of nv³/3. H must be positive definite (every subtree has mass).
void factorizeInertia(const Model& model, Data& data);

/// Solves H x = b in place (x: nv, b on entry) with the factors of factorizeInertia.
void solveInertia(const Model& model, const Data& data, Eigen::Ref<Eigen::VectorXd> x);

/// H₁: the nj actuated rows of H (nj×nv view of data.H).
inline auto actuatedInertiaRows(const Model& model, const Data& data) { return data.H.bottomRows(model.nj); }
/// H₂: the 6 unactuated (root) rows of H (6×nv view of data.H).
inline auto unactuatedInertiaRows(const Data& data) { return data.H.topRows<6>(); }
/// h₁: the nj actuated entries of h (view of data.h).
inline auto actuatedBias(const Model& model, const Data& data) { return data.h.tail(model.nj); }
/// h₂: the 6 unactuated (root) entries of h (view of data.h).
inline auto unactuatedBias(const Data& data) { return data.h.head<6>(); }

}  // namespace stride
