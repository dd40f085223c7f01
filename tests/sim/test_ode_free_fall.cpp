// Free flight: with gravity, from rest, every body falls alike (joint angles stay put, the CoM follows
// the discrete parabola of semi-implicit Euler); with internal torques and no gravity, the linear
// momentum is conserved exactly (joint forces come in equal and opposite pairs).

#include "sim_test_support.hpp"

#include <stride/sim/ode_world.hpp>

#include <gtest/gtest.h>

namespace stride::sim {
namespace {

/// x_N = x_0 + N h v_0 + h² g N(N+1)/2: the exact trajectory of semi-implicit Euler under constant g.
Eigen::Vector3d discreteParabola(const Eigen::Vector3d& x0, const Eigen::Vector3d& v0, const Eigen::Vector3d& g,
                                 double h, int n) {
  return x0 + n * h * v0 + h * h * g * (n * (n + 1) / 2.0);
}

void expectUniformFall(OdeWorld& w, const Eigen::VectorXd& q0) {
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(w.nv());
  w.setState(q0, v0);
  const Eigen::Vector3d c0 = w.centerOfMass();
  const double h = w.settings().time_step;
  const int steps = 500;  // 0.5 s, 1.2 m of fall
  for (int k = 0; k < steps; ++k) w.step();
  Eigen::VectorXd q(w.nq()), v(w.nv());
  w.getState(q, v);
  // From rest under uniform gravity no joint is loaded: the angles keep their values to round-off.
  EXPECT_LT((q.tail(w.nj()) - q0.tail(w.nj())).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(v.tail(w.nj()).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::Vector3d g = w.settings().gravity;
  EXPECT_LT((w.centerOfMass() - discreteParabola(c0, Eigen::Vector3d::Zero(), g, h, steps)).norm(), 1e-12);
  EXPECT_LT((w.linearMomentum() - w.totalMass() * steps * h * g).norm(), 1e-10);
  EXPECT_FALSE(w.fallen());
}

TEST(OdeFreeFall, TestTreeFallsRigidly) {
  OdeSettings s;
  s.ground = false;
  OdeWorld w = OdeWorld::fromUrdfFile(test::dataFile("tree.urdf"), s);
  std::mt19937 rng(21u);
  Eigen::VectorXd q, v;
  test::randomState(rng, w.nj(), q, v);
  expectUniformFall(w, q);
}

TEST(OdeFreeFall, Hrp2FallsRigidlyFromHalfSitting) {
  if (!test::hrp2Available()) GTEST_SKIP() << "no " << test::hrp2Urdf();
  OdeSettings s;
  s.ground = false;
  OdeWorld w = OdeWorld::fromUrdfFile(test::hrp2Urdf(), s);
  expectUniformFall(w, test::hrp2HalfSitting(w.jointNames()));
}

TEST(OdeFreeFall, CenterOfMassAcceleratesAtGravityWhateverTheMotion) {
  // Random initial velocities and joint torques: the joints move, but the CoM still follows
  // x_0 + t v_c0 + g·(discrete parabola), because only gravity acts from outside.
  if (!test::hrp2Available()) GTEST_SKIP() << "no " << test::hrp2Urdf();
  OdeSettings s;
  s.ground = false;
  OdeWorld w = OdeWorld::fromUrdfFile(test::hrp2Urdf(), s);
  std::mt19937 rng(4u);
  Eigen::VectorXd q = test::hrp2HalfSitting(w.jointNames()), v, unused;
  test::randomState(rng, w.nj(), unused, v);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd tau(w.nj());
  for (int i = 0; i < w.nj(); ++i) tau[i] = 2.0 * u(rng);
  w.setState(q, v);
  w.applyTorques(tau);
  const double m = w.totalMass(), h = s.time_step;
  const Eigen::Vector3d c0 = w.centerOfMass(), vc0 = w.linearMomentum() / m;
  const int steps = 300;
  for (int k = 0; k < steps; ++k) w.step();
  Eigen::VectorXd q1(w.nq()), v1(w.nv());
  w.getState(q1, v1);
  EXPECT_GT((q1.tail(w.nj()) - q.tail(w.nj())).norm(), 0.1) << "the joints were expected to move";
  // Round-off of 300 steps of 31 bodies; the joints' ERP correction forces are internal as well.
  EXPECT_LT((w.centerOfMass() - discreteParabola(c0, vc0, s.gravity, h, steps)).norm(), 1e-10);
  EXPECT_LT((w.linearMomentum() - m * (vc0 + steps * h * s.gravity)).norm(), 1e-9);
}

}  // namespace
}  // namespace stride::sim
