#include "stride/model/center_of_mass.hpp"

#include "forward_pass.hpp"
#include "stride/model/kinematics.hpp"

namespace stride {

const Vector3& centerOfMass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  forwardKinematics(model, data, q);
  Vector3 h = Vector3::Zero();
  double m = 0.0;
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    h += body.mass * (data.body_translation[b] + data.body_rotation[b] * body.com);
    m += body.mass;
  }
  data.mass = m;
  data.com = h / m;
  return data.com;
}

const Matrix3X& jacobianCenterOfMass(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  forwardKinematics(model, data, q);
  // Subtree mass and first moment only: the CoM Jacobian column of joint j is (mᶜ s_lin − hᶜ × s_ang)/M.
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    SpatialInertia& Y = data.composite_inertia[b];
    Y.mass = body.mass;
    Y.first_moment = body.mass * (data.body_translation[b] + data.body_rotation[b] * body.com);
  }
  for (std::size_t b = model.bodies.size() - 1; b > 0; --b) {
    SpatialInertia& Y = data.composite_inertia[b];
    SpatialInertia& P = data.composite_inertia[static_cast<std::size_t>(model.bodies[b].parent)];
    P.mass += Y.mass;
    P.first_moment += Y.first_moment;
  }
  const SpatialInertia& Y0 = data.composite_inertia[0];
  data.mass = Y0.mass;
  data.com = Y0.first_moment / Y0.mass;
  data.com_jacobian.leftCols<3>().setIdentity();
  data.com_jacobian.block<3, 3>(0, 3) = -skew(data.com - data.body_translation[0]);
  for (JointIndex j = 0; j < model.nj; ++j) {
    const SpatialInertia& Y = data.composite_inertia[static_cast<std::size_t>(j + 1)];
    const Vector6& S = data.motion_subspace[static_cast<std::size_t>(j)];
    data.com_jacobian.col(Model::idxV(j)) =
        (Y.mass * S.head<3>() - Y.first_moment.cross(S.tail<3>())) / Y0.mass;
  }
  return data.com_jacobian;
}

const Vector3& centerOfMassAccelerationBias(const Model& model, Data& data,
                                            const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const Eigen::Ref<const Eigen::VectorXd>& v) {
  forwardKinematics(model, data, q, v);
  Vector3 acc = Vector3::Zero();
  double m = 0.0;
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    const Vector3 c = data.body_translation[b] + data.body_rotation[b] * body.com;
    acc += body.mass * detail::pointAccelerationBias(data, static_cast<BodyIndex>(b), c).head<3>();
    m += body.mass;
  }
  data.com_bias = acc / m;
  return data.com_bias;
}

}  // namespace stride
