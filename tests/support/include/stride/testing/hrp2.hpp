#pragma once
/// \file
/// The HRP-2 model and random vectors shared by the term tests (library stride_test_hrp2).

#include <random>

#include <Eigen/Core>

#include "stride/model/model.hpp"

namespace stride::testing {

/// The HRP-2 model of robots/hrp2/hrp2.urdf, loaded by the test once (not the controller's copy).
const Model& hrp2();

/// Uniform random vector in [lo, hi]^n.
Eigen::VectorXd uniform(std::mt19937& rng, Eigen::Index n, double lo, double hi);

}  // namespace stride::testing
