// A single pendulum (tests/sim/data/pendulum.urdf) swinging under gravity, against the reduced equation
// I_O θ̈ = τ − m g l sin θ (I_O = 0.53 kg·m², m = 2 kg, l = 0.5 m) integrated two independent ways.

#include "sim_test_support.hpp"

#include <stride/sim/ode_world.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace stride::sim {
namespace {

constexpr double kMass = 2.0, kLever = 0.5, kInertia = 0.03 + 2.0 * 0.25, kG = 9.81;

double pendulumAcceleration(double theta, double tau) { return (tau - kMass * kG * kLever * std::sin(theta)) / kInertia; }

/// θ(T) by classical RK4 with a step far below h (dt = 1e-5 s): the exact solution for this purpose.
double exactAngle(double theta0, double tau, double t_end) {
  const double dt = 1e-5;
  const int n = static_cast<int>(std::lround(t_end / dt));
  double th = theta0, om = 0.0;
  for (int i = 0; i < n; ++i) {
    const double k1t = om, k1o = pendulumAcceleration(th, tau);
    const double k2t = om + 0.5 * dt * k1o, k2o = pendulumAcceleration(th + 0.5 * dt * k1t, tau);
    const double k3t = om + 0.5 * dt * k2o, k3o = pendulumAcceleration(th + 0.5 * dt * k2t, tau);
    const double k4t = om + dt * k3o, k4o = pendulumAcceleration(th + dt * k3t, tau);
    th += dt / 6.0 * (k1t + 2 * k2t + 2 * k3t + k4t);
    om += dt / 6.0 * (k1o + 2 * k2o + 2 * k3o + k4o);
  }
  return th;
}

struct SwingCase {
  double theta0;
  double tau;
};

class PendulumSwing : public ::testing::TestWithParam<SwingCase> {};

TEST_P(PendulumSwing, MatchesTheReducedEquation) {
  const SwingCase c = GetParam();
  OdeSettings s;
  s.fixed_base = true;
  OdeWorld w = OdeWorld::fromUrdfFile(test::dataFile("pendulum.urdf"), s);
  ASSERT_EQ(w.nq(), 1);
  Eigen::VectorXd q(1), v(1);
  q << c.theta0;
  v << 0.0;
  w.setState(q, v);
  w.applyTorques(Eigen::VectorXd::Constant(1, c.tau));

  // The same semi-implicit (symplectic) Euler step as dWorldStep, applied to the reduced equation.
  const double h = s.time_step;
  double th = c.theta0, om = 0.0;
  double worst_exact = 0.0, worst_euler = 0.0;
  const int steps = 1000;  // 1 s ≈ 0.7 periods (ω = √(m g l / I_O) = 4.30 rad/s)
  for (int k = 1; k <= steps; ++k) {
    w.step();
    om += h * pendulumAcceleration(th, c.tau);
    th += h * om;
    if (k % 50 == 0) {
      w.getState(q, v);
      worst_exact = std::max(worst_exact, std::abs(q[0] - exactAngle(c.theta0, c.tau, k * h)));
      worst_euler = std::max(worst_euler, std::abs(q[0] - th));
    }
  }
  // Against the exact solution the error is the O(h) global error of a first-order method:
  // ≈ h·ω·A/2 (A: amplitude about the equilibrium); measured 2.15e-4 rad (A = 0.1), 9.7e-4 (A = 0.46),
  // i.e. 0.50·h·ω·A in every case. Tolerance: h·ω·A.
  const double omega = std::sqrt(kMass * kG * kLever / kInertia);
  const double amplitude = std::abs(c.theta0 - std::asin(c.tau / (kMass * kG * kLever)));
  EXPECT_LT(worst_exact, h * omega * amplitude) << "worst deviation from the exact swing";
  // Against the same integrator on the reduced equation only ODE's velocity-level hinge (the lever arm
  // turns within the step, a second-order effect of the swing speed) and CFM remain. Measured
  // 9.2e-8 rad (A = 0.1), 2.0e-6 (A = 0.3), 8.2e-6 (A = 0.46): ≈ 0.09·A³. Tolerance 0.2·A³.
  EXPECT_LT(worst_euler, 0.2 * amplitude * amplitude * amplitude) << "worst deviation from symplectic Euler on the reduced equation";
  RecordProperty("worst_exact_rad", std::to_string(worst_exact));
  RecordProperty("worst_euler_rad", std::to_string(worst_euler));
  std::printf("theta0 %.2f tau %.2f: |q - exact| <= %.3g rad, |q - euler| <= %.3g rad\n", c.theta0, c.tau, worst_exact,
              worst_euler);
}

INSTANTIATE_TEST_SUITE_P(Swings, PendulumSwing,
                         ::testing::Values(SwingCase{0.1, 0.0}, SwingCase{0.5, 0.4}, SwingCase{-0.3, -0.2}));

TEST(PendulumClosedForm, SmallSwingIsHarmonic) {
  // θ₀ = 0.01 rad: θ(t) = θ₀ cos(ω t), ω = √(m g l / I_O). The sin θ ≈ θ error shifts the frequency by
  // θ₀²/16 relative (≈ 3e-8 rad over 0.5 s); the first-order integrator contributes ≈ h ω θ₀ / 2 = 2e-5 rad
  // (measured 2.1e-5). Tolerance h ω θ₀ = 4.3e-5.
  OdeSettings s;
  s.fixed_base = true;
  OdeWorld w = OdeWorld::fromUrdfFile(test::dataFile("pendulum.urdf"), s);
  const double theta0 = 0.01, omega = std::sqrt(kMass * kG * kLever / kInertia), h = s.time_step;
  Eigen::VectorXd q(1), v(1);
  q << theta0;
  v << 0.0;
  w.setState(q, v);
  double worst = 0.0;
  for (int k = 1; k <= 500; ++k) {
    w.step();
    w.getState(q, v);
    worst = std::max(worst, std::abs(q[0] - theta0 * std::cos(omega * k * h)));
  }
  std::printf("small swing: |q - closed form| <= %.3g rad\n", worst);
  EXPECT_LT(worst, h * omega * theta0);
}

TEST(PendulumDivergence, UnstableGainsAreReportedNotCrashed) {
  // An explicit damper with kd h / I_O = 19 > 2 amplifies the rate by 18 each step. The world must throw
  // a clear error naming the body before ODE meets an overflow (it would stop the process).
  OdeSettings s;
  s.fixed_base = true;
  OdeWorld w = OdeWorld::fromUrdfFile(test::dataFile("pendulum.urdf"), s);
  Eigen::VectorXd q(1), v(1);
  q << 0.1;
  v << 0.1;
  w.setState(q, v);
  std::string message;
  try {
    for (int k = 0; k < 1000; ++k) {
      w.getState(q, v);
      w.applyTorques(Eigen::VectorXd::Constant(1, -1e4 * v[0]));
      w.step();
    }
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("diverged"), std::string::npos) << message;
  EXPECT_NE(message.find("'bob'"), std::string::npos) << message;
  EXPECT_THROW(w.step(), std::runtime_error);
  q << 0.1;
  v << 0.0;
  w.setState(q, v);  // a new state makes the world usable again
  w.applyTorques(Eigen::VectorXd::Zero(1));
  EXPECT_NO_THROW(w.step());
}

}  // namespace
}  // namespace stride::sim
