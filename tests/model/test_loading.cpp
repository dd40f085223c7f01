// URDF loading: structure, fixed-joint merging, limits, name look-up and error messages.
#include <fstream>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "test_support.hpp"

namespace stride {
namespace {

using test::dataFile;

TEST(UrdfLoading, FloatingTreeStructure) {
  const Model model = loadUrdf(dataFile("floating_tree.urdf"));
  EXPECT_EQ(model.name, "floating_tree");
  EXPECT_EQ(model.nj, 5);
  EXPECT_EQ(model.nq, 12);
  EXPECT_EQ(model.nv, 11);
  EXPECT_EQ(model.bodyCount(), 6);
  EXPECT_EQ(model.frameCount(), 10);  // every link is a frame
  EXPECT_NEAR(totalMass(model), 6 + 0.4 + 2 + 1.5 + 0.7 + 2 + 1.2 + 0.5, 1e-12);
  for (BodyIndex b = 1; b < model.bodyCount(); ++b) EXPECT_LT(model.bodies[b].parent, b);
  // Depth first, children of a link in urdfdom order (by joint name): imu_mount → arm comes first.
  EXPECT_EQ(model.joints[0].name, "arm");
  EXPECT_EQ(model.joints[model.jointIndex("left_knee")].parent, model.joints[model.jointIndex("left_hip")].child);
  EXPECT_EQ(model.joints[model.jointIndex("arm")].parent, 0);  // mounted on the imu, i.e. on the torso body
}

TEST(UrdfLoading, JointTypesAndLimits) {
  const Model model = loadUrdf(dataFile("floating_tree.urdf"));
  const Joint& knee = model.joints[model.jointIndex("left_knee")];
  EXPECT_EQ(knee.type, JointType::Revolute);
  EXPECT_DOUBLE_EQ(knee.lower, -0.1);
  EXPECT_DOUBLE_EQ(knee.upper, 2.4);
  EXPECT_DOUBLE_EQ(knee.effort_limit, 60);
  EXPECT_DOUBLE_EQ(knee.velocity_limit, 5);
  EXPECT_EQ(knee.axis_index, 1);
  EXPECT_DOUBLE_EQ(knee.axis.y(), -1.0);
  const Joint& hip = model.joints[model.jointIndex("right_hip")];
  EXPECT_EQ(hip.type, JointType::Continuous);
  EXPECT_FALSE(std::isfinite(hip.lower));
  EXPECT_EQ(hip.axis_index, -1);
  EXPECT_NEAR(hip.axis.norm(), 1.0, 1e-15);
  const Joint& slider = model.joints[model.jointIndex("right_slider")];
  EXPECT_EQ(slider.type, JointType::Prismatic);
  EXPECT_DOUBLE_EQ(slider.upper, 0.1);
}

TEST(UrdfLoading, FixedChildrenBecomeFramesAndMergeInertia) {
  const Model model = loadUrdf(dataFile("floating_tree.urdf"));
  const Frame& sole = model.frames[model.frameId("left_sole")];
  const Frame& shank = model.frames[model.frameId("left_shank")];
  EXPECT_EQ(sole.body, shank.body);
  EXPECT_TRUE(shank.is_body);
  EXPECT_FALSE(sole.is_body);
  EXPECT_TRUE(sole.translation.isApprox(Vector3(0, 0, -0.38), 1e-15));
  EXPECT_TRUE(sole.rotation.isApprox(Eigen::AngleAxisd(0.5, Vector3::UnitZ()).toRotationMatrix(), 1e-15));
  // The torso body carries the imu's 0.4 kg: CoM = mass-weighted mean of both CoMs in the torso frame.
  const Body& torso = model.bodies[0];
  EXPECT_NEAR(torso.mass, 6.4, 1e-12);
  const Matrix3 R_imu = Eigen::AngleAxisd(0.3, Vector3::UnitY()).toRotationMatrix();
  const Vector3 c_imu = Vector3(-0.1, 0.02, 0.2) + R_imu * Vector3(0.01, 0, 0);
  EXPECT_TRUE(torso.com.isApprox((6.0 * Vector3(0.02, -0.01, 0.05) + 0.4 * c_imu) / 6.4, 1e-14));
  // A symmetric, positive definite merged inertia.
  EXPECT_TRUE(torso.inertia.isApprox(torso.inertia.transpose(), 1e-15));
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix3>(torso.inertia).eigenvalues().minCoeff(), 0.0);
}

TEST(UrdfLoading, UnknownNamesGiveClearErrors) {
  const Model model = loadUrdf(dataFile("floating_tree.urdf"));
  try {
    model.jointIndex("left_kne");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'left_kne'"), std::string::npos) << what;
    EXPECT_NE(what.find("'left_knee'"), std::string::npos) << what;
  }
  try {
    model.frameId("completely_unrelated_name");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("10 frames"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(model.hasFrame("right_tool"));
  EXPECT_FALSE(model.hasJoint("right_tool"));
}

TEST(UrdfLoading, BadFilesGiveClearErrors) {
  auto message = [](const std::string& path) {
    try {
      loadUrdf(path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const std::string missing = dataFile("does_not_exist.urdf");
  EXPECT_NE(message(missing).find(missing), std::string::npos);
  EXPECT_NE(message(missing).find("cannot open"), std::string::npos);
  const std::string planar = message(dataFile("planar_joint.urdf"));
  EXPECT_NE(planar.find("planar_joint.urdf"), std::string::npos) << planar;
  EXPECT_NE(planar.find("slide_plane"), std::string::npos) << planar;
  const std::string malformed = message(dataFile("malformed.urdf"));
  EXPECT_NE(malformed.find("malformed.urdf"), std::string::npos) << malformed;
  EXPECT_GT(malformed.size(), std::string("URDF 'malformed.urdf': ").size() + 20) << malformed;
}

TEST(UrdfLoading, WorldLinkWithFloatingJointIsSkipped) {
  std::ifstream in(dataFile("pendulum.urdf"));
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string extra =
      "<link name=\"world\"/><joint name=\"free\" type=\"floating\"><parent link=\"world\"/>"
      "<child link=\"base\"/></joint></robot>";
  xml.replace(xml.rfind("</robot>"), 8, extra);
  const Model model = loadUrdfString(xml, "pendulum+world");
  EXPECT_EQ(model.nj, 1);
  EXPECT_EQ(model.bodies[0].name, "base");
  EXPECT_FALSE(model.hasFrame("world"));
}

/// The message loadUrdfString throws for `xml` ("no exception" when it loads).
std::string loadError(const std::string& xml) {
  try {
    loadUrdfString(xml, "fuzzed.urdf");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no exception";
}

const char* const kInertial =
    "<inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>";

/// A robot of links base, a and b, with the joints `joints` (the base carries the mass).
std::string threeLinks(const std::string& joints) {
  return std::string("<robot name=\"r\"><link name=\"base\">") + kInertial +
         "</link><link name=\"a\"/><link name=\"b\"/>" + joints + "</robot>";
}

std::string joint(const std::string& name, const std::string& parent, const std::string& child) {
  return "<joint name=\"" + name + "\" type=\"fixed\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/></joint>";
}

// Found by fuzzing (tests/fuzz/regressions/urdf): urdfdom accepts a joint whose child is its own parent, leaves
// that link out of the tree, and its links, owning each other, leak (also when urdfdom then fails on
// something else).
TEST(UrdfLoading, JointCyclesAndSecondParentsAreErrors) {
  std::string m = loadError(threeLinks(joint("j", "base", "a") + joint("self", "b", "b")));
  EXPECT_NE(m.find("URDF 'fuzzed.urdf': the joints form a cycle through link 'b'"), std::string::npos) << m;
  m = loadError(threeLinks(joint("ab", "a", "b") + joint("ba", "b", "a")));
  EXPECT_NE(m.find("the joints form a cycle through link"), std::string::npos) << m;
  m = loadError(threeLinks(joint("j1", "base", "b") + joint("j2", "a", "b")));
  EXPECT_NE(m.find("joint 'j2' (line 1): link 'b' is already the child of another joint"), std::string::npos) << m;
  EXPECT_EQ(loadError(threeLinks(joint("j1", "base", "a") + joint("j2", "a", "b"))), "no exception");
}

// Found by fuzzing: the graph must be read as urdfdom reads the document. Its parser, TinyXML, reads on through
// "<</robot>" and reads link="b&" as "b"; a strict parser either refused the document (and the check did not
// run) or saw another link name.
TEST(UrdfLoading, JointGraphIsReadAsUrdfdomReadsIt) {
  std::string xml = threeLinks(joint("self", "b", "b"));
  xml.insert(xml.find('>') + 1, "\n<</robot>");
  std::string m = loadError(xml);
  EXPECT_NE(m.find("the joints form a cycle through link 'b'"), std::string::npos) << m;
  m = loadError(threeLinks(joint("j", "base", "a") + joint("self", "b&", "b")));
  EXPECT_NE(m.find("the joints form a cycle through link 'b'"), std::string::npos) << m;
}

std::string revolute(const std::string& name, const std::string& child, const std::string& axis) {
  return "<joint name=\"" + name + "\" type=\"continuous\"><parent link=\"base\"/><child link=\"" + child +
         "\"/><axis xyz=\"" + axis + "\"/></joint>";
}

std::string fixedAt(const std::string& name, const std::string& parent, const std::string& child,
                    const std::string& xyz) {
  return "<joint name=\"" + name + "\" type=\"fixed\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><origin xyz=\"" + xyz + "\"/></joint>";
}

// Found by fuzzing: an axis component near the largest double overflowed the plain norm, and the axis became
// zero; two finite offsets can add up to an infinite one.
TEST(UrdfLoading, AxesAndOffsetsNearTheLargestDoubleAreHandled) {
  const Model m =
      loadUrdfString(threeLinks(revolute("j", "a", "0 1 1e308") + joint("k", "a", "b")), "huge-axis.urdf");
  ASSERT_EQ(m.nj, 1);
  EXPECT_EQ(m.joints[0].axis, Vector3(0, 0, 1));
  std::string e = loadError(threeLinks(revolute("j", "a", "0 3e-200 4e-200") + joint("k", "a", "b")));
  EXPECT_NE(e.find("joint 'j': axis is zero"), std::string::npos) << e;
  e = loadError(threeLinks(fixedAt("ab", "base", "a", "1e308 0 0") + fixedAt("bc", "a", "b", "1e308 0 0")));
  EXPECT_NE(e.find("URDF 'fuzzed.urdf': joint 'bc': its <origin> is not finite"), std::string::npos) << e;
  const std::string heavy = std::string("<robot name=\"r\"><link name=\"base\">") + kInertial +
                            "</link><link name=\"a\"><inertial><mass value=\"1e308\"/><inertia ixx=\"1\" ixy=\"0\" "
                            "ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>" +
                            fixedAt("ba", "base", "a", "1e200 0 0") + "</robot>";
  e = loadError(heavy);
  EXPECT_NE(e.find("link 'a': its <inertial> is not finite"), std::string::npos) << e;
}

// Found by fuzzing: TinyXML, urdfdom's parser, read past the end of a text ending in the lead byte of a
// multi-byte character (a heap overflow that ASan saw only when the bytes beyond happened to continue a name).
TEST(UrdfLoading, TextThatIsNotUtf8IsRefusedBeforeParsing) {
  const std::string good = threeLinks(joint("j1", "base", "a") + joint("j2", "a", "b"));
  EXPECT_EQ(loadError(good), "no exception");
  std::string e = loadError(good + "\n\xc3");
  EXPECT_NE(e.find("URDF 'fuzzed.urdf': line 2, byte " + std::to_string(good.size() + 1) + ": not UTF-8 text"),
            std::string::npos) << e;
  e = loadError(std::string("<robot name=\"r\"><link name=\"\xed\x3d\"/></robot>"));
  EXPECT_NE(e.find("not UTF-8 text"), std::string::npos) << e;
  e = loadError(good.substr(0, 10) + std::string(1, '\0') + good.substr(10));
  EXPECT_NE(e.find("line 1, byte 10: a NUL byte"), std::string::npos) << e;
  // Real UTF-8 in names and comments stays accepted.
  std::string accented = good;
  accented.insert(accented.find("<link name=\"a\"/>"), "<!-- caf\xc3\xa9, \xe2\x82\xac -->");
  EXPECT_EQ(loadError(accented), "no exception");
}

TEST(Configuration, IntegrateDifferenceRoundTrip) {
  const Model model = loadUrdf(dataFile("floating_tree.urdf"));
  std::mt19937 rng(7);
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q0 = randomConfiguration(model, rng);
    const Eigen::VectorXd v = test::randomVector(model.nv, rng, 1.5);
    const Eigen::VectorXd q1 = integrate(model, q0, v, 1.0);
    EXPECT_LT((difference(model, q0, q1) - v).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(q1.segment<4>(3).norm(), 1.0, 1e-14);
    // World-frame ω: R1 = exp([ω]×) R0.
    const Matrix3 R0 = Eigen::Quaterniond(q0[6], q0[3], q0[4], q0[5]).toRotationMatrix();
    const Matrix3 R1 = Eigen::Quaterniond(q1[6], q1[3], q1[4], q1[5]).toRotationMatrix();
    const Vector3 w = v.segment<3>(3);
    const Matrix3 expected = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * R0;
    EXPECT_TRUE(R1.isApprox(expected, 1e-13));
    for (JointIndex j = 0; j < model.nj; ++j) {
      const Joint& joint = model.joints[j];
      if (std::isfinite(joint.lower)) {
        EXPECT_GE(q0[Model::idxQ(j)], joint.lower);
        EXPECT_LE(q0[Model::idxQ(j)], joint.upper);
      }
    }
  }
}

}  // namespace
}  // namespace stride
