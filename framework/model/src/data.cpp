#include "stride/model/data.hpp"

namespace stride {

Data::Data(const Model& model)
    : body_rotation(model.bodies.size(), Matrix3::Identity()),
      body_translation(model.bodies.size(), Vector3::Zero()),
      frame_rotation(model.frames.size(), Matrix3::Identity()),
      frame_translation(model.frames.size(), Vector3::Zero()),
      motion_subspace(model.joints.size(), Vector6::Zero()),
      body_velocity(model.bodies.size(), Vector6::Zero()),
      body_acceleration(model.bodies.size(), Vector6::Zero()),
      body_inertia(model.bodies.size()),
      composite_inertia(model.bodies.size()),
      body_force(model.bodies.size(), Vector6::Zero()),
      composite_force(model.bodies.size(), Vector6::Zero()),
      H(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      h(Eigen::VectorXd::Zero(model.nv)),
      tau(Eigen::VectorXd::Zero(model.nv)),
      ddq(Eigen::VectorXd::Zero(model.nv)),
      H_factor(Eigen::MatrixXd::Zero(model.nv, model.nv)),
      dof_parent(static_cast<std::size_t>(model.nv)),
      mass(totalMass(model)),
      com_jacobian(Matrix3X::Zero(3, model.nv)),
      frame_jacobian(model.frames.size(), Matrix6X::Zero(6, model.nv)),
      frame_bias(model.frames.size(), Vector6::Zero()) {
  // The 6 root velocities form a chain 0 ← 1 ← … ← 5; joint j hangs from its parent body's joint, or from 5.
  for (int i = 0; i < 6; ++i) dof_parent[static_cast<std::size_t>(i)] = i - 1;
  for (const Joint& j : model.joints)
    dof_parent[static_cast<std::size_t>(Model::idxV(j.child - 1))] = j.parent == 0 ? 5 : Model::idxV(j.parent - 1);
}

}  // namespace stride
