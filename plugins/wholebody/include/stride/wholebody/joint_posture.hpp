#pragma once
/// \file
/// Joint PD objective (paper eq. 19): damping (K_p = 0) or a reference posture (K_p > 0).

#include <span>

#include <Eigen/Core>

#include "stride/model/model.hpp"

namespace stride::wholebody {

/// Joint PD, eq. 19, for every joint: q̈' + K_d q̇' − K_p (q'_ref − q') = 0 as nj rows
///   A_qdd q̈ = b,  A_qdd = [0_{nj×6} I_nj] (nj×nv),  b_j = K_p,j (q_ref,j − q'_j) − K_d,j q̇'_j.
/// Per-joint gains; K_p,j = 0 gives a damping-only row; critically damped: K_d = 2√K_p.
/// q: nq, v: nv, q_ref, kp, kd: nj (indexed by joint).
void jointPDRows(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                 const Eigen::Ref<const Eigen::VectorXd>& kp, const Eigen::Ref<const Eigen::VectorXd>& kd,
                 Eigen::Ref<Eigen::MatrixXd> A_qdd, Eigen::Ref<Eigen::VectorXd> b);

/// Same for the listed joints only: row r is joint joints[r] (A_qdd row r = e_{6 + joints[r]}ᵀ), and q_ref, kp, kd
/// are indexed by r (size joints.size()). A_qdd: joints.size()×nv, b: joints.size().
void jointPDRows(const Model& model, std::span<const JointIndex> joints, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                 const Eigen::Ref<const Eigen::VectorXd>& kp, const Eigen::Ref<const Eigen::VectorXd>& kd,
                 Eigen::Ref<Eigen::MatrixXd> A_qdd, Eigen::Ref<Eigen::VectorXd> b);

}  // namespace stride::wholebody
