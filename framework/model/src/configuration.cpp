#include "stride/model/configuration.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace stride {

void integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, double dt, Eigen::Ref<Eigen::VectorXd> out) {
  out.head<3>() = q.head<3>() + dt * v.head<3>();
  const Eigen::Quaterniond q0(q[6], q[3], q[4], q[5]);
  const Vector3 phi = dt * v.segment<3>(3);
  const double angle = phi.norm();
  // exp([φ]×) as a quaternion; the small-angle branch keeps it exact to rounding near 0.
  Eigen::Quaterniond dq;
  if (angle > 1e-8) {
    dq = Eigen::Quaterniond(Eigen::AngleAxisd(angle, phi / angle));
  } else {
    dq.w() = 1.0 - angle * angle / 8.0;
    dq.vec() = 0.5 * phi;
  }
  Eigen::Quaterniond q1 = dq * q0;  // world-frame ω: left multiplication
  q1.normalize();
  out.segment<4>(3) = q1.coeffs();
  out.tail(model.nj) = q.tail(model.nj) + dt * v.tail(model.nj);
}

Eigen::VectorXd integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& v, double dt) {
  Eigen::VectorXd out(model.nq);
  integrate(model, q, v, dt, out);
  return out;
}

Eigen::VectorXd difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                           const Eigen::Ref<const Eigen::VectorXd>& q1) {
  Eigen::VectorXd v(model.nv);
  difference(model, q0, q1, v);
  return v;
}

void difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> v) {
  v.head<3>() = q1.head<3>() - q0.head<3>();
  const Eigen::Quaterniond a(q0[6], q0[3], q0[4], q0[5]), b(q1[6], q1[3], q1[4], q1[5]);
  Eigen::Quaterniond d = b.normalized() * a.normalized().conjugate();
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();  // shortest rotation
  const double s = d.vec().norm();
  const double angle = 2.0 * std::atan2(s, d.w());
  v.segment<3>(3) = s > 1e-12 ? Vector3(d.vec() * (angle / s)) : Vector3(2.0 * d.vec());
  v.tail(model.nj) = q1.tail(model.nj) - q0.tail(model.nj);
}

Eigen::VectorXd neutralConfiguration(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  q[6] = 1.0;
  for (JointIndex j = 0; j < model.nj; ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    q[Model::idxQ(j)] = std::clamp(0.0, joint.lower, joint.upper);
  }
  return q;
}

Eigen::VectorXd randomConfiguration(const Model& model, std::mt19937& rng) {
  Eigen::VectorXd q(model.nq);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i < 3; ++i) q[i] = unit(rng);
  Eigen::Vector4d quat;
  do {
    for (int i = 0; i < 4; ++i) quat[i] = normal(rng);
  } while (quat.norm() < 1e-6);
  q.segment<4>(3) = quat.normalized();  // normalized Gaussian 4-vector: uniform on SO(3)
  for (JointIndex j = 0; j < model.nj; ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    const double lo = std::isfinite(joint.lower) ? joint.lower : -std::numbers::pi;
    const double hi = std::isfinite(joint.upper) ? joint.upper : std::numbers::pi;
    q[Model::idxQ(j)] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

void normalizeConfiguration(const Model&, Eigen::Ref<Eigen::VectorXd> q) { q.segment<4>(3).normalize(); }

}  // namespace stride
