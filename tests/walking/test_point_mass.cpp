// Condensed point-mass preview (eq. 10) against an independent step-by-step simulation that integrates
// the continuous system with the matrix exponential of the augmented system (state, ż).
#include "stride/walking/point_mass.hpp"

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include <random>

namespace sw = stride::walking;

namespace {

// Exact transition over h of d/dt (c, ċ, c̈, ż) = (ċ, c̈, ω²ċ − ω²ż, 0), by the matrix exponential.
Eigen::Matrix4d augmentedExp(double h, double omega) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M(0, 1) = 1.0;
  M(1, 2) = 1.0;
  M(2, 1) = omega * omega;
  M(2, 3) = -omega * omega;
  return (M * h).exp();
}

double copOf(const Eigen::Vector3d& x, double omega) { return x(0) - x(2) / (omega * omega); }

}  // namespace

TEST(PointMass, IntervalMatricesMatchMatrixExponential) {
  const double omega = sw::pendulumFrequency(9.81, 0.81);
  for (double h : {0.005, 0.1, 0.1734, 0.2}) {
    const Eigen::Matrix4d E = augmentedExp(h, omega);
    EXPECT_LT((sw::intervalStateMatrix(h, omega) - E.topLeftCorner<3, 3>()).norm(), 1e-13) << h;
    EXPECT_LT((sw::intervalInputVector(h, omega) - E.topRightCorner<3, 1>()).norm(), 1e-13) << h;
  }
}

TEST(PointMass, CondensedMatchesSimulationWithUnequalIntervals) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), len(0.01, 0.2);
  const int N = 16;
  for (int trial = 0; trial < 20; ++trial) {
    const double omega = sw::pendulumFrequency(9.81, 0.7 + 0.2 * (u(rng) + 1.0));
    Eigen::VectorXd T(N);
    for (int k = 0; k < N; ++k) T(k) = len(rng);
    Eigen::MatrixXd S(3 * N, 3), U(3 * N, N);
    sw::condensePreview(T, omega, S, U);
    const Eigen::Vector3d x0(u(rng), u(rng), 3.0 * u(rng));
    Eigen::VectorXd Z(N);
    for (int k = 0; k < N; ++k) Z(k) = 0.2 * u(rng);
    const Eigen::VectorXd X = S * x0 + U * Z;

    Eigen::Vector3d x = x0;
    double z = copOf(x0, omega);
    for (int k = 0; k < N; ++k) {
      const double zdot = (Z(k) - z) / T(k);
      Eigen::Vector4d xa;
      xa << x, zdot;
      x = (augmentedExp(T(k), omega) * xa).head<3>();
      z = Z(k);
      const Eigen::Vector3d xc = X.segment<3>(3 * k);
      // Relative to the state's size: the states grow like cosh(ω t) along the horizon.
      const double scale = std::max(1.0, x.cwiseAbs().maxCoeff());
      EXPECT_LT((xc - x).cwiseAbs().maxCoeff(), 1e-12 * scale) << "trial " << trial << " sample " << k + 1;
      EXPECT_NEAR(copOf(xc, omega), Z(k), 1e-12 * scale) << "D x_k = z_k, sample " << k + 1;
    }
  }
}

TEST(PointMass, RejectsBadInput) {
  Eigen::MatrixXd S(6, 3), U(6, 2), Ubad(6, 3);
  Eigen::VectorXd T(2);
  T << 0.1, 0.0;
  EXPECT_THROW(sw::condensePreview(T, 3.0, S, U), std::invalid_argument);
  T << 0.1, 0.1;
  EXPECT_THROW(sw::condensePreview(T, 3.0, S, Ubad), std::invalid_argument);
  EXPECT_THROW(sw::pendulumFrequency(9.81, 0.0), std::invalid_argument);
}
