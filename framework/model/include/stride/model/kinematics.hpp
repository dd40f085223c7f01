#pragma once
/// \file
/// Forward kinematics, frame Jacobians and frame acceleration biases.

#include <Eigen/Core>

#include "stride/model/data.hpp"
#include "stride/model/model.hpp"

namespace stride {

/// Placements of all bodies and frames: data.body_rotation/translation, frame_rotation/translation and the
/// joint motion subspaces data.motion_subspace. q: nq.
void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// As above, plus the spatial velocities V_b (data.body_velocity) and the spatial bias accelerations A_b at
/// q̈ = 0 (data.body_acceleration): V_b = V_λ + S_j q̇_j, A_b = A_λ + V_b ×ₘ S_j q̇_j,
/// root V₀ = [ṗ + p × ω; ω], A₀ = [ṗ × ω; 0]. q: nq, v: nv.
void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v);

/// As above with an acceleration a = [p̈; ω̇; q̈] (nv): A_b = A_λ + S_j q̈_j + V_b ×ₘ S_j q̇_j,
/// A₀ = [p̈ + ṗ × ω + p × ω̇; ω̇].
void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& a);

/// World placements of the frames only (after forwardKinematics of the bodies).
void updateFramePlacement(const Model& model, Data& data, FrameIndex frame);

/// 6×nv Jacobian of `frame`, world-aligned at the frame origin x, rows [linear; angular]:
/// column of joint j in the support of the frame = [S_lin + S_ang × x; S_ang]; root columns
/// [I₃, [p − x]×; 0, I₃]; all other columns 0. Needs forwardKinematics(q) and the frame's placement.
void frameJacobian(const Model& model, const Data& data, FrameIndex frame, Eigen::Ref<Matrix6X> J);

/// J̇q̇ of `frame`: classical acceleration of the frame origin and angular acceleration of the frame when
/// q̈ = 0, i.e. [A_lin + A_ang × x + ω × (v_O + ω × x); A_ang] from the body's spatial quantities.
/// Needs forwardKinematics(q, v).
Vector6 frameAccelerationBias(const Model& model, const Data& data, FrameIndex frame);

/// Velocity of `frame`: [linear velocity of the frame origin x; angular velocity], world-aligned, = J v;
/// from the body twist as [v_O + ω × x; ω]. Needs forwardKinematics(q, v).
Vector6 frameVelocity(const Model& model, const Data& data, FrameIndex frame);

/// Convenience: forwardKinematics(q), then the frame's placement and its Jacobian into data.frame_jacobian[frame].
void computeFrameJacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                          FrameIndex frame);

}  // namespace stride
