// Sign convention: +τ on a single joint makes the child move in the +q direction of the URDF (right-hand
// rotation about the axis, translation along it), for axes x, y, z. The motion is checked in the world
// (link pose), not only through ODE's own angle reading, which a reversed dJointAttach would flip too.

#include "sim_test_support.hpp"

#include <stride/sim/ode_world.hpp>

#include <gtest/gtest.h>

#include <tuple>

namespace stride::sim {
namespace {

struct SignCase {
  const char* type;
  Eigen::Vector3d axis;
};

class SignConvention : public ::testing::TestWithParam<SignCase> {};

TEST_P(SignConvention, PositiveTorqueGivesPositiveAcceleration) {
  const SignCase c = GetParam();
  OdeSettings s;
  s.gravity.setZero();
  s.fixed_base = true;
  const std::string urdf = test::singleJointUrdf(c.type, c.axis);
  OdeWorld w = OdeWorld::fromUrdfString(urdf, s);
  ASSERT_EQ(w.nq(), 1);
  ASSERT_EQ(w.jointNames().front(), "j");

  const bool revolute = std::string(c.type) == "revolute";
  // Closed form of the acceleration from rest: τ / (aᵀ I_c a + m |a × c|²) for a hinge, F / m for a slider.
  const double m = 2.0;
  const Eigen::Vector3d com(0.1, 0.05, -0.5);
  const Eigen::Matrix3d inertia = Eigen::Vector3d(0.02, 0.03, 0.01).asDiagonal();
  const double effective = revolute ? c.axis.dot(inertia * c.axis) + m * c.axis.cross(com).squaredNorm() : m;
  const double tau = 0.5, q0 = 0.2;
  const double qdd = tau / effective;

  Eigen::VectorXd q(1), v(1);
  q << q0;
  v << 0.0;
  w.setState(q, v);
  w.applyTorques(Eigen::VectorXd::Constant(1, tau));
  const double h = s.time_step;

  // First step from rest, with hard joints (CFM = 0): no velocity-dependent force, so v⁺ = h·q̈ up to the
  // LCP round-off (measured 2e-11 relative). With the default CFM = 1e-10 the joint rows give way by
  // ≈2e-7 relative: that is the softness of the model, not an error of the build, so it is checked apart.
  {
    OdeSettings hard = s;
    hard.cfm = 0.0;
    OdeWorld wh = OdeWorld::fromUrdfString(urdf, hard);
    Eigen::VectorXd q1(1), v1(1);
    q1 << q0;
    v1 << 0.0;
    wh.setState(q1, v1);
    wh.applyTorques(Eigen::VectorXd::Constant(1, tau));
    wh.step();
    wh.getState(q1, v1);
    EXPECT_GT(v1[0], 0.0);
    EXPECT_NEAR(v1[0] / h, qdd, 1e-9 * qdd);
  }

  // 50 steps with the default settings. Semi-implicit Euler under a constant acceleration gives v_N = N h a and
  // q_N = q0 + h² a N(N+1)/2. For a hinge, ODE enforces the circular path of the centre of mass at velocity
  // level (the lever arm turns during the step), so the rate deviates by O(h) relative; measured up to
  // 1.1e-6 relative (axis z, the fastest case, 0.71 rad/s), CFM adds 2e-7; 0 for the slider.
  // Tolerance 1e-5 relative.
  const int steps = 50;
  for (int k = 0; k < steps; ++k) w.step();
  w.getState(q, v);
  EXPECT_GT(v[0], 0.0);
  EXPECT_GT(q[0], q0);
  const double v_expected = steps * h * qdd;
  EXPECT_NEAR(v[0], v_expected, 1e-5 * v_expected);
  EXPECT_NEAR(q[0], q0 + h * h * qdd * steps * (steps + 1) / 2.0, 1e-5 * (v_expected * steps * h));

  // The world pose of the link agrees with the URDF meaning of q.
  const Eigen::Isometry3d pose = w.linkPose("link");
  const Eigen::Vector3d origin(0, 0, 2);
  // The hinge origin drifts by the same O(h) constraint error (measured 1.2e-7 m for axis z).
  if (revolute) {
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(q[0], c.axis).toRotationMatrix();
    EXPECT_LT((pose.linear() - expected).norm(), 1e-9) << pose.linear();
    EXPECT_LT((pose.translation() - origin).norm(), 1e-6);
  } else {
    EXPECT_LT((pose.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
    EXPECT_LT((pose.translation() - (origin + c.axis * q[0])).norm(), 1e-9) << pose.translation().transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Axes, SignConvention,
    ::testing::Values(SignCase{"revolute", Eigen::Vector3d::UnitX()}, SignCase{"revolute", Eigen::Vector3d::UnitY()},
                      SignCase{"revolute", Eigen::Vector3d::UnitZ()}, SignCase{"prismatic", Eigen::Vector3d::UnitX()},
                      SignCase{"prismatic", Eigen::Vector3d::UnitY()}, SignCase{"prismatic", Eigen::Vector3d::UnitZ()}),
    [](const ::testing::TestParamInfo<SignCase>& info) {
      const char* axis = info.param.axis.x() > 0 ? "X" : info.param.axis.y() > 0 ? "Y" : "Z";
      return std::string(info.param.type) + axis;
    });

}  // namespace
}  // namespace stride::sim
