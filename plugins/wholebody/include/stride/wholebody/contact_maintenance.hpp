#pragma once
/// \file
/// A support foot does not move: paper eq. 8.

#include <Eigen/Core>

#include "stride/model/data.hpp"
#include "stride/model/model.hpp"

namespace stride::wholebody {

/// Contact maintenance, eq. 8: J_c q̈ + J̇_c q̇ = a_c (a_c = 0 for a fixed contact) as 6 equality rows
///   A_qdd q̈ = b,  A_qdd = J_c (6×nv, rows [linear; angular], world-aligned at the sole origin),
///   b = a_c − J̇_c q̇ (6).
/// a_c lets the caller add a stabilising term (e.g. −K_d v_c against drift); pass zero for eq. 8 as published.
/// Needs data.frame_jacobian[frame] and data.frame_bias[frame] (computeCycleTerms with `frame`).
void contactMaintenanceRows(const Model& model, const Data& data, FrameIndex frame, Eigen::Ref<Eigen::MatrixXd> A_qdd,
                            Eigen::Ref<Eigen::VectorXd> b, const Vector6& a_c = Vector6::Zero());

/// Rows written by contactMaintenanceRows.
inline constexpr int kContactMaintenanceRows = 6;

}  // namespace stride::wholebody
