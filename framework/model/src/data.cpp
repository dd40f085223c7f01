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
      H_ldlt(model.nv),
      mass(totalMass(model)),
      com_jacobian(Matrix3X::Zero(3, model.nv)),
      frame_jacobian(model.frames.size(), Matrix6X::Zero(6, model.nv)),
      frame_bias(model.frames.size(), Vector6::Zero()),
      scratch_nv(Eigen::VectorXd::Zero(model.nv)) {}

}  // namespace stride
