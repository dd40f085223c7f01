#pragma once
// Shared fixtures of the whole-body term tests: the HRP-2 model, random states and finite-difference oracles that
// use only placements (forwardKinematics) and configuration integration, not the Jacobians under test.

#include <random>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "stride/model/all.hpp"
#include "stride/testing/hrp2.hpp"
#include "stride/wholebody/all.hpp"

namespace stride::wholebody::test {

using stride::testing::hrp2;
using stride::testing::uniform;

/// A random state: q from randomConfiguration, v uniform in [−1, 1]^nv, a uniform in [−2, 2]^nv.
struct State {
  Eigen::VectorXd q, v, a;
};
State randomState(const Model& model, std::mt19937& rng);

/// Sole frames of HRP-2 with default parameters.
std::vector<Contact> soles(const Model& model);

/// Random contact variables: λ uniform in [0, 300], μ uniform in [−20, 20] (7 per contact).
Eigen::VectorXd randomWrenches(std::mt19937& rng, std::size_t contacts);

/// World position and orientation of `frame` at configuration q (forwardKinematics only).
void framePlacement(const Model& model, Data& data, const Eigen::VectorXd& q, FrameIndex frame, Vector3& x,
                    Matrix3& R);

/// Frame velocity [ẋ; ω] (world) by central differences of the placement along integrate(q, v, ±dt).
Vector6 frameVelocityFD(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                        FrameIndex frame, double dt = 1e-6);

/// Frame acceleration [ẍ; ω̇] (world, classical) for (v, a): central second differences of the placement along
/// q(t) = integrate(q, v t + a t²/2, 1) — the curve through q with velocity v and acceleration a.
Vector6 frameAccelerationFD(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                            const Eigen::VectorXd& a, FrameIndex frame, double dt = 1e-4);

/// CoM velocity and acceleration along the same curve (centerOfMass only).
Vector3 comVelocityFD(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                      double dt = 1e-6);
Vector3 comAccelerationFD(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                          const Eigen::VectorXd& a, double dt = 1e-4);

/// The q̈ closest to `guess` that satisfies A q̈ = b (A full row rank): guess + A⁺ (b − A guess).
Eigen::VectorXd satisfy(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& guess);

/// The frames a control cycle asks for: both soles, right hand, torso.
std::vector<FrameIndex> cycleFrames(const Model& model);

}  // namespace stride::wholebody::test
