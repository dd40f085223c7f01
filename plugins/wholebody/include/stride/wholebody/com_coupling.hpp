#pragma once
/// \file
/// Coupling of the whole body to the point-mass preview through the CoM (paper eq. 15) and the CoM height row.

#include <Eigen/Core>

#include "stride/model/data.hpp"
#include "stride/model/model.hpp"

namespace stride::wholebody {

/// CoM coupling, eq. 15 (x, y): J_com^{xy} q̈ + J̇_com^{xy} q̇ = c̈₀^{xy}, as 2 equality rows
///   A_qdd q̈ + A_com c̈₀ = b,  A_qdd = J_com[0:2, :] (2×nv),  A_com = −I₂ (2×2),  b = −J̇_com^{xy} q̇ (2).
/// c̈₀ is the decision variable shared with the preview. Needs data.com_jacobian and data.com_bias
/// (computeCycleTerms).
void comCouplingRows(const Model& model, const Data& data, Eigen::Ref<Eigen::MatrixXd> A_qdd,
                     Eigen::Ref<Eigen::MatrixXd> A_com, Eigen::Ref<Eigen::VectorXd> b);

/// Gains and reference of the CoM height row.
struct ComHeightReference {
  double height = 0.8145;  ///< z_ref (m); default: half-sitting CoM height of the HRP-2 model
  double kp = 100.0;       ///< K_p (1/s²)
  double kd = 20.0;        ///< K_d (1/s); 2√K_p = critically damped
};

/// CoM height (thesis): J_com^z q̈ + J̇_com^z q̇ = K_p (z_ref − c_z) − K_d ċ_z, one equality row
///   A_qdd q̈ = b,  A_qdd = J_com[2, :] (1×nv),  b = K_p (z_ref − c_z) − K_d J_com^z v − J̇_com^z q̇ (1).
/// Needs data.com, data.com_jacobian, data.com_bias (computeCycleTerms). v: nv.
void comHeightRow(const Model& model, const Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
                  const ComHeightReference& reference, Eigen::Ref<Eigen::MatrixXd> A_qdd,
                  Eigen::Ref<Eigen::VectorXd> b);

}  // namespace stride::wholebody
