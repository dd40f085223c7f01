// Ground contact: sole-corner spheres give foot reports and no event; any other geometry touching the
// ground raises a Fall event but is still simulated as contact (the body comes to rest on the ground).

#include "sim_test_support.hpp"

#include <stride/sim/ode_world.hpp>

#include <stride/sim/ode_settings.hpp>

#include <gtest/gtest.h>

namespace stride::sim {
namespace {

TEST(OdeContacts, AnyOtherGeometryOnTheGroundIsAFallButStillContact) {
  OdeWorld w = OdeWorld::fromUrdfFile(test::dataFile("free_body.urdf"));
  EXPECT_TRUE(w.footContacts().empty());
  // Box 0.3 × 0.2 × 0.1 centred at (0.1, −0.05, 0.2) in the link frame: its bottom is at z_link + 0.15.
  Eigen::VectorXd q(7);
  q << 0, 0, 0.1, 0, 0, 0, 1;  // bottom 0.25 m above the ground
  w.setState(q, Eigen::VectorXd::Zero(6));
  for (int k = 0; k < 1500; ++k) w.step();
  ASSERT_TRUE(w.fallen());
  ASSERT_EQ(w.events().size(), 1u);
  EXPECT_EQ(w.events().front().kind, SimEvent::Kind::Fall);
  EXPECT_EQ(w.events().front().link, "body");
  // Free fall of 0.25 m takes √(2·0.25/9.81) = 0.226 s.
  EXPECT_NEAR(w.events().front().time, 0.226, 0.002);
  // Resting on the box bottom: link origin at −0.15 + penetration (soft contacts, 3 kg on 4 corners).
  Eigen::VectorXd v(6);
  w.getState(q, v);
  EXPECT_NEAR(q[2], -0.15, 1e-3);
  EXPECT_LT(v.norm(), 1e-3);
}

TEST(OdeContacts, SoleCornerSpheresReportAFootWrench) {
  // tree.urdf carries one sphere tagged "sole_corner" on the tip of branch a (welded to arm_a2).
  OdeWorld w = OdeWorld::fromUrdfFile(test::dataFile("tree.urdf"));
  ASSERT_EQ(w.footContacts().size(), 1u);
  EXPECT_EQ(w.footContacts().front().link, "arm_a2");
  // Put the sphere 1 mm into the ground with everything at rest: one step gives an upward force at the
  // sphere's lowest point and no fall event.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(w.nq()), v = Eigen::VectorXd::Zero(w.nv());
  q[6] = 1.0;
  q[2] = 1.0;
  w.setState(q, v);
  const Eigen::Vector3d sphere = w.linkPose("a_sole_corner").translation();
  q[2] = 1.0 - (sphere.z() - 0.005) - 1e-3;
  w.setState(q, v);
  w.step();
  const FootContact& foot = w.footContacts().front();
  EXPECT_TRUE(foot.in_contact);
  EXPECT_EQ(foot.points, 1);
  EXPECT_GT(foot.force.z(), 0.0);
  const Eigen::Vector3d centre = w.linkPose("a_sole_corner").translation();
  // One point: the CoP is that point, the sphere's lowest point (the step moved it by < 1 mm).
  EXPECT_LT((foot.cop.head<2>() - centre.head<2>()).norm(), 1e-3) << foot.cop.transpose();
  EXPECT_FALSE(w.fallen());
}

/// Depth of each corner sphere of tests/sim/data/plate.urdf below the ground (r − height of its centre), in
/// the order front-left, front-right, back-left, back-right.
Eigen::Vector4d plateCornerDepths(const OdeWorld& w) {
  const Eigen::Isometry3d pose = w.linkPose("plate");
  const double corners[4][2] = {{0.13, 0.056}, {0.13, -0.075}, {-0.1, 0.056}, {-0.1, -0.075}};
  Eigen::Vector4d depth;
  for (int i = 0; i < 4; ++i) depth[i] = 0.005 - (pose * Eigen::Vector3d(corners[i][0], corners[i][1], 0.005)).z();
  return depth;
}

/// The plate of plate.urdf at rest on its corners after 1.5 s (dropped from 1 mm above the contact).
OdeWorld settledPlate(const OdeSettings& settings) {
  OdeWorld w = OdeWorld::fromUrdfFile(test::dataFile("plate.urdf"), settings);
  Eigen::VectorXd q(7), v = Eigen::VectorXd::Zero(6);
  q << 0, 0, 0.001, 0, 0, 0, 1;
  w.setState(q, v);
  for (int k = 0; k < 1500; ++k) w.step();
  return w;
}

// Each corner is the spring of the soft-contact parameters, f = kp (depth − surface layer), also when it
// carries more than a sole corner in double support: a rigid rectangle on four equal linear springs
// carries F/4 (1 ± X/a ± Y/b) at its corners for a centre of mass offset (X, Y) from its centre (half
// sides a, b), here 981/4 × (1.8, 1.2, 0.8, 0.2) N.
TEST(OdeContacts, EveryCornerFollowsTheSpringLawUpToSingleSupportLoads) {
  const OdeSettings settings;
  OdeWorld w = settledPlate(settings);
  ASSERT_FALSE(w.fallen());
  Eigen::VectorXd q(7), v(6);
  w.getState(q, v);
  EXPECT_LT(v.norm(), 1e-6);
  const double weight = 100.0 * 9.81;
  const Eigen::Vector4d load = weight / 4.0 * Eigen::Vector4d(1.8, 1.2, 0.8, 0.2);
  const Eigen::Vector4d expected =
      load / settings.contact_stiffness + Eigen::Vector4d::Constant(settings.contact_surface_layer);
  const Eigen::Vector4d depth = plateCornerDepths(w);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(depth[i], expected[i], 2e-6) << "corner " << i << " carrying " << load[i] << " N";
  const FootContact& foot = w.footContacts().front();
  EXPECT_EQ(foot.points, 4);
  EXPECT_NEAR(foot.force.z(), weight, 1e-6 * weight);
  // Static: the CoP is under the centre of mass (tilt ≈ 3e-3 rad moves the 2 cm high CoM by 6e-5 m).
  EXPECT_NEAR(foot.cop.x(), 0.0725, 2e-4);
  EXPECT_NEAR(foot.cop.y(), 0.01015, 2e-4);
}

// Why the correcting velocity must stay unbounded with soft contacts: a bound v_max caps the force of a
// point at rest at v_max (h kp + kd) (300 N for 0.1 m/s), so the 441 N corner sinks until the other
// corners take over the excess, and the plate tilts far more than its springs explain.
TEST(OdeContacts, ABoundedCorrectingVelocityCapsTheCornerForce) {
  OdeSettings settings;
  settings.max_correcting_velocity = 0.1;
  const double cap = settings.max_correcting_velocity *
                     (settings.time_step * settings.contact_stiffness + settings.contact_damping);
  ASSERT_NEAR(cap, 300.0, 1e-9);
  OdeWorld w = settledPlate(settings);
  const Eigen::Vector4d depth = plateCornerDepths(w);
  const double spring_depth = 981.0 / 4.0 * 1.8 / settings.contact_stiffness + settings.contact_surface_layer;
  EXPECT_GT(depth[0], 3.0 * spring_depth) << "front-left corner at " << depth[0] << " m";
}

}  // namespace
}  // namespace stride::sim
