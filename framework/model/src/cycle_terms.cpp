#include "stride/model/cycle_terms.hpp"

#include "backward_pass.hpp"
#include "forward_pass.hpp"

namespace stride {

void computeCycleTerms(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v, std::span<const FrameIndex> frames) {
  // Forward: placements, motion subspaces, velocities, bias accelerations, inertias and Newton–Euler forces.
  detail::rootPlacement(q, data);
  detail::rootMotion(v, data);
  detail::bodyInertia(model, data, 0);
  detail::bodyForce(model, data, 0);
  data.composite_inertia[0] = data.body_inertia[0];
  for (JointIndex j = 0; j < model.nj; ++j) {
    const BodyIndex b = j + 1;
    detail::bodyPlacement(model, data, j, q[Model::idxQ(j)]);
    detail::bodyMotion(model, data, j, v[Model::idxV(j)]);
    detail::bodyInertia(model, data, b);
    detail::bodyForce(model, data, b);
    data.composite_inertia[static_cast<std::size_t>(b)] = data.body_inertia[static_cast<std::size_t>(b)];
  }
  // Backward: composite inertias (H) and transmitted forces (h) in one sweep.
  for (BodyIndex bi = model.bodyCount() - 1; bi > 0; --bi) {
    const auto b = static_cast<std::size_t>(bi);
    detail::crbaStep(model, data, bi);
    data.h[Model::idxV(bi - 1)] = data.motion_subspace[b - 1].dot(data.body_force[b]);
    data.body_force[static_cast<std::size_t>(model.bodies[b].parent)] += data.body_force[b];
  }
  detail::crbaRoot(data);
  detail::rootGeneralizedForce(data.body_force[0], data.body_translation[0], data.h.head<6>());
  // Centre of mass: J_com from the composite forces, J̇_com q̇ from the root force h_lin = M (c̈ − g).
  detail::comJacobianFromComposite(model, data);
  data.com_bias = data.h.head<3>() / data.mass + model.gravity;
  // Frames.
  for (const FrameIndex f : frames) {
    const auto fi = static_cast<std::size_t>(f);
    detail::framePlacement(model, data, f);
    const Vector3& x = data.frame_translation[fi];
    const BodyIndex b = model.frames[fi].body;
    detail::pointJacobianSupport(model, data, b, x, data.frame_jacobian[fi]);
    data.frame_bias[fi] = detail::pointAccelerationBias(data, b, x);
  }
}

}  // namespace stride
