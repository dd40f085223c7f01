// Closed-form dynamics: single and double pendulum on a resting floating base, free-floating rigid body.
#include <cmath>

#include <Eigen/Geometry>

#include "test_support.hpp"

namespace stride {
namespace {

using test::dataFile;
constexpr double kG = 9.81;

Eigen::VectorXd baseAtRest(const Model& model, std::mt19937& rng) {
  Eigen::VectorXd q = randomConfiguration(model, rng);
  q.segment<4>(3) << 0, 0, 0, 1;  // upright base: the closed forms assume gravity along −z of the base
  return q;
}

TEST(ClosedForm, SinglePendulum) {
  const Model model = loadUrdf(dataFile("pendulum.urdf"));
  Data data(model);
  const double m = 2.0, l = 0.5, I = 0.03;
  std::mt19937 rng(1);
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd q = baseAtRest(model, rng);
    const double theta = q[7];
    Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
    v[6] = std::uniform_real_distribution<double>(-3, 3)(rng);
    crba(model, data, q);
    nonLinearEffects(model, data, q, v);
    EXPECT_NEAR(data.H(6, 6), m * l * l + I, 1e-13);
    EXPECT_NEAR(data.h[6], m * kG * l * std::sin(theta), 1e-12);
    EXPECT_TRUE((data.H.topLeftCorner<3, 3>().isApprox(7.0 * Matrix3::Identity(), 1e-14)));
  }
}

TEST(ClosedForm, DoublePendulum) {
  const Model model = loadUrdf(dataFile("double_pendulum.urdf"));
  Data data(model);
  const double m1 = 1.5, l1 = 0.4, c1 = 0.2, I1 = 0.02, m2 = 0.8, c2 = 0.25, I2 = 0.01;
  const int s = 6 + model.jointIndex("shoulder"), e = 6 + model.jointIndex("elbow");
  std::mt19937 rng(2);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = baseAtRest(model, rng);
    Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
    v[s] = std::uniform_real_distribution<double>(-3, 3)(rng);
    v[e] = std::uniform_real_distribution<double>(-3, 3)(rng);
    const double t1 = q[1 + s], t2 = q[1 + e], d1 = v[s], d2 = v[e];
    crba(model, data, q);
    nonLinearEffects(model, data, q, v);
    const double H11 = I1 + I2 + m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * std::cos(t2));
    const double H12 = I2 + m2 * (c2 * c2 + l1 * c2 * std::cos(t2));
    const double H22 = I2 + m2 * c2 * c2;
    EXPECT_NEAR(data.H(s, s), H11, 1e-13);
    EXPECT_NEAR(data.H(s, e), H12, 1e-13);
    EXPECT_NEAR(data.H(e, s), H12, 1e-13);
    EXPECT_NEAR(data.H(e, e), H22, 1e-13);
    const double hc = m2 * l1 * c2 * std::sin(t2);
    const double h1 = -hc * (2 * d1 * d2 + d2 * d2) + (m1 * c1 + m2 * l1) * kG * std::sin(t1) +
                      m2 * c2 * kG * std::sin(t1 + t2);
    const double h2 = hc * d1 * d1 + m2 * c2 * kG * std::sin(t1 + t2);
    EXPECT_NEAR(data.h[s], h1, 1e-12);
    EXPECT_NEAR(data.h[e], h2, 1e-12);
  }
}

TEST(ClosedForm, FreeFloatingRigidBody) {
  const Model model = loadUrdf(dataFile("free_body.urdf"));
  ASSERT_EQ(model.nv, 6);
  Data data(model);
  const double m = 3.5;
  Matrix3 I_principal;
  I_principal << 0.2, 0.01, -0.02, 0.01, 0.3, 0.015, -0.02, 0.015, 0.4;
  const Matrix3 R_in = (Eigen::AngleAxisd(0.7, Vector3::UnitZ()) * Eigen::AngleAxisd(-0.2, Vector3::UnitY()) *
                        Eigen::AngleAxisd(0.3, Vector3::UnitX()))
                           .toRotationMatrix();
  const Matrix3 I_body = R_in * I_principal * R_in.transpose();
  std::mt19937 rng(3);
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = randomConfiguration(model, rng);
    const Eigen::VectorXd v = test::randomVector(6, rng, 2.0);
    const Matrix3 R = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).toRotationMatrix();
    const Matrix3 Iw = R * I_body * R.transpose();
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(6, 6);
    H.topLeftCorner<3, 3>() = m * Matrix3::Identity();
    H.bottomRightCorner<3, 3>() = Iw;
    Eigen::VectorXd h(6);
    const Vector3 w = v.tail<3>();
    h << 0, 0, m * kG, w.cross(Iw * w);
    crba(model, data, q);
    nonLinearEffects(model, data, q, v);
    EXPECT_LT(test::relativeError(data.H, H), 1e-14);
    EXPECT_LT(test::relativeError(data.h, h), 1e-14);
  }
}

}  // namespace
}  // namespace stride
