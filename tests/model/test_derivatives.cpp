// Velocity-level quantities against central finite differences along q(t) = integrate(q, v, t) (v constant
// along that curve, so d/dt J(q(t)) v = J̇q̇), and the passivity of the joint-space dynamics.
#include <Eigen/Geometry>

#include "test_support.hpp"

namespace stride {
namespace {

constexpr double kEps = 1e-6;

class Derivatives : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    path_ = GetParam() == "hrp2" ? test::hrp2Urdf() : test::dataFile(GetParam());
    if (path_.empty()) GTEST_SKIP() << "robots/hrp2/hrp2.urdf is not in the source tree";
    model_ = loadUrdf(path_);
  }
  Eigen::VectorXd at(const Eigen::VectorXd& q, const Eigen::VectorXd& v, double t) const {
    return integrate(model_, q, v, t);
  }
  std::string path_;
  Model model_;
};

// 6×6 spatial inertia about the world origin, built from the body description (independent of SpatialInertia).
Eigen::Matrix<double, 6, 6> spatialInertia(const Body& body, const Matrix3& R, const Vector3& p) {
  const Vector3 c = p + R * body.com;
  const Matrix3 C = skew(c);
  Eigen::Matrix<double, 6, 6> Y;
  Y << body.mass * Matrix3::Identity(), -body.mass * C, body.mass * C,
      R * body.inertia * R.transpose() - body.mass * C * C;
  return Y;
}

TEST_P(Derivatives, FrameJacobianAndBiasMatchFiniteDifferences) {
  Data data(model_), probe(model_);
  std::mt19937 rng(11);
  Matrix6X Jp(6, model_.nv), Jm(6, model_.nv);
  for (int k = 0; k < 10; ++k) {
    const Eigen::VectorXd q = randomConfiguration(model_, rng);
    const Eigen::VectorXd v = test::randomVector(model_.nv, rng, 1.0);
    forwardKinematics(model_, data, q, v);
    const Eigen::VectorXd qp = at(q, v, kEps), qm = at(q, v, -kEps);
    for (FrameIndex f = 0; f < model_.frameCount(); ++f) {
      Matrix6X J(6, model_.nv);
      frameJacobian(model_, data, f, J);
      // J v against the motion of the frame placement.
      forwardKinematics(model_, probe, qp);
      const Vector3 xp = probe.frame_translation[f];
      const Matrix3 Rp = probe.frame_rotation[f];
      frameJacobian(model_, probe, f, Jp);
      forwardKinematics(model_, probe, qm);
      const Vector3 xm = probe.frame_translation[f];
      const Matrix3 Rm = probe.frame_rotation[f];
      frameJacobian(model_, probe, f, Jm);
      Vector6 twist;
      twist.head<3>() = (xp - xm) / (2 * kEps);
      const Eigen::AngleAxisd dR(Rp * Rm.transpose());
      twist.tail<3>() = dR.angle() * dR.axis() / (2 * kEps);
      const Vector6 Jv = J * v;
      EXPECT_LT(test::relativeError(Jv, twist), 1e-7) << model_.frames[f].name;
      EXPECT_LT(test::relativeError(frameVelocity(model_, data, f), Jv), 1e-14) << model_.frames[f].name;
      const Vector6 fd = (Jp - Jm) * v / (2 * kEps);
      EXPECT_LT(test::relativeError(frameAccelerationBias(model_, data, f), fd), 1e-7) << model_.frames[f].name;
    }
  }
}

TEST_P(Derivatives, CenterOfMassJacobianAndBiasMatchFiniteDifferences) {
  Data data(model_), probe(model_);
  std::mt19937 rng(12);
  for (int k = 0; k < 10; ++k) {
    const Eigen::VectorXd q = randomConfiguration(model_, rng);
    const Eigen::VectorXd v = test::randomVector(model_.nv, rng, 1.0);
    const Matrix3X J = jacobianCenterOfMass(model_, data, q);
    const Vector3 bias = centerOfMassAccelerationBias(model_, data, q, v);
    const Eigen::VectorXd qp = at(q, v, kEps), qm = at(q, v, -kEps);
    const Vector3 cp = centerOfMass(model_, probe, qp), cm = centerOfMass(model_, probe, qm);
    EXPECT_LT(test::relativeError(J * v, (cp - cm) / (2 * kEps)), 1e-7);
    const Matrix3X Jp = jacobianCenterOfMass(model_, probe, qp);
    const Matrix3X Jm = jacobianCenterOfMass(model_, probe, qm);
    EXPECT_LT(test::relativeError(bias, (Jp - Jm) * v / (2 * kEps)), 1e-7);
  }
}

// Ḣ − 2C is skew-symmetric for C = Σ_b J_bᵀ (Y_b J̇_b + (V_b×*) Y_b J_b), with Ḣ and J̇_b by finite differences
// and C v = h(q, v) − h(q, 0).
TEST_P(Derivatives, HdotMinusTwoCIsSkewSymmetric) {
  Data data(model_), probe(model_);
  std::mt19937 rng(13);
  const int nv = model_.nv;
  auto spatialJacobian = [&](Data& d, BodyIndex b) {
    const FrameIndex f = model_.frameId(model_.bodies[b].name);
    Matrix6X J(6, nv);
    frameJacobian(model_, d, f, J);
    J.topRows<3>() += skew(d.frame_translation[f]) * J.bottomRows<3>();  // v_O = v_x + x × ω
    return J;
  };
  for (int k = 0; k < 5; ++k) {
    const Eigen::VectorXd q = randomConfiguration(model_, rng);
    const Eigen::VectorXd v = test::randomVector(nv, rng, 1.0);
    const Eigen::VectorXd qp = at(q, v, kEps), qm = at(q, v, -kEps);
    const Eigen::MatrixXd Hp = crba(model_, probe, qp);
    const Eigen::MatrixXd Hm = crba(model_, probe, qm);
    const Eigen::MatrixXd Hdot = (Hp - Hm) / (2 * kEps);
    forwardKinematics(model_, data, q, v);
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(nv, nv);
    for (BodyIndex b = 0; b < model_.bodyCount(); ++b) {
      const Matrix6X J = spatialJacobian(data, b);
      forwardKinematics(model_, probe, qp);
      const Matrix6X Jp = spatialJacobian(probe, b);
      forwardKinematics(model_, probe, qm);
      const Matrix6X Jm = spatialJacobian(probe, b);
      const Matrix6X Jdot = (Jp - Jm) / (2 * kEps);
      const Eigen::Matrix<double, 6, 6> Y = spatialInertia(model_.bodies[b], data.body_rotation[b], data.body_translation[b]);
      const Vector6 V = J * v;
      Eigen::Matrix<double, 6, 6> Vx_star = Eigen::Matrix<double, 6, 6>::Zero();  // [ω×, 0; v×, ω×]
      Vx_star.topLeftCorner<3, 3>() = skew(V.tail<3>());
      Vx_star.bottomLeftCorner<3, 3>() = skew(V.head<3>());
      Vx_star.bottomRightCorner<3, 3>() = skew(V.tail<3>());
      C += J.transpose() * (Y * Jdot + Vx_star * Y * J);
    }
    const Eigen::VectorXd hv = nonLinearEffects(model_, data, q, v);
    const Eigen::VectorXd g = nonLinearEffects(model_, data, q, Eigen::VectorXd::Zero(nv));
    EXPECT_LT(test::relativeError(C * v, hv - g), 1e-7);
    const Eigen::MatrixXd N = Hdot - 2 * C;
    EXPECT_LT(test::relativeError(N + N.transpose(), Eigen::MatrixXd::Zero(nv, nv)) /
                  std::max(1.0, Hdot.cwiseAbs().maxCoeff()),
              1e-7);
    // Power balance, independent of the choice of C: vᵀ Ḣ v = 2 vᵀ (h(q, v) − g(q)).
    const double scale = std::max(1.0, std::abs(v.dot(Hdot * v)));
    EXPECT_NEAR(v.dot(Hdot * v) / scale, 2 * v.dot(hv - g) / scale, 1e-7);
  }
}

TEST_P(Derivatives, InverseOfForwardDynamicsIsIdentity) {
  Data data(model_);
  std::mt19937 rng(14);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = randomConfiguration(model_, rng);
    const Eigen::VectorXd v = test::randomVector(model_.nv, rng, 2.0);
    const Eigen::VectorXd tau = test::randomVector(model_.nv, rng, 20.0);
    const Eigen::VectorXd a = forwardDynamics(model_, data, q, v, tau);
    EXPECT_LT(test::relativeError(rnea(model_, data, q, v, a), tau), 1e-10);
    // rnea(q, v, a) = H a + h for an arbitrary a.
    const Eigen::VectorXd b = test::randomVector(model_.nv, rng, 3.0);
    const Eigen::MatrixXd H = crba(model_, data, q);
    const Eigen::VectorXd h = nonLinearEffects(model_, data, q, v);
    EXPECT_LT(test::relativeError(rnea(model_, data, q, v, b), H * b + h), 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, Derivatives, ::testing::Values("floating_tree.urdf", "hrp2"),
                         [](const auto& info) {
                           return info.param == "hrp2" ? std::string("hrp2") : std::string("floating_tree");
                         });

}  // namespace
}  // namespace stride
