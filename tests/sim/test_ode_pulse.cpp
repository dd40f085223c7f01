// Force pulses (pushes): the delivered impulse Σ F·h is accounted exactly, reaches the robot's momentum,
// starts on the right step, and a force off the centre of mass gives the angular impulse r × F.

#include "sim_test_support.hpp"

#include <stride/sim/ode_world.hpp>

#include <gtest/gtest.h>

namespace stride::sim {
namespace {

OdeSettings weightless() {
  OdeSettings s;
  s.gravity.setZero();
  s.ground = false;
  return s;
}

TEST(OdeForcePulse, DeliversFifteenNewtonSecondsToTheFreeBody) {
  OdeWorld w = OdeWorld::fromUrdfFile(test::dataFile("free_body.urdf"), weightless());
  w.setState(Eigen::VectorXd((Eigen::VectorXd(7) << 0, 0, 1, 0, 0, 0, 1).finished()), Eigen::VectorXd::Zero(6));
  const int id = w.addForcePulse({"body", Eigen::Vector3d(150.0, 0.0, 0.0), 0.05, 0.1, std::nullopt});
  for (int k = 0; k < 50; ++k) w.step();  // t = 0 … 0.049: before the pulse
  EXPECT_EQ(w.pulseReport(id).steps_applied, 0);
  EXPECT_EQ(w.linearMomentum().norm(), 0.0);
  w.step();  // the step starting at t = 0.05
  EXPECT_EQ(w.pulseReport(id).steps_applied, 1);
  EXPECT_NEAR(w.linearMomentum().x(), 0.15, 1e-14);
  for (int k = 0; k < 200; ++k) w.step();
  const PulseReport& r = w.pulseReport(id);
  EXPECT_EQ(r.steps_total, 100);
  EXPECT_EQ(r.steps_applied, 100);
  // 100 × 150 N × 1e-3 s, summed in floating point.
  EXPECT_NEAR(r.impulse.x(), 15.0, 1e-12);
  EXPECT_EQ(r.impulse.y(), 0.0);
  EXPECT_EQ(r.impulse.z(), 0.0);
  EXPECT_LT((w.linearMomentum() - r.impulse).norm(), 1e-12);
}

TEST(OdeForcePulse, OffCentreForceGivesTheAngularImpulse) {
  // One step of F at a point p of the link from rest: v_c⁺ = h F / m and ω⁺ = h I_c⁻¹ ((p − c) × F), with
  // I_c the URDF inertia rotated by its <origin rpy> (free_body.urdf; the body starts at identity).
  OdeWorld w = OdeWorld::fromUrdfFile(test::dataFile("free_body.urdf"), weightless());
  w.setState(Eigen::VectorXd((Eigen::VectorXd(7) << 0, 0, 1, 0, 0, 0, 1).finished()), Eigen::VectorXd::Zero(6));
  const double h = w.settings().time_step;
  const Eigen::Vector3d force(30.0, -20.0, 10.0), point(0.25, 0.1, -0.05), com(0.1, -0.05, 0.2);
  w.addForcePulse({"body", force, 0.0, h, point});
  w.step();
  Eigen::Matrix3d inertia;
  inertia << 0.05, 0.002, -0.001, 0.002, 0.04, 0.003, -0.001, 0.003, 0.03;
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Vector3d omega = h * (r * inertia * r.transpose()).inverse() * (point - com).cross(force);
  Eigen::VectorXd q(7), v(6);
  w.getState(q, v);
  EXPECT_LT((v.segment<3>(3) - omega).norm(), 1e-12 * omega.norm()) << v.segment<3>(3).transpose();
  EXPECT_LT((w.linearMomentum() - h * force).norm(), 1e-14);
}

TEST(OdeForcePulse, PushOnTheHrp2Torso) {
  // The paper's push: 15 N·s parallel to the ground on the torso, as 150 N × 0.1 s at the torso frame
  // origin. Weightless and without ground, the whole robot's momentum changes by exactly that much.
  if (!test::hrp2Available()) GTEST_SKIP() << "no " << test::hrp2Urdf();
  OdeWorld w = OdeWorld::fromUrdfFile(test::hrp2Urdf(), weightless());
  w.setState(test::hrp2HalfSitting(w.jointNames()), Eigen::VectorXd::Zero(w.nv()));
  const int id = w.addForcePulse({"torso", Eigen::Vector3d(0.0, 150.0, 0.0), 0.0, 0.1, Eigen::Vector3d::Zero()});
  for (int k = 0; k < 120; ++k) w.step();
  const PulseReport& r = w.pulseReport(id);
  EXPECT_EQ(r.steps_applied, 100);
  EXPECT_NEAR(r.impulse.y(), 15.0, 1e-12);
  EXPECT_LT((w.linearMomentum() - Eigen::Vector3d(0, 15.0, 0)).norm(), 1e-10);
  // ΔV_CoM = 15 / 58 m/s.
  EXPECT_NEAR(w.linearMomentum().y() / w.totalMass(), 15.0 / 58.0, 1e-10);
}

TEST(OdeForcePulse, SingleStepImpulseOnTheHrp2Torso) {
  // reach_push.xml's model of the paper's impact: 15 kN over one step of h = 1 ms at the torso frame origin.
  // The semi-implicit step delivers F·h at once: the momentum changes by 15 N·s within that one step.
  if (!test::hrp2Available()) GTEST_SKIP() << "no " << test::hrp2Urdf();
  OdeWorld w = OdeWorld::fromUrdfFile(test::hrp2Urdf(), weightless());
  w.setState(test::hrp2HalfSitting(w.jointNames()), Eigen::VectorXd::Zero(w.nv()));
  const double h = w.settings().time_step;
  const int id = w.addForcePulse({"torso", Eigen::Vector3d(0.0, 15.0 / h, 0.0), 0.0, h, Eigen::Vector3d::Zero()});
  w.step();
  EXPECT_EQ(w.pulseReport(id).steps_applied, 1);
  EXPECT_NEAR(w.linearMomentum().y() / w.totalMass(), 15.0 / 58.0, 1e-10);
  for (int k = 0; k < 10; ++k) w.step();
  const PulseReport& r = w.pulseReport(id);
  EXPECT_EQ(r.steps_total, 1);
  EXPECT_NEAR(r.impulse.y(), 15.0, 1e-12);
  EXPECT_LT((w.linearMomentum() - Eigen::Vector3d(0, 15.0, 0)).norm(), 1e-10);
}

}  // namespace
}  // namespace stride::sim
