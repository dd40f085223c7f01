#pragma once
// Internal backward sweeps shared by crba, rnea and computeCycleTerms (not installed).

#include "forward_pass.hpp"

namespace stride::detail {

// One step of the composite-rigid-body sweep for body b (its subtree is complete): column 6+j of H and its
// mirror, F = Yᶜ_b S_j kept in data.composite_force[b] for the CoM Jacobian; then Yᶜ_λ += Yᶜ_b.
inline void crbaStep(const Model& model, Data& data, BodyIndex bi) {
  const auto b = static_cast<std::size_t>(bi);
  const JointIndex j = bi - 1;
  const int vj = Model::idxV(j);
  const SpatialInertia& Yc = data.composite_inertia[b];
  const Vector6& S = data.motion_subspace[static_cast<std::size_t>(j)];
  // F = Yᶜ S as two 3-vectors: building a 6-vector from 3-blocks and reading it back in pairs stalls
  // store forwarding in this hot loop.
  const Vector3 sl = S.head<3>(), sa = S.tail<3>();
  const Vector3 fl = Yc.mass * sl - Yc.first_moment.cross(sa);
  const Vector3 fa = Yc.first_moment.cross(sl) + Yc.rotational * sa;
  data.composite_force[b].head<3>() = fl;
  data.composite_force[b].tail<3>() = fa;
  data.H(vj, vj) = sl.dot(fl) + sa.dot(fa);
  for (BodyIndex k = model.bodies[b].parent; k > 0; k = model.bodies[static_cast<std::size_t>(k)].parent) {
    const int vk = Model::idxV(k - 1);
    const Vector6& Sk = data.motion_subspace[static_cast<std::size_t>(k - 1)];
    const double value = Sk.head<3>().dot(fl) + Sk.tail<3>().dot(fa);
    data.H(vk, vj) = value;
    data.H(vj, vk) = value;
  }
  const Vector3& p = data.body_translation[0];
  const Vector3 n = fa - p.cross(fl);
  data.H.block<3, 1>(0, vj) = fl;
  data.H.block<3, 1>(3, vj) = n;
  data.H.block<1, 3>(vj, 0) = fl.transpose();
  data.H.block<1, 3>(vj, 3) = n.transpose();
  data.composite_inertia[static_cast<std::size_t>(model.bodies[b].parent)] += Yc;
}

// Root 6×6 block from the whole robot's inertia Yᶜ₀ and the root origin p:
// [M I₃, −[h − M p]×; [h − M p]×, I_O + [h]×[p]× + [p]×[h]× − M [p]×[p]×].
inline void crbaRoot(Data& data) {
  const SpatialInertia& Y = data.composite_inertia[0];
  const Vector3& p = data.body_translation[0];
  const Matrix3 P = skew(p), Hs = skew(Y.first_moment);
  const Matrix3 C = skew(Y.first_moment - Y.mass * p);
  data.H.topLeftCorner<3, 3>() = Y.mass * Matrix3::Identity();
  data.H.block<3, 3>(0, 3) = -C;
  data.H.block<3, 3>(3, 0) = C;
  data.H.block<3, 3>(3, 3) = Y.rotational + Hs * P + P * Hs - Y.mass * P * P;
}

// Full composite sweep; expects data.body_inertia.
inline void crbaSweep(const Model& model, Data& data) {
  for (std::size_t b = 0; b < data.body_inertia.size(); ++b) data.composite_inertia[b] = data.body_inertia[b];
  for (BodyIndex b = model.bodyCount() - 1; b > 0; --b) crbaStep(model, data, b);
  crbaRoot(data);
}

// Newton–Euler backward sweep: τ_j = S_jᵀ f_b, f_λ += f_b; expects data.body_force.
inline void rneaSweep(const Model& model, Data& data, Eigen::VectorXd& tau) {
  for (BodyIndex bi = model.bodyCount() - 1; bi > 0; --bi) {
    const auto b = static_cast<std::size_t>(bi);
    tau[Model::idxV(bi - 1)] = data.motion_subspace[b - 1].dot(data.body_force[b]);
    data.body_force[static_cast<std::size_t>(model.bodies[b].parent)] += data.body_force[b];
  }
  rootGeneralizedForce(data.body_force[0], data.body_translation[0], tau.head<6>());
}

// J_com from the composite forces of a crba sweep: columns (Yᶜ_b S_j)_lin / M, root [I₃, −[c − p]×].
inline void comJacobianFromComposite(const Model& model, Data& data) {
  const SpatialInertia& Y = data.composite_inertia[0];
  data.mass = Y.mass;
  data.com = Y.first_moment / Y.mass;
  data.com_jacobian.leftCols<3>().setIdentity();
  data.com_jacobian.block<3, 3>(0, 3) = -skew(data.com - data.body_translation[0]);
  const double inv_m = 1.0 / Y.mass;
  for (JointIndex j = 0; j < model.nj; ++j)
    data.com_jacobian.col(Model::idxV(j)) = inv_m * data.composite_force[static_cast<std::size_t>(j + 1)].head<3>();
}

}  // namespace stride::detail
