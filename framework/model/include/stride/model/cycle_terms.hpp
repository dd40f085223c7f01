#pragma once
/// \file
/// Everything one whole-body control cycle needs from the model, in one forward pass.

#include <span>

#include <Eigen/Core>

#include "stride/model/data.hpp"
#include "stride/model/model.hpp"

namespace stride {

/// Computes, sharing one forward kinematics pass and one backward pass:
///  - data.H (crba) and data.h = C(q, v) v + g (nonLinearEffects);
///  - for each listed frame f: placement, data.frame_jacobian[f] (6×nv) and data.frame_bias[f] (J̇_f q̇);
///  - data.com, data.com_jacobian (3×nv) and data.com_bias (J̇_com q̇ = h_lin/M + g).
/// q: nq, v: nv. Allocation-free.
void computeCycleTerms(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v, std::span<const FrameIndex> frames);

}  // namespace stride
