#include "stride/model/kinematics.hpp"

#include "forward_pass.hpp"

namespace stride {

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::rootPlacement(q, data);
  for (JointIndex j = 0; j < model.nj; ++j) detail::bodyPlacement(model, data, j, q[Model::idxQ(j)]);
  for (FrameIndex f = 0; f < model.frameCount(); ++f) detail::framePlacement(model, data, f);
}

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v) {
  detail::rootPlacement(q, data);
  detail::rootMotion(v, data);
  for (JointIndex j = 0; j < model.nj; ++j) {
    detail::bodyPlacement(model, data, j, q[Model::idxQ(j)]);
    detail::bodyMotion(model, data, j, v[Model::idxV(j)]);
  }
  for (FrameIndex f = 0; f < model.frameCount(); ++f) detail::framePlacement(model, data, f);
}

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& a) {
  detail::rootPlacement(q, data);
  detail::rootMotion(v, data);
  const Vector3& p = data.body_translation[0];
  data.body_acceleration[0].head<3>() += a.head<3>() + p.cross(a.segment<3>(3));
  data.body_acceleration[0].tail<3>() += a.segment<3>(3);
  for (JointIndex j = 0; j < model.nj; ++j) {
    detail::bodyPlacement(model, data, j, q[Model::idxQ(j)]);
    detail::bodyMotion(model, data, j, v[Model::idxV(j)]);
    detail::addJointAcceleration(data, j + 1, j, a[Model::idxV(j)]);
  }
  for (FrameIndex f = 0; f < model.frameCount(); ++f) detail::framePlacement(model, data, f);
}

void updateFramePlacement(const Model& model, Data& data, FrameIndex frame) {
  detail::framePlacement(model, data, frame);
}

void frameJacobian(const Model& model, const Data& data, FrameIndex frame, Eigen::Ref<Matrix6X> J) {
  J.setZero();
  const auto f = static_cast<std::size_t>(frame);
  detail::pointJacobianSupport(model, data, model.frames[f].body, data.frame_translation[f], J);
}

Vector6 frameAccelerationBias(const Model& model, const Data& data, FrameIndex frame) {
  const auto f = static_cast<std::size_t>(frame);
  return detail::pointAccelerationBias(data, model.frames[f].body, data.frame_translation[f]);
}

Vector6 frameVelocity(const Model& model, const Data& data, FrameIndex frame) {
  const auto f = static_cast<std::size_t>(frame);
  const Vector6& V = data.body_velocity[static_cast<std::size_t>(model.frames[f].body)];
  Vector6 r;
  r.head<3>() = V.head<3>() + V.tail<3>().cross(data.frame_translation[f]);
  r.tail<3>() = V.tail<3>();
  return r;
}

void computeFrameJacobian(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                          FrameIndex frame) {
  forwardKinematics(model, data, q);
  frameJacobian(model, data, frame, data.frame_jacobian[static_cast<std::size_t>(frame)]);
}

}  // namespace stride
