// State conversion: setState/getState round trip, the link poses against forward kinematics written out
// by hand from tests/sim/data/tree.urdf, and body velocities against finite differences of positions.

#include "sim_test_support.hpp"

#include <stride/sim/ode_world.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace stride::sim {
namespace {

Eigen::Isometry3d pose(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = xyz;
  return t;
}

Eigen::Isometry3d rotation(double angle, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return t;
}

Eigen::Isometry3d rootPose(const Eigen::VectorXd& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(q[6], q[3], q[4], q[5]).toRotationMatrix();
  t.translation() = q.head<3>();
  return t;
}

/// q ⊕ ε v: p + ε ṗ, R ← exp(ε ω) R (ω in the world frame), joints + ε q̇.
Eigen::VectorXd displace(const Eigen::VectorXd& q, const Eigen::VectorXd& v, double eps) {
  Eigen::VectorXd out = q;
  out.head<3>() += eps * v.head<3>();
  const Eigen::Vector3d w = eps * v.segment<3>(3);
  const Eigen::Quaterniond dq(Eigen::AngleAxisd(w.norm(), w.norm() > 0 ? w.normalized() : Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond r = dq * Eigen::Quaterniond(q[6], q[3], q[4], q[5]);
  out.segment<4>(3) = r.coeffs();
  out.tail(q.size() - 7) += eps * v.tail(v.size() - 6);
  return out;
}

void expectRoundTrip(OdeWorld& w, std::uint32_t seed, double joint_range) {
  std::mt19937 rng(seed);
  Eigen::VectorXd q, v, q2(w.nq()), v2(w.nv());
  double worst_q = 0.0, worst_v = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    test::randomState(rng, w.nj(), q, v, joint_range);
    w.setState(q, v);
    w.getState(q2, v2);
    // Same rotation either sign of the quaternion; ODE keeps the one it was given.
    worst_q = std::max(worst_q, (q2 - q).cwiseAbs().maxCoeff());
    worst_v = std::max(worst_v, (v2 - v).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_q, 1e-12);
  EXPECT_LT(worst_v, 1e-12);
  std::printf("round trip: max |Δq| %.2g, max |Δv| %.2g\n", worst_q, worst_v);
}

TEST(OdeState, RoundTripOnTheTestTree) {
  OdeWorld w = OdeWorld::fromUrdfFile(test::dataFile("tree.urdf"));
  ASSERT_EQ(w.nj(), 4);
  ASSERT_EQ(w.nq(), 11);
  ASSERT_EQ(w.nv(), 10);
  EXPECT_EQ(w.jointNames(), (std::vector<std::string>{"a1", "a2", "b1", "b2"}));
  EXPECT_EQ(w.rootLink(), "base");
  EXPECT_NEAR(w.totalMass(), 5.0 + 1.2 + 0.8 + 0.4 + 0.9 + 0.7, 1e-12);
  expectRoundTrip(w, 7u, 2.5);  // hinge angles stay inside (−π, π], where ODE reports them
}

TEST(OdeState, RoundTripOnHrp2) {
  if (!test::hrp2Available()) GTEST_SKIP() << "no " << test::hrp2Urdf();
  OdeWorld w = OdeWorld::fromUrdfFile(test::hrp2Urdf());
  EXPECT_EQ(w.nj(), 30);
  EXPECT_EQ(w.rootLink(), "BODY");
  EXPECT_NEAR(w.totalMass(), 58.0, 1e-9);
  expectRoundTrip(w, 11u, 2.5);
}

TEST(OdeState, LinkPosesMatchForwardKinematicsFromTheUrdf) {
  OdeWorld w = OdeWorld::fromUrdfFile(test::dataFile("tree.urdf"));
  std::mt19937 rng(3u);
  Eigen::VectorXd q, v;
  for (int trial = 0; trial < 10; ++trial) {
    test::randomState(rng, w.nj(), q, v);
    w.setState(q, v);
    const double a1 = q[7 + w.jointIndex("a1")], a2 = q[7 + w.jointIndex("a2")];
    const double b1 = q[7 + w.jointIndex("b1")], b2 = q[7 + w.jointIndex("b2")];
    // The numbers of tests/sim/data/tree.urdf, composed in the URDF's own terms.
    const Eigen::Isometry3d tip = rootPose(q) * pose({0.1, 0.15, 0.0}, {0.1, 0, 0.2}) * rotation(a1, {0, 1, 0}) *
                                  pose({0, 0, -0.3}, {0, 0.3, 0}) * rotation(a2, {0.6, 0.8, 0}) *
                                  pose({0.05, 0, -0.2}, {0.4, 0, -0.3});
    Eigen::Isometry3d slide = Eigen::Isometry3d::Identity();
    slide.translation() = Eigen::Vector3d(b1, 0, 0);
    const Eigen::Isometry3d wheel = rootPose(q) * pose({-0.1, -0.15, 0.0}, {0, 0, -0.4}) * slide *
                                    pose({0, -0.05, -0.1}, {0.5, 0, 0}) * rotation(b2, {0, 0, 1});
    EXPECT_LT((w.linkPose("arm_a2_tip").matrix() - tip.matrix()).norm(), 1e-12);
    EXPECT_LT((w.linkPose("wheel_b2").matrix() - wheel.matrix()).norm(), 1e-12);
    EXPECT_LT((w.linkPose("base").matrix() - rootPose(q).matrix()).norm(), 1e-12);
  }
}

TEST(OdeState, BodyVelocitiesMatchFiniteDifferences) {
  // Linear momentum Σ m_i ẋ_i written by setState(q, v) equals m · d/dt CoM along q ⊕ t v (central
  // difference, ε = 1e-6: truncation O(ε²) ≈ 1e-12, round-off ≈ 1e-16/ε ≈ 1e-10).
  OdeWorld w = OdeWorld::fromUrdfFile(test::dataFile("tree.urdf"));
  std::mt19937 rng(5u);
  Eigen::VectorXd q, v;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(w.nv());
  const double eps = 1e-6;
  for (int trial = 0; trial < 10; ++trial) {
    test::randomState(rng, w.nj(), q, v);
    w.setState(displace(q, v, eps), zero);
    const Eigen::Vector3d c_plus = w.centerOfMass();
    w.setState(displace(q, v, -eps), zero);
    const Eigen::Vector3d c_minus = w.centerOfMass();
    w.setState(q, v);
    const Eigen::Vector3d momentum = w.linearMomentum();
    EXPECT_LT((momentum - w.totalMass() * (c_plus - c_minus) / (2 * eps)).norm(), 1e-8) << momentum.transpose();
  }
}

TEST(OdeState, AcceptsAWorldLinkWithAFloatingJoint) {
  // The MuJoCo convention: <link name="world"/> and a floating joint above the real root.
  std::ifstream in(test::dataFile("free_body.urdf"));
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string above = R"(<link name="world"/>
  <joint name="free" type="floating"><parent link="world"/><child link="body"/></joint>
  <link name="body">)";
  xml.replace(xml.find("<link name=\"body\">"), std::string("<link name=\"body\">").size(), above);
  OdeWorld w = OdeWorld::fromUrdfString(xml, {}, "free_body_in_world.urdf");
  EXPECT_EQ(w.rootLink(), "body");
  EXPECT_EQ(w.nq(), 7);
  EXPECT_NEAR(w.totalMass(), 3.0, 1e-12);
}

TEST(OdeState, BadInputIsReportedClearly) {
  EXPECT_THROW(
      {
        try {
          OdeWorld::fromUrdfFile("/nonexistent/robot.urdf");
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos) << e.what();
          throw;
        }
      },
      std::runtime_error);
  EXPECT_THROW(OdeWorld::fromUrdfString("<robot name='x'><link name='a'/><joint/></robot>", {}, "broken.urdf"),
               std::runtime_error);
  const std::string massless = R"(<robot name="m"><link name="a"><inertial><mass value="1"/>
    <inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint><link name="b"/></robot>)";
  try {
    OdeWorld::fromUrdfString(massless, {}, "massless.urdf");
    ADD_FAILURE() << "a moving link without mass was accepted";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("massless.urdf"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'b'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'j'"), std::string::npos) << msg;
  }
  OdeWorld w = OdeWorld::fromUrdfFile(test::dataFile("tree.urdf"));
  EXPECT_THROW(w.setState(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(10)), std::invalid_argument);
  EXPECT_THROW(w.applyTorques(Eigen::VectorXd::Zero(5)), std::invalid_argument);
  EXPECT_THROW(w.jointIndex("nope"), std::out_of_range);
  EXPECT_THROW(w.addForcePulse({"nope", Eigen::Vector3d::UnitX(), 0.0, 0.1, std::nullopt}), std::invalid_argument);
  EXPECT_THROW(w.addForcePulse({"base", Eigen::Vector3d::UnitX(), 0.0, 1e-5, std::nullopt}), std::invalid_argument);
}

}  // namespace
}  // namespace stride::sim
