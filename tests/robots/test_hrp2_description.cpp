/// \file
/// robots/hrp2/hrp2.robot.xml against its URDF: every frame, contact corner and posture joint it names
/// exists, its corners are the URDF's contact spheres, and its default posture stands on both soles.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "urdf_tree.hpp"

namespace {

const std::string kDescription = std::string(STRIDE_HRP2_DIR) + "/hrp2.robot.xml";

/// Where an element sits, for messages: "file:line <element>".
std::string where(const tinyxml2::XMLElement* e) {
  return kDescription + ":" + std::to_string(e->GetLineNum()) + " <" + e->Name() + ">";
}

std::string text(const tinyxml2::XMLElement* e, const char* attribute) {
  const char* v = e->Attribute(attribute);
  if (!v) throw std::runtime_error(where(e) + ": missing attribute '" + attribute + "'");
  return v;
}

double number(const tinyxml2::XMLElement* e, const char* attribute) {
  double v = 0.0;
  if (e->QueryDoubleAttribute(attribute, &v) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error(where(e) + ": attribute '" + attribute + "' must be a number");
  return v;
}

std::vector<double> numbers(const tinyxml2::XMLElement* e, const char* attribute, std::size_t n) {
  std::istringstream in(text(e, attribute));
  std::vector<double> out;
  double v = 0.0;
  while (in >> v) out.push_back(v);
  if (out.size() != n || !in.eof())
    throw std::runtime_error(where(e) + ": attribute '" + attribute + "' must hold " + std::to_string(n) + " numbers");
  return out;
}

const tinyxml2::XMLElement* child(const tinyxml2::XMLElement* e, const char* name) {
  const auto* c = e->FirstChildElement(name);
  if (!c) throw std::runtime_error(where(e) + ": missing child <" + name + ">");
  return c;
}

class Hrp2Description : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_EQ(doc_.LoadFile(kDescription.c_str()), tinyxml2::XML_SUCCESS) << kDescription << ": " << doc_.ErrorStr();
    root_ = doc_.RootElement();
    ASSERT_STREQ(root_->Name(), "robot_description");
    const std::filesystem::path urdf_path =
        std::filesystem::path(kDescription).parent_path() / text(child(root_, "urdf"), "file");
    model_ = stride::test::loadUrdf(urdf_path.string());
  }
  void SetUp() override { ASSERT_TRUE(root_ && model_) << kDescription << " or its URDF did not load"; }
  static tinyxml2::XMLDocument doc_;
  static const tinyxml2::XMLElement* root_;
  static urdf::ModelInterfaceSharedPtr model_;
};
tinyxml2::XMLDocument Hrp2Description::doc_;
const tinyxml2::XMLElement* Hrp2Description::root_ = nullptr;
urdf::ModelInterfaceSharedPtr Hrp2Description::model_;

TEST_F(Hrp2Description, NamesTheRobotOfItsUrdf) {
  EXPECT_EQ(text(root_, "name"), model_->getName());
  EXPECT_EQ(number(root_, "version"), 1.0);
}

TEST_F(Hrp2Description, ContactCornersAreTheUrdfContactSpheres) {
  int surfaces = 0;
  for (const auto* s = child(child(root_, "contacts"), "surface"); s; s = s->NextSiblingElement("surface")) {
    ++surfaces;
    SCOPED_TRACE(where(s));
    const auto frame = model_->getLink(text(s, "frame"));
    ASSERT_TRUE(frame) << "frame is not a URDF link";
    ASSERT_TRUE(frame->parent_joint);
    EXPECT_EQ(frame->parent_joint->parent_link_name, text(s, "link"));
    const auto link = model_->getLink(text(s, "link"));
    ASSERT_TRUE(link);
    const Eigen::Isometry3d link_T_frame = stride::test::toIsometry(frame->parent_joint->parent_to_joint_origin_transform);

    const auto* rect = child(s, "rectangle");
    double x_min = 1e9, x_max = -1e9, y_min = 1e9, y_max = -1e9;
    int corners = 0;
    for (const auto* c = child(s, "corner"); c; c = c->NextSiblingElement("corner")) {
      ++corners;
      const auto xyz = numbers(c, "xyz", 3);
      EXPECT_EQ(xyz[2], 0.0) << where(c) << ": corners lie on the contact plane";
      x_min = std::min(x_min, xyz[0]), x_max = std::max(x_max, xyz[0]);
      y_min = std::min(y_min, xyz[1]), y_max = std::max(y_max, xyz[1]);
      // The URDF sphere of that name touches the contact plane at the corner.
      const std::string sphere = text(c, "collision");
      bool found = false;
      for (const auto& col : link->collision_array) {
        if (col->name != sphere) continue;
        found = true;
        ASSERT_EQ(col->geometry->type, urdf::Geometry::SPHERE);
        const double r = std::static_pointer_cast<urdf::Sphere>(col->geometry)->radius;
        const Eigen::Vector3d centre(col->origin.position.x, col->origin.position.y, col->origin.position.z);
        const Eigen::Vector3d expected = link_T_frame * Eigen::Vector3d(xyz[0], xyz[1], xyz[2] + r);
        EXPECT_LT((centre - expected).norm(), 1e-12) << sphere;
      }
      EXPECT_TRUE(found) << where(c) << ": no collision element '" << sphere << "' on " << link->name;
    }
    EXPECT_EQ(corners, 4);
    EXPECT_EQ(number(rect, "x_min"), x_min);
    EXPECT_EQ(number(rect, "x_max"), x_max);
    EXPECT_EQ(number(rect, "y_min"), y_min);
    EXPECT_EQ(number(rect, "y_max"), y_max);
  }
  EXPECT_EQ(surfaces, 2);
}

TEST_F(Hrp2Description, EveryNamedFrameIsAUrdfLink) {
  const auto* frames = child(root_, "frames");
  int count = 0;
  for (const auto* f = frames->FirstChildElement(); f; f = f->NextSiblingElement(), ++count)
    EXPECT_TRUE(model_->getLink(text(f, "frame"))) << where(f);
  EXPECT_GE(count, 5);  // two hands, torso, camera, imu
  EXPECT_EQ(text(child(frames, "camera"), "optical_axis"), "x");
}

TEST_F(Hrp2Description, DefaultPostureIsThePublishedHalfSittingOnBothSoles) {
  const tinyxml2::XMLElement* posture = nullptr;
  for (const auto* p = child(root_, "posture"); p; p = p->NextSiblingElement("posture"))
    if (p->BoolAttribute("default")) posture = p;
  ASSERT_TRUE(posture) << kDescription << ": no <posture default=\"true\">";
  EXPECT_EQ(text(posture, "name"), "half_sitting");

  const auto xyz = numbers(child(posture, "base"), "xyz", 3);
  const auto quat = numbers(child(posture, "base"), "quaternion_xyzw", 4);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = Eigen::Quaterniond(quat[3], quat[0], quat[1], quat[2]).normalized().toRotationMatrix();
  base.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  EXPECT_NEAR(xyz[2], stride::test::kPublishedHalfSittingBaseZ, 1e-12);

  stride::test::JointPositions q;
  for (const auto* j = child(posture, "joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string name = text(j, "name");
    EXPECT_TRUE(q.emplace(name, number(j, "q")).second) << where(j) << ": joint '" << name << "' listed twice";
    const auto joint = model_->getJoint(name);
    ASSERT_TRUE(joint) << where(j) << ": '" << name << "' is not a URDF joint";
    EXPECT_GE(q[name], joint->limits->lower) << name;
    EXPECT_LE(q[name], joint->limits->upper) << name;
  }
  EXPECT_EQ(q, stride::test::publishedHalfSitting());

  const auto poses = stride::test::linkPoses(*model_, base, q);
  for (const auto* s = child(child(root_, "contacts"), "surface"); s; s = s->NextSiblingElement("surface")) {
    const Eigen::Isometry3d& t = poses.at(text(s, "frame"));
    EXPECT_NEAR(t.translation().z(), 0.0, 1e-6) << where(s);
    EXPECT_TRUE(t.linear().isIdentity(1e-6)) << where(s);
  }
  const auto* defaults = child(root_, "controller_defaults");
  const double com_height = number(child(defaults, "com_height"), "value");
  EXPECT_NEAR(stride::test::massProperties(*model_, poses).com.z(), com_height, 1e-3);
}

TEST_F(Hrp2Description, FrictionDefaultsAreThePublishedContactModel) {
  const auto* friction = child(child(root_, "controller_defaults"), "contact_friction");
  EXPECT_EQ(number(friction, "force"), 0.3);
  EXPECT_EQ(number(friction, "torsional"), 0.1);
}

}  // namespace
