// Ground contact: sole-corner spheres give foot reports and no event; any other geometry touching the
// ground raises a Fall event but is still simulated as contact (the body comes to rest on the ground).

#include "sim_test_support.hpp"

#include <stride/sim/ode_world.hpp>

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

}  // namespace
}  // namespace stride::sim
