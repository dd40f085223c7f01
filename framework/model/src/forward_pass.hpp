#pragma once
// Internal building blocks shared by the algorithms (not installed).

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "stride/model/data.hpp"
#include "stride/model/model.hpp"

namespace stride::detail {

// R · Rot(±e_k, angle) for an axis-aligned joint, without forming the rotation (12 multiplications).
inline void rotateAboutAxis(const Matrix3& R, int k, double sign, double angle, Matrix3& out) {
  const double c = std::cos(angle), s = sign * std::sin(angle);
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  out.col(k) = R.col(k);
  out.col(i) = c * R.col(i) + s * R.col(j);
  out.col(j) = c * R.col(j) - s * R.col(i);
}

// Root placement from q = [p; quat xyzw; ...].
inline void rootPlacement(const Eigen::Ref<const Eigen::VectorXd>& q, Data& data) {
  data.body_translation[0] = q.head<3>();
  data.body_rotation[0] = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized().toRotationMatrix();
}

// Placement of body b = joint j + 1 and the joint's world motion subspace S_j.
inline void bodyPlacement(const Model& model, Data& data, JointIndex j, double qj) {
  const Joint& joint = model.joints[static_cast<std::size_t>(j)];
  const auto b = static_cast<std::size_t>(joint.child);
  const auto l = static_cast<std::size_t>(joint.parent);
  const Matrix3& Rl = data.body_rotation[l];
  Matrix3& R = data.body_rotation[b];
  Vector3& p = data.body_translation[b];
  p = data.body_translation[l] + Rl * joint.origin_translation;
  const bool prismatic = joint.type == JointType::Prismatic;
  Matrix3 Rj;
  if (joint.origin_rotation_is_identity)
    Rj = Rl;
  else
    Rj.noalias() = Rl * joint.origin_rotation;
  Vector3 axis;
  if (prismatic) {
    R = Rj;
  } else if (joint.axis_index >= 0) {
    rotateAboutAxis(Rj, joint.axis_index, joint.axis[joint.axis_index], qj, R);
  } else {
    R.noalias() = Rj * Eigen::AngleAxisd(qj, joint.axis).toRotationMatrix();
  }
  if (joint.axis_index >= 0)
    axis = joint.axis[joint.axis_index] * R.col(joint.axis_index);
  else
    axis.noalias() = R * joint.axis;
  Vector6& S = data.motion_subspace[static_cast<std::size_t>(j)];
  if (prismatic) {
    p += axis * qj;
    S.head<3>() = axis;
    S.tail<3>().setZero();
  } else {
    S.head<3>() = p.cross(axis);
    S.tail<3>() = axis;
  }
}

// Frame placement from its body's placement.
inline void framePlacement(const Model& model, Data& data, FrameIndex f) {
  const Frame& frame = model.frames[static_cast<std::size_t>(f)];
  const auto b = static_cast<std::size_t>(frame.body);
  const auto fi = static_cast<std::size_t>(f);
  if (frame.is_body) {
    data.frame_rotation[fi] = data.body_rotation[b];
    data.frame_translation[fi] = data.body_translation[b];
  } else {
    data.frame_rotation[fi].noalias() = data.body_rotation[b] * frame.rotation;
    data.frame_translation[fi] = data.body_translation[b] + data.body_rotation[b] * frame.translation;
  }
}

// Root spatial velocity V₀ = [ṗ + p × ω; ω] and bias acceleration A₀ = [ṗ × ω; 0] (+ the a terms if given).
inline void rootMotion(const Eigen::Ref<const Eigen::VectorXd>& v, Data& data) {
  const Vector3& p = data.body_translation[0];
  const Vector3 pd = v.head<3>(), w = v.segment<3>(3);
  data.body_velocity[0].head<3>() = pd + p.cross(w);
  data.body_velocity[0].tail<3>() = w;
  data.body_acceleration[0].head<3>() = pd.cross(w);
  data.body_acceleration[0].tail<3>().setZero();
}

// V_b = V_λ + S q̇, A_b = A_λ + V_b ×ₘ S q̇. Written with 3-vectors: assembling 6-vectors from 3-blocks and
// reading them back in pairs stalls store forwarding.
inline void bodyMotion(const Model& model, Data& data, JointIndex j, double vj) {
  const Joint& joint = model.joints[static_cast<std::size_t>(j)];
  const auto b = static_cast<std::size_t>(joint.child);
  const auto l = static_cast<std::size_t>(joint.parent);
  const Vector6& S = data.motion_subspace[static_cast<std::size_t>(j)];
  const Vector3 sl = S.head<3>() * vj, sa = S.tail<3>() * vj;
  const Vector3 v = data.body_velocity[l].head<3>() + sl;
  const Vector3 w = data.body_velocity[l].tail<3>() + sa;
  data.body_velocity[b].head<3>() = v;
  data.body_velocity[b].tail<3>() = w;
  data.body_acceleration[b].head<3>() = data.body_acceleration[l].head<3>() + w.cross(sl) + v.cross(sa);
  data.body_acceleration[b].tail<3>() = data.body_acceleration[l].tail<3>() + w.cross(sa);
}

// A_b += S_j q̈_j (3-vector halves, see bodyMotion).
inline void addJointAcceleration(Data& data, BodyIndex b, JointIndex j, double aj) {
  const Vector6& S = data.motion_subspace[static_cast<std::size_t>(j)];
  Vector6& A = data.body_acceleration[static_cast<std::size_t>(b)];
  A.head<3>() += S.head<3>() * aj;
  A.tail<3>() += S.tail<3>() * aj;
}

// Y_b about the world origin from the body's mass, centre of mass and inertia.
inline void bodyInertia(const Model& model, Data& data, BodyIndex bi) {
  const auto b = static_cast<std::size_t>(bi);
  const Body& body = model.bodies[b];
  const Matrix3& R = data.body_rotation[b];
  SpatialInertia& Y = data.body_inertia[b];
  const Vector3 c = data.body_translation[b] + R * body.com;
  Y.mass = body.mass;
  Y.first_moment = body.mass * c;
  Matrix3 RI;
  RI.noalias() = R * body.inertia;
  Y.rotational.noalias() = RI * R.transpose();
  const Vector3 h = Y.first_moment;
  // + m([c]×ᵀ[c]×) = m(|c|² I − c cᵀ) = (h·c) I − h cᵀ
  Y.rotational -= h * c.transpose();
  Y.rotational.diagonal().array() += h.dot(c);
}

// Joint force projection into the root rows: [f; n_O − p × f].
inline void rootGeneralizedForce(const Vector6& f, const Vector3& p, Eigen::Ref<Eigen::VectorXd> out) {
  out.head<3>() = f.head<3>();
  out.segment<3>(3) = f.tail<3>() - p.cross(f.head<3>());
}

// f_b = Y_b (A_b − [g; 0]) + V_b ×* (Y_b V_b), with 3-vectors (see bodyMotion).
inline void bodyForce(const Model& model, Data& data, BodyIndex bi) {
  const auto b = static_cast<std::size_t>(bi);
  const SpatialInertia& Y = data.body_inertia[b];
  const Vector3 v = data.body_velocity[b].head<3>(), w = data.body_velocity[b].tail<3>();
  const Vector3 al = data.body_acceleration[b].head<3>() - model.gravity, aa = data.body_acceleration[b].tail<3>();
  const Vector3& h = Y.first_moment;
  const Vector3 pl = Y.mass * v - h.cross(w);             // linear momentum
  const Vector3 pa = h.cross(v) + Y.rotational * w;       // angular momentum about O
  data.body_force[b].head<3>() = Y.mass * al - h.cross(aa) + w.cross(pl);
  data.body_force[b].tail<3>() = h.cross(al) + Y.rotational * aa + w.cross(pa) + v.cross(pl);
}

// Classical acceleration bias of a point x on body b: [A_lin + A_ang × x + ω × (v_O + ω × x); A_ang].
inline Vector6 pointAccelerationBias(const Data& data, BodyIndex bi, const Vector3& x) {
  const auto b = static_cast<std::size_t>(bi);
  const Vector6& V = data.body_velocity[b];
  const Vector6& A = data.body_acceleration[b];
  const Vector3 w = V.tail<3>();
  const Vector3 vx = V.head<3>() + w.cross(x);
  Vector6 r;
  r.head<3>() = A.head<3>() + A.tail<3>().cross(x) + w.cross(vx);
  r.tail<3>() = A.tail<3>();
  return r;
}

// Jacobian of the point x of body b (world-aligned): only the support columns are written, others untouched.
inline void pointJacobianSupport(const Model& model, const Data& data, BodyIndex b, const Vector3& x,
                                 Eigen::Ref<Matrix6X> J) {
  J.block<3, 3>(0, 0).setIdentity();
  J.block<3, 3>(0, 3) = skew(data.body_translation[0] - x);
  J.block<3, 3>(3, 0).setZero();
  J.block<3, 3>(3, 3).setIdentity();
  for (BodyIndex k = b; k > 0; k = model.bodies[static_cast<std::size_t>(k)].parent) {
    const JointIndex j = k - 1;
    const Vector6& S = data.motion_subspace[static_cast<std::size_t>(j)];
    auto col = J.col(Model::idxV(j));
    col.head<3>() = S.head<3>() + S.tail<3>().cross(x);
    col.tail<3>() = S.tail<3>();
  }
}

}  // namespace stride::detail
