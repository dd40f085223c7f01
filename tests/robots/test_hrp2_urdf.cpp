/// \file
/// The HRP-2-like URDF against the published numbers: joint names, axes and limits, mass, inertias,
/// frames, contact spheres and the half-sitting posture (robots/hrp2/hrp2.urdf).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "urdf_tree.hpp"

namespace {

using stride::test::loadUrdf;

const std::string kUrdf = std::string(STRIDE_HRP2_DIR) + "/hrp2.urdf";

struct ExpectedJoint {
  const char* name;
  char axis;  // 'x' roll, 'y' pitch, 'z' yaw
  double lower, upper;
};

// Joint axes and position limits [rad] as published (sot-torque-control hrp2-common.hh). The source
// prints 0.78539 for the upper head-yaw limit; the model uses 45° = 0.785398 like the source's other 45° limits.
const std::array<ExpectedJoint, 30> kJoints = {{
    {"RLEG_JOINT0", 'z', -0.785398, 0.523599},  {"RLEG_JOINT1", 'x', -0.610865, 0.349066},
    {"RLEG_JOINT2", 'y', -2.18166, 0.733038},   {"RLEG_JOINT3", 'y', -0.0349066, 2.61799},
    {"RLEG_JOINT4", 'y', -1.309, 0.733038},     {"RLEG_JOINT5", 'x', -0.349066, 0.610865},
    {"LLEG_JOINT0", 'z', -0.523599, 0.785398},  {"LLEG_JOINT1", 'x', -0.349066, 0.610865},
    {"LLEG_JOINT2", 'y', -2.18166, 0.733038},   {"LLEG_JOINT3", 'y', -0.0349066, 2.61799},
    {"LLEG_JOINT4", 'y', -1.309, 0.733038},     {"LLEG_JOINT5", 'x', -0.610865, 0.349066},
    {"CHEST_JOINT0", 'z', -0.785398, 0.785398}, {"CHEST_JOINT1", 'y', -0.0872665, 1.0472},
    {"HEAD_JOINT0", 'z', -0.785398, 0.785398},  {"HEAD_JOINT1", 'y', -0.523599, 0.785398},
    {"RARM_JOINT0", 'y', -3.14159, 1.0472},     {"RARM_JOINT1", 'x', -1.65806, 0.174533},
    {"RARM_JOINT2", 'z', -1.6057, 1.6057},      {"RARM_JOINT3", 'y', -2.3911, 0.0349066},
    {"RARM_JOINT4", 'z', -1.6057, 1.6057},      {"RARM_JOINT5", 'y', -1.6057, 1.6057},
    {"RARM_JOINT6", 'y', -1.0, 1.0},            {"LARM_JOINT0", 'y', -3.14159, 1.0472},
    {"LARM_JOINT1", 'x', -0.174533, 1.65806},   {"LARM_JOINT2", 'z', -1.6057, 1.6057},
    {"LARM_JOINT3", 'y', -2.3911, 0.0349066},   {"LARM_JOINT4", 'z', -1.6057, 1.6057},
    {"LARM_JOINT5", 'y', -1.6057, 1.6057},      {"LARM_JOINT6", 'y', -1.0, 1.0},
}};

Eigen::Vector3d axisVector(char axis) {
  return axis == 'x' ? Eigen::Vector3d::UnitX() : axis == 'y' ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
}

Eigen::Vector3d toEigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

class Hrp2Urdf : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = loadUrdf(kUrdf); }
  static urdf::ModelInterfaceSharedPtr model_;
};
urdf::ModelInterfaceSharedPtr Hrp2Urdf::model_;

TEST_F(Hrp2Urdf, RootIsTheFloatingBaseBodyWithoutWorldLink) {
  EXPECT_EQ(model_->getRoot()->name, "BODY");
  EXPECT_FALSE(model_->getLink("world"));
  for (const auto& [name, joint] : model_->joints_)
    EXPECT_NE(joint->type, urdf::Joint::FLOATING) << name << ": the loaders add the free flyer themselves";
}

TEST_F(Hrp2Urdf, HasThirtyRevoluteJointsWithConventionalAxesAndPublishedLimits) {
  int movable = 0;
  for (const auto& [name, joint] : model_->joints_)
    if (joint->type != urdf::Joint::FIXED) ++movable;
  EXPECT_EQ(movable, 30);
  for (const auto& e : kJoints) {
    SCOPED_TRACE(e.name);
    const auto joint = model_->getJoint(e.name);
    ASSERT_TRUE(joint);
    EXPECT_EQ(joint->type, urdf::Joint::REVOLUTE);
    EXPECT_TRUE(toEigen(joint->axis).isApprox(axisVector(e.axis), 1e-15)) << toEigen(joint->axis).transpose();
    ASSERT_TRUE(joint->limits);
    EXPECT_NEAR(joint->limits->lower, e.lower, 1e-12);
    EXPECT_NEAR(joint->limits->upper, e.upper, 1e-12);
    // Velocity and effort limits are our estimates (no public data): positive and of plausible size.
    EXPECT_GT(joint->limits->velocity, 1.0);
    EXPECT_LT(joint->limits->velocity, 20.0);
    EXPECT_GE(joint->limits->effort, 10.0);
    EXPECT_LE(joint->limits->effort, 300.0);
    ASSERT_TRUE(joint->dynamics) << "every joint needs <dynamics damping=\"0\" friction=\"0\"/>";
    EXPECT_EQ(joint->dynamics->damping, 0.0);
    EXPECT_EQ(joint->dynamics->friction, 0.0);
  }
}

TEST_F(Hrp2Urdf, EveryFrameIsAlignedWithTheWorldAtZero) {
  for (const auto& [name, joint] : model_->joints_) {
    const Eigen::Isometry3d t = stride::test::toIsometry(joint->parent_to_joint_origin_transform);
    EXPECT_TRUE(t.linear().isIdentity(1e-15)) << name;
  }
}

TEST_F(Hrp2Urdf, TotalMassIsThePublished58Kilograms) {
  const auto poses = stride::test::linkPoses(*model_, Eigen::Isometry3d::Identity(), {});
  EXPECT_NEAR(stride::test::massProperties(*model_, poses).mass, 58.0, 1e-9);
}

TEST_F(Hrp2Urdf, EveryMovingLinkHasAValidInertia) {
  std::set<std::string> moving = {model_->getRoot()->name};
  for (const auto& [name, joint] : model_->joints_)
    if (joint->type != urdf::Joint::FIXED) moving.insert(joint->child_link_name);
  EXPECT_EQ(moving.size(), 31u);
  for (const auto& name : moving) {
    SCOPED_TRACE(name);
    const auto link = model_->getLink(name);
    ASSERT_TRUE(link->inertial) << "moving link without <inertial>";
    EXPECT_GT(link->inertial->mass, 0.0);
    const Eigen::Matrix3d inertia = stride::test::inertiaInLinkAxes(*link->inertial);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
    const Eigen::Vector3d p = eig.eigenvalues();  // ascending
    EXPECT_GE(p(0), 1e-4) << "principal inertias " << p.transpose();
    EXPECT_GE(p(0) + p(1), p(2)) << "triangle inequality, principal inertias " << p.transpose();
  }
}

TEST_F(Hrp2Urdf, ControllerFramesHangOnFixedJointsAtTheirPublishedPlaces) {
  struct Frame {
    const char* name;
    const char* parent;
    Eigen::Vector3d xyz;
  };
  const std::vector<Frame> frames = {
      {"r_sole", "RLEG_LINK5", {0, 0, -0.105}},     {"l_sole", "LLEG_LINK5", {0, 0, -0.105}},
      {"r_ankle_ft", "RLEG_LINK5", {0, 0, -0.085}}, {"l_ankle_ft", "LLEG_LINK5", {0, 0, -0.085}},
      {"imu", "CHEST_LINK1", {-0.13, 0, 0.118}},    {"torso", "CHEST_LINK1", {0, 0, 0}},
  };
  for (const auto& f : frames) {
    SCOPED_TRACE(f.name);
    const auto link = model_->getLink(f.name);
    ASSERT_TRUE(link);
    ASSERT_TRUE(link->parent_joint);
    EXPECT_EQ(link->parent_joint->type, urdf::Joint::FIXED);
    EXPECT_EQ(link->parent_joint->parent_link_name, f.parent);
    EXPECT_TRUE(toEigen(link->parent_joint->parent_to_joint_origin_transform.position).isApprox(f.xyz, 1e-12));
  }
  // Hands ride on the wrist-pitch links (the gripper joint does not move them), below the wrist.
  for (const char* side : {"r", "l"}) {
    const auto hand = model_->getLink(std::string(side) + "_hand");
    ASSERT_TRUE(hand);
    EXPECT_EQ(hand->parent_joint->type, urdf::Joint::FIXED);
    EXPECT_EQ(hand->parent_joint->parent_link_name, std::string(side[0] == 'r' ? "R" : "L") + "ARM_LINK5");
    const double z = hand->parent_joint->parent_to_joint_origin_transform.position.z;
    EXPECT_LT(z, -0.10);
    EXPECT_GT(z, -0.25);
  }
  // The camera looks along its x axis from in front of the head-pitch axis.
  const auto gaze = model_->getLink("gaze");
  ASSERT_TRUE(gaze);
  EXPECT_EQ(gaze->parent_joint->parent_link_name, "HEAD_LINK1");
  EXPECT_GT(gaze->parent_joint->parent_to_joint_origin_transform.position.x, 0.05);
}

TEST_F(Hrp2Urdf, FeetTouchTheGroundOnlyThroughFourCornerSpheres) {
  constexpr double r = 0.005;
  for (const char side : {'r', 'l'}) {
    SCOPED_TRACE(side);
    const double s = side == 'r' ? 1.0 : -1.0;  // right foot: y outer = -0.075, inner = +0.056
    const std::set<std::pair<double, double>> corners = {
        {0.130, s * -0.075}, {0.130, s * 0.056}, {-0.100, s * -0.075}, {-0.100, s * 0.056}};
    const auto foot = model_->getLink(side == 'r' ? "RLEG_LINK5" : "LLEG_LINK5");
    ASSERT_TRUE(foot);
    std::set<std::pair<double, double>> found;
    std::set<std::string> names;
    for (const auto& c : foot->collision_array) {
      const Eigen::Vector3d p = toEigen(c->origin.position);
      if (c->name.rfind(std::string(1, side) + "_sole_corner_", 0) == 0) {
        names.insert(c->name);
        ASSERT_EQ(c->geometry->type, urdf::Geometry::SPHERE) << c->name;
        EXPECT_DOUBLE_EQ(std::static_pointer_cast<urdf::Sphere>(c->geometry)->radius, r) << c->name;
        EXPECT_NEAR(p.z(), -0.105 + r, 1e-12) << c->name << ": sphere bottom must lie on the sole plane";
        for (const auto& k : corners)
          if (std::abs(p.x() - k.first) < 1e-12 && std::abs(p.y() - k.second) < 1e-12) found.insert(k);
        // The name says where it is: f/b = front/back (x), r/l = right/left (y) in the foot frame.
        const std::string tag = c->name.substr(c->name.size() - 2);
        EXPECT_EQ(tag[0], p.x() > 0 ? 'f' : 'b') << c->name;
        EXPECT_EQ(tag[1], p.y() < 0 ? 'r' : 'l') << c->name;
      } else {
        // Any other foot geometry must stay clear of the sole plane.
        double bottom = p.z();
        if (c->geometry->type == urdf::Geometry::BOX)
          bottom -= std::static_pointer_cast<urdf::Box>(c->geometry)->dim.z / 2;
        else if (c->geometry->type == urdf::Geometry::SPHERE)
          bottom -= std::static_pointer_cast<urdf::Sphere>(c->geometry)->radius;
        else if (c->geometry->type == urdf::Geometry::CYLINDER)
          bottom -= std::static_pointer_cast<urdf::Cylinder>(c->geometry)->length / 2;
        EXPECT_GT(bottom, -0.105 + 1e-3) << c->name;
        EXPECT_NE(c->name.find("foot_box"), std::string::npos) << "unexpected foot geometry '" << c->name << "'";
      }
    }
    EXPECT_EQ(names.size(), 4u);
    EXPECT_EQ(found, corners);
  }
}

TEST_F(Hrp2Urdf, EveryLinkHasPrimitiveGeometryToDrawAndCollide) {
  for (const auto& [name, link] : model_->links_) {
    if (!link->inertial) continue;  // fixed frames carry no geometry
    EXPECT_FALSE(link->visual_array.empty()) << name;
    EXPECT_FALSE(link->collision_array.empty()) << name;
    for (const auto& c : link->collision_array) EXPECT_NE(c->geometry->type, urdf::Geometry::MESH) << name;
    for (const auto& v : link->visual_array) EXPECT_NE(v->geometry->type, urdf::Geometry::MESH) << name;
  }
}

TEST_F(Hrp2Urdf, HalfSittingStandsOnBothSolesWithTheCoMAt81Centimetres) {
  const auto q = stride::test::publishedHalfSitting();
  for (const auto& e : kJoints) {
    EXPECT_GE(q.at(e.name), e.lower) << e.name;
    EXPECT_LE(q.at(e.name), e.upper) << e.name;
  }
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = stride::test::kPublishedHalfSittingBaseZ;
  const auto poses = stride::test::linkPoses(*model_, base, q);

  for (const char* sole : {"r_sole", "l_sole"}) {
    SCOPED_TRACE(sole);
    const Eigen::Isometry3d& t = poses.at(sole);
    EXPECT_NEAR(t.translation().z(), 0.0, 1e-6);
    EXPECT_NEAR(std::abs(t.translation().y()), 0.095, 1e-12);
    EXPECT_TRUE(t.linear().isIdentity(1e-6)) << "sole not flat";
  }
  // Closed form of the leg chain: 0.3 cos(θhip) + 0.3 cos(θankle) + 0.105 = base height.
  EXPECT_NEAR(0.3 * std::cos(0.453786) + 0.3 * std::cos(0.418879) + 0.105 - poses.at("BODY").translation().z(), 0.0,
              1e-6);
  // Corner sphere bottoms on the ground.
  for (const char* foot : {"RLEG_LINK5", "LLEG_LINK5"}) {
    for (const auto& c : model_->getLink(foot)->collision_array) {
      if (c->name.find("_sole_corner_") == std::string::npos) continue;
      EXPECT_NEAR((poses.at(foot) * toEigen(c->origin.position)).z() - 0.005, 0.0, 1e-6) << c->name;
    }
  }

  const auto mp = stride::test::massProperties(*model_, poses);
  EXPECT_GE(mp.com.z(), 0.80);
  EXPECT_LE(mp.com.z(), 0.82);
  EXPECT_NEAR(mp.com.y(), 0.0, 1e-12) << "the model is left-right symmetric";
  // The CoM projects inside the support rectangle (x of both soles), close to the ankles.
  const double ankle_x = poses.at("r_sole").translation().x();
  EXPECT_GT(mp.com.x(), ankle_x - 0.100);
  EXPECT_LT(mp.com.x(), ankle_x + 0.130);
  EXPECT_NEAR(mp.com.x(), ankle_x, 0.02);
}

TEST_F(Hrp2Urdf, StandingStraightIsAboutThePublishedHeight) {
  // Lowest and highest collision geometry at q = 0 with the soles on z = 0: P gives 1.539 m.
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = 0.105 + 0.300 + 0.300;
  const auto poses = stride::test::linkPoses(*model_, base, {});
  double top = -1.0, bottom = 1.0;
  for (const auto& [name, link] : model_->links_)
    for (const auto& c : link->collision_array) {
      const double z = (poses.at(name) * toEigen(c->origin.position)).z();
      double half = 0.0;
      if (c->geometry->type == urdf::Geometry::BOX) half = std::static_pointer_cast<urdf::Box>(c->geometry)->dim.z / 2;
      if (c->geometry->type == urdf::Geometry::SPHERE) half = std::static_pointer_cast<urdf::Sphere>(c->geometry)->radius;
      if (c->geometry->type == urdf::Geometry::CYLINDER)
        half = std::static_pointer_cast<urdf::Cylinder>(c->geometry)->length / 2;
      top = std::max(top, z + half);
      bottom = std::min(bottom, z - half);
    }
  EXPECT_NEAR(bottom, 0.0, 1e-12);
  EXPECT_NEAR(top, 1.539, 0.02);
}

/// World axis-aligned box enclosing a collision primitive (conservative, so disjoint boxes prove disjoint shapes).
Eigen::AlignedBox3d worldBounds(const urdf::Collision& c, const Eigen::Isometry3d& link_pose) {
  const Eigen::Isometry3d t = link_pose * stride::test::toIsometry(c.origin);
  const Eigen::Matrix3d abs_r = t.linear().cwiseAbs();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& d = std::static_pointer_cast<urdf::Box>(c.geometry)->dim;
      half = abs_r * Eigen::Vector3d(d.x, d.y, d.z) / 2;
      break;
    }
    case urdf::Geometry::SPHERE:
      half.setConstant(std::static_pointer_cast<urdf::Sphere>(c.geometry)->radius);
      break;
    case urdf::Geometry::CYLINDER: {
      const auto cyl = std::static_pointer_cast<urdf::Cylinder>(c.geometry);
      const Eigen::Vector3d axis = t.linear().col(2);
      for (int k = 0; k < 3; ++k)
        half(k) = std::abs(axis(k)) * cyl->length / 2 + cyl->radius * std::sqrt(std::max(0.0, 1 - axis(k) * axis(k)));
      break;
    }
    default:
      ADD_FAILURE() << "non-primitive collision geometry";
  }
  return {t.translation() - half, t.translation() + half};
}

TEST_F(Hrp2Urdf, OnlyParentAndChildLinksOverlapAtZeroAndInHalfSitting) {
  Eigen::Isometry3d half_sitting_base = Eigen::Isometry3d::Identity();
  half_sitting_base.translation().z() = stride::test::kPublishedHalfSittingBaseZ;
  const std::vector<stride::test::LinkPoses> postures = {
      stride::test::linkPoses(*model_, Eigen::Isometry3d::Identity(), {}),
      stride::test::linkPoses(*model_, half_sitting_base, stride::test::publishedHalfSitting())};
  const auto neighbours = [&](const urdf::Link& a, const urdf::Link& b) {
    return (a.parent_joint && a.parent_joint->parent_link_name == b.name) ||
           (b.parent_joint && b.parent_joint->parent_link_name == a.name);
  };
  for (const auto& poses : postures) {
    for (const auto& [na, a] : model_->links_) {
      for (const auto& [nb, b] : model_->links_) {
        if (na >= nb || neighbours(*a, *b)) continue;
        for (const auto& ca : a->collision_array)
          for (const auto& cb : b->collision_array)
            EXPECT_FALSE(worldBounds(*ca, poses.at(na)).intersects(worldBounds(*cb, poses.at(nb))))
                << na << " / " << nb << " overlap";
      }
    }
  }
}

TEST(Hrp2UrdfKinematics, RejectsJointNamesTheModelDoesNotHave) {
  const auto model = loadUrdf(kUrdf);
  EXPECT_THROW(stride::test::linkPoses(*model, Eigen::Isometry3d::Identity(), {{"NO_SUCH_JOINT", 0.0}}),
               std::invalid_argument);
  EXPECT_THROW(loadUrdf(std::string(STRIDE_HRP2_DIR) + "/does-not-exist.urdf"), std::runtime_error);
}

}  // namespace
