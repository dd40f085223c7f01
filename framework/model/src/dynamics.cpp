#include "stride/model/dynamics.hpp"

#include "backward_pass.hpp"
#include "forward_pass.hpp"

namespace stride {

const Eigen::MatrixXd& crba(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::rootPlacement(q, data);
  detail::bodyInertia(model, data, 0);
  for (JointIndex j = 0; j < model.nj; ++j) {
    detail::bodyPlacement(model, data, j, q[Model::idxQ(j)]);
    detail::bodyInertia(model, data, j + 1);
  }
  detail::crbaSweep(model, data);
  return data.H;
}

const Eigen::VectorXd& rnea(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                            const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& a) {
  detail::rootPlacement(q, data);
  detail::rootMotion(v, data);
  const Vector3& p = data.body_translation[0];
  data.body_acceleration[0].head<3>() += a.head<3>() + p.cross(a.segment<3>(3));
  data.body_acceleration[0].tail<3>() += a.segment<3>(3);
  detail::bodyInertia(model, data, 0);
  detail::bodyForce(model, data, 0);
  for (JointIndex j = 0; j < model.nj; ++j) {
    const BodyIndex b = j + 1;
    detail::bodyPlacement(model, data, j, q[Model::idxQ(j)]);
    detail::bodyMotion(model, data, j, v[Model::idxV(j)]);
    detail::addJointAcceleration(data, b, j, a[Model::idxV(j)]);
    detail::bodyInertia(model, data, b);
    detail::bodyForce(model, data, b);
  }
  detail::rneaSweep(model, data, data.tau);
  return data.tau;
}

const Eigen::VectorXd& nonLinearEffects(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                                        const Eigen::Ref<const Eigen::VectorXd>& v) {
  detail::rootPlacement(q, data);
  detail::rootMotion(v, data);
  detail::bodyInertia(model, data, 0);
  detail::bodyForce(model, data, 0);
  for (JointIndex j = 0; j < model.nj; ++j) {
    detail::bodyPlacement(model, data, j, q[Model::idxQ(j)]);
    detail::bodyMotion(model, data, j, v[Model::idxV(j)]);
    detail::bodyInertia(model, data, j + 1);
    detail::bodyForce(model, data, j + 1);
  }
  detail::rneaSweep(model, data, data.h);
  return data.h;
}

const Eigen::VectorXd& forwardDynamics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& v,
                                       const Eigen::Ref<const Eigen::VectorXd>& tau) {
  nonLinearEffects(model, data, q, v);
  detail::crbaSweep(model, data);  // placements and inertias are those of nonLinearEffects
  factorizeInertia(model, data);
  data.ddq = tau - data.h;
  solveInertia(model, data, data.ddq);
  return data.ddq;
}

void factorizeInertia(const Model&, Data& data) {
  // Featherstone's LTDL (RBDA §6.5): eliminating from the leaves up only touches ancestors, so no fill-in.
  Eigen::MatrixXd& F = data.H_factor;
  F = data.H;
  const std::vector<int>& parent = data.dof_parent;
  for (int k = static_cast<int>(F.rows()) - 1; k >= 0; --k) {
    for (int i = parent[static_cast<std::size_t>(k)]; i >= 0; i = parent[static_cast<std::size_t>(i)]) {
      const double a = F(k, i) / F(k, k);
      for (int j = i; j >= 0; j = parent[static_cast<std::size_t>(j)]) F(i, j) -= a * F(k, j);
      F(k, i) = a;
    }
  }
}

void solveInertia(const Model&, const Data& data, Eigen::Ref<Eigen::VectorXd> x) {
  const Eigen::MatrixXd& F = data.H_factor;
  const std::vector<int>& parent = data.dof_parent;
  const int n = static_cast<int>(F.rows());
  for (int i = n - 1; i >= 0; --i)  // x ← L⁻ᵀ x
    for (int j = parent[static_cast<std::size_t>(i)]; j >= 0; j = parent[static_cast<std::size_t>(j)])
      x[j] -= F(i, j) * x[i];
  for (int i = 0; i < n; ++i) x[i] /= F(i, i);  // x ← D⁻¹ x
  for (int i = 0; i < n; ++i)  // x ← L⁻¹ x
    for (int j = parent[static_cast<std::size_t>(i)]; j >= 0; j = parent[static_cast<std::size_t>(j)])
      x[i] -= F(i, j) * x[j];
}

}  // namespace stride
