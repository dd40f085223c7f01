// The gaze row (plugins/gaze/include/stride/gaze/gaze_row.hpp) on the HRP-2 model: error against its closed
// form, rate and acceleration against central finite differences along a curve with given v and q̈, the
// target moving, and the PD closed through the row against the solution of the linear error dynamics.
#include "stride/gaze/gaze_row.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "stride/model/configuration.hpp"
#include "stride/model/cycle_terms.hpp"
#include "stride/testing/hrp2.hpp"

namespace stride::gaze {
namespace {

using stride::testing::hrp2;
using stride::testing::uniform;

class GazeRow : public ::testing::Test {
 protected:
  const Model& model = hrp2();
  Data data{model};
  FrameIndex camera = model.frameId("gaze");
  std::vector<FrameIndex> frames{camera};
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  std::mt19937 rng{7};

  GazeKinematics at(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const GazeTarget& t) {
    computeCycleTerms(model, data, q, v, frames);
    GazeKinematics k(model.nv);
    gazeKinematics(model, data, camera, axis, t, v, k);
    return k;
  }
  // A target at `angle` from the current optical axis, `distance` away, in a random direction of the image.
  Eigen::Vector3d targetAtAngle(const Eigen::VectorXd& q, double angle, double distance) {
    computeCycleTerms(model, data, q, Eigen::VectorXd::Zero(model.nv), frames);
    const Eigen::Matrix3d& R = data.frame_rotation[camera];
    const Eigen::Matrix<double, 2, 3> P = imageAxes(axis);
    const double phi = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    const Eigen::Vector3d n = std::cos(phi) * P.row(0).transpose() + std::sin(phi) * P.row(1).transpose();
    const Eigen::Vector3d dir = std::cos(angle) * axis + std::sin(angle) * n;
    return data.frame_translation[camera] + distance * (R * dir);
  }
};

TEST_F(GazeRow, ImageAxesCompleteTheAxisToARightHandedBasis) {
  for (const Eigen::Vector3d& a : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1),
                                  Eigen::Vector3d(0.6, -0.48, 0.64)}) {
    const Eigen::Matrix<double, 2, 3> P = imageAxes(a);
    Eigen::Matrix3d B;
    B << a.transpose(), P;
    EXPECT_TRUE((B * B.transpose()).isIdentity(1e-12)) << a.transpose();
    EXPECT_NEAR(B.determinant(), 1.0, 1e-12);
  }
  const Eigen::Matrix<double, 2, 3> P = imageAxes(Eigen::Vector3d::UnitX());
  EXPECT_TRUE(P.row(0).isApprox(Eigen::RowVector3d(0, 1, 0)));  // left
  EXPECT_TRUE(P.row(1).isApprox(Eigen::RowVector3d(0, 0, 1)));  // up
  EXPECT_THROW(imageAxes(Eigen::Vector3d(1, 1, 0)), std::invalid_argument);
}

// e = θ n: its norm is the angle between the optical axis and the target direction, its direction that of
// the target in the image, for angles from 0 to almost π.
TEST_F(GazeRow, ErrorIsTheAngleAlongTheImageDirectionOfTheTarget) {
  for (double angle : {0.0, 1e-3, 0.015, 0.3, 1.2, M_PI / 2, 2.5, 3.1, M_PI - 1e-4}) {
    Eigen::VectorXd q = randomConfiguration(model, rng);
    const Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
    GazeTarget t;
    t.position = targetAtAngle(q, angle, 1.7);
    const GazeKinematics k = at(q, v, t);
    const Eigen::Matrix3d& R = data.frame_rotation[camera];
    const Eigen::Vector3d u = R.transpose() * (t.position - data.frame_translation[camera]).normalized();
    EXPECT_NEAR(k.angle, std::acos(std::clamp(u.x(), -1.0, 1.0)), 1e-7) << angle;
    EXPECT_NEAR(k.error.norm(), angle, 1e-9) << angle;
    EXPECT_NEAR(k.distance, 1.7, 1e-12);
    if (angle > 1e-6) {
      const Eigen::Vector2d n(u.y(), u.z());
      EXPECT_TRUE(k.error.normalized().isApprox(n.normalized(), 1e-9)) << angle;
    }
  }
}

TEST_F(GazeRow, ExactlyBehindIsPiAlongTheFirstImageAxis) {
  const Eigen::VectorXd q = randomConfiguration(model, rng);
  GazeTarget t;
  t.position = targetAtAngle(q, M_PI, 2.0);
  const GazeKinematics k = at(q, Eigen::VectorXd::Zero(model.nv), t);
  EXPECT_NEAR(k.angle, M_PI, 2e-6);
  EXPECT_NEAR(std::abs(k.error.x()), M_PI, 2e-6);
  EXPECT_TRUE(k.jacobian.allFinite());
}

// ė and ë against central differences of e(q(τ), t(τ)) along q(τ) = q ⊕ (v τ + a τ²/2), whose velocity is v
// and acceleration a at τ = 0, with the target on t₀ + ṫ τ + ẗ τ²/2.
TEST_F(GazeRow, RateAndAccelerationMatchFiniteDifferences) {
  int checked = 0;
  double worst_rate = 0.0, worst_acc = 0.0;
  for (double angle : {0.0, 0.005, 0.1, 0.8, 1.6, 2.4, 3.0}) {
    for (int trial = 0; trial < 3; ++trial) {
      const Eigen::VectorXd q = randomConfiguration(model, rng);
      const Eigen::VectorXd v = uniform(rng, model.nv, -1.0, 1.0);
      const Eigen::VectorXd a = uniform(rng, model.nv, -2.0, 2.0);
      GazeTarget t;
      t.position = targetAtAngle(q, angle, std::uniform_real_distribution<double>(0.4, 3.0)(rng));
      t.velocity = uniform(rng, 3, -0.5, 0.5);
      t.acceleration = uniform(rng, 3, -1.0, 1.0);
      auto errorAt = [&](double tau) {
        const Eigen::VectorXd qt = integrate(model, q, v * tau + 0.5 * tau * tau * a, 1.0);
        GazeTarget tt;
        tt.position = t.position + tau * t.velocity + 0.5 * tau * tau * t.acceleration;
        return Eigen::Vector2d(at(qt, v, tt).error);
      };
      const GazeKinematics k = at(q, v, t);
      const double h1 = 1e-6, h2 = 1e-4;
      const Eigen::Vector2d rate_fd = (errorAt(h1) - errorAt(-h1)) / (2 * h1);
      const Eigen::Vector2d acc_fd = (errorAt(h2) - 2 * errorAt(0) + errorAt(-h2)) / (h2 * h2);
      const Eigen::Vector2d acc = k.jacobian * a + k.bias;
      // Bounds from the differences' own error: h1 = 1e-6 gives ~1e-10 (round-off ε/h1), h2 = 1e-4 gives
      // ~4ε|e|/h2² ≈ 3e-7 on the second difference (observed: 1.6e-9 and 2.8e-7).
      EXPECT_LT((k.error_rate - rate_fd).norm(), 1e-7 * (1 + rate_fd.norm())) << "angle " << angle;
      EXPECT_LT((acc - acc_fd).norm(), 5e-6 * (1 + acc_fd.norm())) << "angle " << angle << ": " << acc.transpose()
                                                                     << " vs " << acc_fd.transpose();
      // The same Jacobian gives the rate: ė = J_e v + (target velocity part); with a still target, ė = J_e v.
      GazeTarget still = t;
      still.velocity.setZero();
      const GazeKinematics ks = at(q, v, still);
      EXPECT_TRUE((ks.jacobian * v).isApprox(ks.error_rate, 1e-12));
      worst_rate = std::max(worst_rate, (k.error_rate - rate_fd).norm() / (1 + rate_fd.norm()));
      worst_acc = std::max(worst_acc, (acc - acc_fd).norm() / (1 + acc_fd.norm()));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 21);
  std::printf("worst relative deviation from the differences: rate %.2e, acceleration %.2e\n", worst_rate, worst_acc);
}

// A fixed world direction (a point at infinity): the frame's z axis toward world up, random states.
TEST_F(GazeRow, AxisDirectionMatchesFiniteDifferencesAndIgnoresTranslation) {
  const FrameIndex torso = model.frameId("torso");
  const std::vector<FrameIndex> torso_frames{torso};
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  auto at_dir = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    computeCycleTerms(model, data, q, v, torso_frames);
    GazeKinematics k(model.nv);
    axisDirectionKinematics(model, data, torso, z, z, v, k);
    return k;
  };
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(model, rng);
    const Eigen::VectorXd v = uniform(rng, model.nv, -1.0, 1.0);
    const Eigen::VectorXd a = uniform(rng, model.nv, -2.0, 2.0);
    auto errorAt = [&](double tau) {
      return Eigen::Vector2d(at_dir(integrate(model, q, v * tau + 0.5 * tau * tau * a, 1.0), v).error);
    };
    const GazeKinematics k = at_dir(q, v);
    EXPECT_NEAR(k.angle, std::acos(std::clamp(data.frame_rotation[torso](2, 2), -1.0, 1.0)), 1e-7);
    EXPECT_TRUE(std::isinf(k.distance));
    EXPECT_TRUE(k.jacobian.leftCols<3>().isZero(0.0));  // base translation does not rotate anything
    const double h1 = 1e-6, h2 = 1e-4;
    const Eigen::Vector2d rate_fd = (errorAt(h1) - errorAt(-h1)) / (2 * h1);
    const Eigen::Vector2d acc_fd = (errorAt(h2) - 2 * errorAt(0) + errorAt(-h2)) / (h2 * h2);
    EXPECT_LT((k.error_rate - rate_fd).norm(), 1e-7 * (1 + rate_fd.norm()));
    EXPECT_LT((k.jacobian * a + k.bias - acc_fd).norm(), 5e-6 * (1 + acc_fd.norm()));
  }
}

TEST_F(GazeRow, TaskRowsAreThePdWithOptionalSaturation) {
  const Eigen::VectorXd q = randomConfiguration(model, rng);
  const Eigen::VectorXd v = uniform(rng, model.nv, -1.0, 1.0);
  GazeTarget t;
  t.position = targetAtAngle(q, 0.9, 2.0);
  const GazeKinematics k = at(q, v, t);
  Eigen::MatrixXd A(2, model.nv);
  Eigen::VectorXd b(2);
  gazeTaskRows(k, {25.0, 10.0}, A, b);
  EXPECT_TRUE(A.isApprox(k.jacobian));
  EXPECT_TRUE(b.isApprox(-25.0 * k.error - 10.0 * k.error_rate - k.bias, 1e-14));
  gazeTaskRows(k, {25.0, 10.0, 0.5}, A, b);  // ‖(kp/kd) e‖ = 2.25 > 0.5: desired rate of norm 0.5
  const Eigen::Vector2d vd = -0.5 * k.error.normalized();
  EXPECT_TRUE(b.isApprox(10.0 * (vd - k.error_rate) - k.bias, 1e-14));
  EXPECT_THROW(gazeTaskRows(k, {-1.0, 10.0}, A, b), std::invalid_argument);
  EXPECT_THROW(gazeTaskRows(k, {25.0, 0.0, 1.0}, A, b), std::invalid_argument);
}

// Closing the loop through the row: q̈ = J_e⁺ (π − β) makes ë = −k_p e − k_d ė exactly, so from rest the error
// follows the critically damped solution e(t) = e₀ (1 + ωt) e^{−ωt}, ω = 5 (k_p = 25, k_d = 10), along a
// straight line in the image. Semi-implicit Euler, dt = 1e-4 s.
TEST_F(GazeRow, ClosedLoopFollowsTheLinearErrorDynamics) {
  Eigen::VectorXd q = neutralConfiguration(model);
  q.segment<4>(3) = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())).coeffs();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
  GazeTarget t;
  t.position = targetAtAngle(q, 0.6, 2.0);
  const Eigen::Vector2d e0 = at(q, v, t).error;
  Eigen::MatrixXd A(2, model.nv);
  Eigen::VectorXd b(2);
  const double dt = 1e-4, omega = 5.0;
  double time = 0.0;
  for (double check : {0.2, 0.5, 1.0}) {
    while (time < check - 1e-12) {
      const GazeKinematics k = at(q, v, t);
      gazeTaskRows(k, {25.0, 10.0}, A, b);
      const Eigen::VectorXd qdd = A.completeOrthogonalDecomposition().solve(b);
      v += dt * qdd;
      q = integrate(model, q, v, dt);
      time += dt;
    }
    const Eigen::Vector2d expected = e0 * (1 + omega * time) * std::exp(-omega * time);
    const Eigen::Vector2d e = at(q, v, t).error;
    EXPECT_LT((e - expected).norm(), 2e-3 * e0.norm()) << "t = " << time << ": " << e.transpose() << " vs "
                                                        << expected.transpose();
  }
}

}  // namespace
}  // namespace stride::gaze
