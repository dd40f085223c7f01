#pragma once
/// \file
/// Centre of mass, its Jacobian and its acceleration bias.

#include <Eigen/Core>

#include "stride/model/data.hpp"
#include "stride/model/model.hpp"

namespace stride {

/// c = Σ m_b c_b / Σ m_b into data.com (and data.mass). Runs forwardKinematics(q).
const Vector3& centerOfMass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// 3×nv J_com into data.com_jacobian (and data.com): ċ = J_com v. Column of joint j =
/// (mᶜ_b s_lin − hᶜ_b × s_ang)/M with the subtree's mass mᶜ and first moment hᶜ; root columns [I₃, −[c − p]×].
/// Runs forwardKinematics(q).
const Matrix3X& jacobianCenterOfMass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// J̇_com q̇ into data.com_bias: c̈ at v̇ = 0, = (1/M) Σ m_b a_{c_b}. Runs forwardKinematics(q, v).
const Vector3& centerOfMassAccelerationBias(const Model& model, Data& data,
                                            const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const Eigen::Ref<const Eigen::VectorXd>& v);

}  // namespace stride
