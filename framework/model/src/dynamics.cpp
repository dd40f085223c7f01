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
    data.body_acceleration[static_cast<std::size_t>(b)] +=
        data.motion_subspace[static_cast<std::size_t>(j)] * a[Model::idxV(j)];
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
  data.H_ldlt.compute(data.H);
  data.ddq = tau - data.h;
  data.H_ldlt.solveInPlace(data.ddq);
  return data.ddq;
}

}  // namespace stride
