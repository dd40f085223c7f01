// The collision plugin through the Controller: a hierarchy with the HRP-2 collision model, a pole near the
// right forearm moving toward it and the dampers as the only level (least-norm q̈ under them); the
// command respects every active damper row (recomputed here from the library), rows are infinite out of
// the influence zone, and bad input gives errors naming the file, the line and the element.
#include <stride/collision/damper.hpp>
#include <stride/collision/distance_rows.hpp>
#include <stride/core/controller.hpp>
#include <stride/core/errors.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/geometry/distance.hpp>
#include <stride/geometry/shape_text.hpp>
#include <stride/model/all.hpp>
#include <stride/testing/allocation_counter.hpp>
#include <stride/testing/scratch_file.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
namespace sc = stride::core;
using namespace stride::collision;
using namespace stride::geometry;

const char* kForearm = "RARM_LINK3 capsule 0 0 -0.04  0 0 -0.21  0.04";

std::string writeConfig(const std::string& name, const std::string& shapes, const std::string& term_attributes,
                        const std::string& obstacles = "") {
  const fs::path file = stride::testing::scratchPath(name);
  std::ofstream o(file);
  o << "<?xml version=\"1.0\"?>\n<stride version=\"1\">\n"
    << "  <plugins path=\"" << STRIDE_COLLISION_PLUGIN_DIR << "\"><library name=\"stride_collision\"/></plugins>\n"
    << "  <robot name=\"robot\" description=\"" << STRIDE_ROBOTS_DIR << "/hrp2/hrp2.robot.xml\"/>\n"
    << "  <components>\n"
    << "    <component name=\"collision\" type=\"collision_model\" robot=\"robot\" max_obstacles=\"2\"\n"
    << "               shapes=\"" << shapes << "\" obstacles=\"" << obstacles << "\"/>\n"
    << "  </components>\n"
    << "  <hierarchy>\n"
    << "    <level name=\"safety\">\n"
    << "      <term name=\"avoid\" type=\"collision_avoidance\" " << term_attributes << "/>\n"
    << "    </level>\n"
    << "  </hierarchy>\n</stride>\n";
  return file.string();
}

std::string errorOf(const std::string& file) {
  try {
    sc::Controller c(file);
  } catch (const sc::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(CollisionPlugin, ErrorsNameFileLineAndElement) {
  const std::string f1 = writeConfig("unknown_link.xml", "RARM_LINKX capsule 0 0 0 0 0 -0.2 0.04", "obstacle_links=\"RARM_LINKX\"");
  const std::string e1 = errorOf(f1);
  EXPECT_NE(e1.find(f1 + ":6:"), std::string::npos) << e1;
  EXPECT_NE(e1.find("component[collision]"), std::string::npos) << e1;
  EXPECT_NE(e1.find("the robot has no link 'RARM_LINKX'"), std::string::npos) << e1;

  const std::string f2 = writeConfig("bad_radius.xml", std::string(kForearm) + "; RARM_LINK2 sphere 0 0 0 -0.1", "obstacle_links=\"RARM_LINK3\"");
  const std::string e2 = errorOf(f2);
  EXPECT_NE(e2.find(f2 + ":6:"), std::string::npos) << e2;
  EXPECT_NE(e2.find("entry 2 ('RARM_LINK2 sphere 0 0 0 -0.1'): sphere radius must be > 0"), std::string::npos) << e2;

  const std::string f3 = writeConfig("no_shape.xml", kForearm, "pairs=\"RARM_LINK3:CHEST_LINK1\"");
  const std::string e3 = errorOf(f3);
  EXPECT_NE(e3.find(f3 + ":11:"), std::string::npos) << e3;
  EXPECT_NE(e3.find("term[avoid]"), std::string::npos) << e3;
  EXPECT_NE(e3.find("link 'CHEST_LINK1' has no collision shape; links with shapes: RARM_LINK3"), std::string::npos) << e3;

  const std::string f4 = writeConfig("bad_damper.xml", kForearm, "obstacle_links=\"RARM_LINK3\" margin=\"0.1\" influence=\"0.05\"");
  const std::string e4 = errorOf(f4);
  EXPECT_NE(e4.find(f4 + ":11:"), std::string::npos) << e4;
  EXPECT_NE(e4.find("influence must be > margin"), std::string::npos) << e4;
}

TEST(CollisionPlugin, CommandRespectsTheDampersAndObstaclesChangeAtRunTime) {
  // Find where the forearm is at the initial state, and put a pole 4 cm from it (inside the influence zone).
  stride::Model model = stride::loadUrdf(std::string(STRIDE_ROBOTS_DIR) + "/hrp2/hrp2.urdf");
  const std::string file = writeConfig("pole.xml", kForearm, "obstacle_links=\"RARM_LINK3\" margin=\"0.02\" influence=\"0.1\"");
  sc::Controller c(file);
  sc::RobotState s = c.initialState();
  const auto& robot = c.component<sc::RobotModel>("robot");
  (void)c.update(s, 0.0);
  // No obstacle: every row has infinite bounds, distances are +inf.
  EXPECT_TRUE((c.signal("avoid.distance").array() == std::numeric_limits<double>::infinity()).all());
  const auto f = static_cast<std::size_t>(model.frameId("RARM_LINK3"));
  const Eigen::Vector3d elbow_axis_mid = robot.data().frame_translation[f] + robot.data().frame_rotation[f] * Eigen::Vector3d(0, 0, -0.125);
  const Eigen::Vector3d pole_xy = elbow_axis_mid + Eigen::Vector3d(0.0, -(0.04 + 0.04 + 0.03), 0.0);
  std::ostringstream pole;
  pole << "capsule " << pole_xy.x() << " " << pole_xy.y() << " 0  " << pole_xy.x() << " " << pole_xy.y() << " 1.5  0.03";
  c.setParameterText("collision", "obstacles", pole.str());
  // The robot's arm swings toward the pole at 0.3 m/s (faster than the damper allows at that distance).
  s.v.setZero();
  s.v[6 + model.jointIndex("RARM_JOINT1")] = -0.3 / 0.4;  // shoulder roll: the forearm moves outward (−y)
  const auto& r = c.update(s, 0.005);
  ASSERT_EQ(r.status, sc::CycleStatus::Solved) << r.message;
  const Eigen::VectorXd dist = c.signal("avoid.distance");
  ASSERT_EQ(dist.size(), 2);                                 // one forearm shape × 2 obstacle slots
  EXPECT_EQ(dist[1], std::numeric_limits<double>::infinity());  // empty slot
  // Recompute the row from the library at this state.
  Shape forearm = parseShapes(kForearm, true)[0].shape;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = robot.data().frame_rotation[f];
  T.translation() = robot.data().frame_translation[f];
  const Shape pole_shape = parseShapes(pole.str(), false)[0].shape;
  const Distance d = distance(transformed(forearm, T), pole_shape);
  EXPECT_NEAR(dist[0], d.distance, 1e-12);
  EXPECT_NEAR(d.distance, 0.03, 0.01);
  PointAttachment at;
  at.jacobian = &robot.data().frame_jacobian[f];
  at.bias = robot.data().frame_bias[f];
  at.origin = T.translation();
  Eigen::RowVectorXd g(model.nv);
  const double beta = distanceRow(at, d.point_a, PointAttachment{}, d.point_b, d.normal, s.v, g);
  const DamperSettings ds{0.02, 0.1, 0.2, 0.005};
  const double lower = damperAccelerationLowerBound(d.distance, g.dot(s.v), ds);
  const Eigen::VectorXd qdd = c.value("qdd");
  EXPECT_GE(g.dot(qdd) + beta, lower - 1e-9);
  EXPECT_LT(g.dot(s.v), 0.0) << "the arm was meant to approach the pole";
  // Too many obstacles: rejected, the old value stays.
  EXPECT_THROW(c.setParameterText("collision", "obstacles", "sphere 0 0 0 1; sphere 1 0 0 1; sphere 2 0 0 1"), sc::Error);
  (void)c.update(s, 0.01);
  EXPECT_NEAR(c.signal("avoid.distance")[0], d.distance, 1e-12);
}

TEST(CollisionPlugin, APairFoundInsideTheMarginMayComeBackToWhereItWasFound) {
  // A pole 1 cm into the forearm at the start (margin 2 cm), then the arm held 0.03 rad further from it:
  // the row lets it come back toward the depth it was found at (d̈ ≥ −c (d − d₀) / (T (1 + cT/2)) at rest);
  // with inside_floor="margin" it may not come back at all (d̈ ≥ 0). At rest the row's bias is zero.
  stride::Model model = stride::loadUrdf(std::string(STRIDE_ROBOTS_DIR) + "/hrp2/hrp2.urdf");
  for (const std::string floor : {"found", "margin"}) {
    const std::string file = writeConfig("found_" + floor + ".xml", kForearm,
                                         "obstacle_links=\"RARM_LINK3\" margin=\"0.02\" influence=\"0.1\" "
                                         "inside_floor=\"" + floor + "\"");
    sc::Controller c(file);
    sc::RobotState s = c.initialState();
    const auto& robot = c.component<sc::RobotModel>("robot");
    (void)c.update(s, 0.0);
    const auto f = static_cast<std::size_t>(model.frameId("RARM_LINK3"));
    const Eigen::Vector3d mid = robot.data().frame_translation[f] + robot.data().frame_rotation[f] * Eigen::Vector3d(0, 0, -0.125);
    std::ostringstream pole;
    pole << "capsule " << mid.x() << " " << mid.y() - (0.04 + 0.03 - 0.01) << " 0  " << mid.x() << " "
         << mid.y() - (0.04 + 0.03 - 0.01) << " 1.5  0.03";
    c.setParameterText("collision", "obstacles", pole.str());
    s.v.setZero();
    ASSERT_EQ(c.update(s, 0.005).status, sc::CycleStatus::Solved);
    const double d0 = c.signal("avoid.distance")[0];
    ASSERT_LT(d0, 0.0) << "found inside the margin";
    ASSERT_GT(d0, -0.03);
    s.q[7 + model.jointIndex("RARM_JOINT1")] += 0.03;  // shoulder roll: the forearm moves inward, away from the pole
    ASSERT_EQ(c.update(s, 0.01).status, sc::CycleStatus::Solved);
    const double d1 = c.signal("avoid.distance")[0];
    ASSERT_GT(d1, d0 + 0.005);
    ASSERT_LT(d1, 0.02);
    const DamperSettings ds{0.02, 0.1, 0.2, 0.005};
    const double c_gain = damperGain(ds), T = ds.period;
    const double expected = floor == "found" ? -c_gain * (d1 - d0) / (T * (1.0 + 0.5 * c_gain * T)) : 0.0;
    EXPECT_NEAR(c.hierarchy().levels[0].lb[0], expected, 1e-9) << floor;
  }
}

TEST(CollisionPlugin, SignalsAreEachPairsDistanceAndClosestPointsNamedAfterThePair) {
  const std::string chest = "CHEST_LINK1 box -0.03 0 0.13 0 0 0 0.3 0.35 0.26";
  const std::string pole = "capsule 0.1 -0.37 0  0.1 -0.37 1.5  0.03";
  const std::string file = writeConfig("signals.xml", std::string(kForearm) + "; " + chest,
                                       "pairs=\"RARM_LINK3:CHEST_LINK1\" obstacle_links=\"RARM_LINK3\" margin=\"0.02\" "
                                       "influence=\"0.1\"", pole);
  sc::Controller c(file);
  // Before the first cycle: no distance, no point.
  EXPECT_TRUE((c.signal("avoid.distance").array() == std::numeric_limits<double>::infinity()).all());
  EXPECT_TRUE(c.signal("avoid.witness_a").array().isNaN().all());
  const std::vector<std::string> pairs{"RARM_LINK3-CHEST_LINK1", "RARM_LINK3-obstacle0", "RARM_LINK3-obstacle1"};
  EXPECT_EQ(c.namedVector("avoid.distance").labels, pairs);
  EXPECT_EQ(c.namedVector("avoid.witness_b").labels[4], "RARM_LINK3-obstacle0_y");
  EXPECT_EQ(c.namedVector("avoid.zone").labels, (std::vector<std::string>{"margin", "influence"}));
  sc::RobotState s = c.initialState();
  (void)c.update(s, 0.0);
  // The pairs recomputed from the library at the state of the cycle.
  const auto& robot = c.component<sc::RobotModel>("robot");
  const auto world = [&](const std::string& text) {
    const NamedShape n = parseShapes(text, true)[0];
    const auto f = static_cast<std::size_t>(robot.model().frameId(n.link));
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = robot.data().frame_rotation[f];
    T.translation() = robot.data().frame_translation[f];
    return transformed(n.shape, T);
  };
  const Distance expected[] = {distance(world(kForearm), world(chest)),
                               distance(world(kForearm), parseShapes(pole, false)[0].shape)};
  const Eigen::VectorXd d = c.signal("avoid.distance");
  const Eigen::VectorXd a = c.signal("avoid.witness_a");
  const Eigen::VectorXd b = c.signal("avoid.witness_b");
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(d[i], expected[i].distance) << pairs[static_cast<std::size_t>(i)];
    EXPECT_EQ(Eigen::Vector3d(a.segment<3>(3 * i)), expected[i].point_a) << pairs[static_cast<std::size_t>(i)];
    EXPECT_EQ(Eigen::Vector3d(b.segment<3>(3 * i)), expected[i].point_b) << pairs[static_cast<std::size_t>(i)];
  }
  EXPECT_LT(expected[1].distance, 0.1) << "the pole was meant to be inside the influence zone";
  EXPECT_EQ(d[2], std::numeric_limits<double>::infinity());  // the empty obstacle slot
  EXPECT_TRUE(a.segment<3>(6).array().isNaN().all() && b.segment<3>(6).array().isNaN().all());
  EXPECT_EQ(c.signal("avoid.zone"), Eigen::Vector2d(0.02, 0.1));
  c.setParameterText("avoid", "margin", "0.03");
  (void)c.update(s, 0.005);
  EXPECT_EQ(c.signal("avoid.zone")[0], 0.03);
}

TEST(CollisionPlugin, NoHeapAllocationInACycle) {
  // Pole close to the forearm (rows inside the influence zone) and an empty obstacle slot.
  const std::string file = writeConfig("alloc.xml", std::string(kForearm) + "; CHEST_LINK1 box -0.03 0 0.13 0 0 0 0.3 0.35 0.26",
                                       "pairs=\"RARM_LINK3:CHEST_LINK1\" obstacle_links=\"RARM_LINK3,CHEST_LINK1\"",
                                       "capsule 0.1 -0.37 0  0.1 -0.37 1.5  0.03");
  sc::Controller c(file);
  sc::RobotState s = c.initialState();
  (void)c.update(s, 0.0);
  long allocations = 0;
  for (int i = 1; i < 20; ++i) {
    s.v.setConstant(0.01 * i);
    stride::testing::AllocationCounter counter;
    const auto& r = c.update(s, 0.005 * i);
    allocations += counter.count();
    ASSERT_NE(r.status, sc::CycleStatus::Fallback) << r.message;
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(c.signal("avoid.distance").head(2).allFinite());
}

}  // namespace
