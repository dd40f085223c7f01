// Static obstacles in the ODE world: a free box dropped on a static box (no ground plane) comes to rest on
// its top face and raises one ObstacleContact event; the robot geometry is reported at the pose of its
// link; bad obstacles are refused.
#include "sim_test_support.hpp"

#include <stride/sim/ode_world.hpp>

#include <gtest/gtest.h>

namespace stride::sim {
namespace {

TEST(OdeObstacles, ABoxDroppedOnATableRestsOnItsTop) {
  OdeSettings s;
  s.ground = false;
  OdeWorld w = OdeWorld::fromUrdfFile(test::dataFile("free_body.urdf"), s);
  SimGeometry table;
  table.kind = SimGeometry::Kind::Box;
  table.size = Eigen::Vector3d(2.0, 2.0, 0.5);
  table.pose.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);  // top face at z = 0.75
  EXPECT_EQ(w.addObstacle(table), 0);
  Eigen::VectorXd q(7), v = Eigen::VectorXd::Zero(6);
  q << 0, 0, 0.8, 0, 0, 0, 1;  // hull bottom at 0.8 + 0.2 − 0.05 = 0.95
  w.setState(q, v);
  for (int k = 0; k < 2000; ++k) w.step();
  std::vector<SimGeometry> geometry;
  w.robotGeometry(geometry);
  ASSERT_EQ(geometry.size(), 1u);
  EXPECT_EQ(geometry[0].link, "body");
  EXPECT_EQ(geometry[0].kind, SimGeometry::Kind::Box);
  EXPECT_LT((geometry[0].size - Eigen::Vector3d(0.3, 0.2, 0.1)).norm(), 1e-15);
  // The geometry is where its URDF origin puts it on the link.
  const Eigen::Isometry3d expected = w.linkPose("body") * Eigen::Translation3d(0.1, -0.05, 0.2);
  EXPECT_LT((geometry[0].pose.matrix() - expected.matrix()).norm(), 1e-9);
  // At rest on the table: the lowest point of the hull within a few mm of the top face (soft contact).
  const Eigen::Matrix3d R = geometry[0].pose.linear();
  double lowest = 1e9;
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2)
      for (int sz = -1; sz <= 1; sz += 2)
        lowest = std::min(lowest, (geometry[0].pose.translation() + R * Eigen::Vector3d(0.15 * sx, 0.1 * sy, 0.05 * sz)).z());
  EXPECT_NEAR(lowest, 0.75, 5e-3);
  w.getState(q, v);
  EXPECT_LT(v.norm(), 1e-2);
  int touches = 0;
  for (const auto& e : w.events()) touches += e.kind == SimEvent::Kind::ObstacleContact && e.link == "body";
  EXPECT_EQ(touches, 1);
  EXPECT_FALSE(w.fallen());  // an obstacle is not the ground
}

TEST(OdeObstacles, BadObstaclesAreRefused) {
  OdeWorld w = OdeWorld::fromUrdfFile(test::dataFile("free_body.urdf"));
  SimGeometry g;
  g.kind = SimGeometry::Kind::Cylinder;
  g.size = Eigen::Vector3d(0.1, 1.0, 0.0);
  EXPECT_THROW(w.addObstacle(g), std::invalid_argument);
  g.kind = SimGeometry::Kind::Box;
  g.size = Eigen::Vector3d(0.1, 0.0, 1.0);
  EXPECT_THROW(w.addObstacle(g), std::invalid_argument);
  g.kind = SimGeometry::Kind::Capsule;
  g.size = Eigen::Vector3d(0.05, 1.0, 0.0);
  EXPECT_EQ(w.addObstacle(g), 0);
  EXPECT_EQ(w.obstacles().size(), 1u);
}

}  // namespace
}  // namespace stride::sim
