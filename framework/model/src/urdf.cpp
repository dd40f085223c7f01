#include "stride/model/urdf.hpp"

#include <cmath>
#include <map>
#include <set>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>
#include <console_bridge/console.h>

#include <mutex>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

namespace stride {
namespace {

// Collects urdfdom's console_bridge messages while it parses so that they end up in our exception.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages << (messages.tellp() > 0 ? "; " : "") << text;
  }
  std::ostringstream messages;
};

struct Placement {
  Matrix3 R = Matrix3::Identity();
  Vector3 p = Vector3::Zero();
  Placement operator*(const Placement& o) const { return {R * o.R, p + R * o.p}; }
};

Placement toPlacement(const urdf::Pose& pose) {
  Placement t;
  t.R = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
            .normalized()
            .toRotationMatrix();
  t.p = Vector3(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw std::runtime_error("URDF '" + source + "': " + what);
}

class TreeBuilder {
 public:
  TreeBuilder(Model& model, const std::string& source) : model_(model), source_(source) {}

  // Adds the inertia of `link` (placed at `in_body` in body b's frame) to body b and a frame for the link.
  void attachLink(const urdf::Link& link, BodyIndex b, const Placement& in_body, bool is_body) {
    Frame f;
    f.name = link.name;
    f.body = b;
    f.rotation = in_body.R;
    f.translation = in_body.p;
    f.is_body = is_body;
    model_.frames.push_back(f);
    if (!link.inertial) return;
    const urdf::Inertial& in = *link.inertial;
    if (!(in.mass >= 0.0)) fail(source_, "link '" + link.name + "': mass " + std::to_string(in.mass) + " is negative");
    Matrix3 I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Placement c = in_body * toPlacement(in.origin);
    const Matrix3 Ib = c.R * I * c.R.transpose();
    Body& body = model_.bodies[static_cast<std::size_t>(b)];
    const double m = body.mass + in.mass;
    if (m <= 0.0) return;
    const Vector3 com = (body.mass * body.com + in.mass * c.p) / m;
    auto shift = [](double mass, const Vector3& d) { return mass * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose()); };
    body.inertia = body.inertia + shift(body.mass, body.com - com) + Ib + shift(in.mass, c.p - com);
    body.com = com;
    body.mass = m;
    if (!std::isfinite(m) || !com.allFinite() || !body.inertia.allFinite())
      fail(source_, "link '" + link.name + "': its <inertial> is not finite (mass, origin or inertia out of range)");
  }

  // Depth-first walk: `link` sits at `in_body` in the frame of moving body b.
  void visit(const urdf::Link& link, BodyIndex b, const Placement& in_body, bool is_body) {
    attachLink(link, b, in_body, is_body);
    for (std::size_t k = 0; k < link.child_joints.size(); ++k) {
      const urdf::Joint& uj = *link.child_joints[k];
      const urdf::Link& child = *link.child_links[k];
      const Placement origin = in_body * toPlacement(uj.parent_to_joint_origin_transform);
      if (!origin.p.allFinite() || !origin.R.allFinite())
        fail(source_, "joint '" + uj.name + "': its <origin> is not finite (or sums to an infinite offset)");
      switch (uj.type) {
        case urdf::Joint::FIXED:
          visit(child, b, origin, false);
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC:
          visit(child, addJoint(uj, b, origin), Placement{}, true);
          break;
        case urdf::Joint::FLOATING:
          fail(source_, "joint '" + uj.name + "': a floating joint is only supported between a massless root link and the robot's base");
        case urdf::Joint::PLANAR:
          fail(source_, "joint '" + uj.name + "': planar joints are not supported (expected revolute, continuous, prismatic or fixed)");
        default:
          fail(source_, "joint '" + uj.name + "': unknown joint type");
      }
    }
  }

 private:
  BodyIndex addJoint(const urdf::Joint& uj, BodyIndex parent, const Placement& origin) {
    Joint j;
    j.name = uj.name;
    j.type = uj.type == urdf::Joint::PRISMATIC    ? JointType::Prismatic
             : uj.type == urdf::Joint::CONTINUOUS ? JointType::Continuous
                                                  : JointType::Revolute;
    j.parent = parent;
    j.child = static_cast<BodyIndex>(model_.bodies.size());
    j.origin_rotation = origin.R;
    j.origin_translation = origin.p;
    j.origin_rotation_is_identity = (origin.R.array() == Matrix3::Identity().array()).all();
    const Vector3 axis(uj.axis.x, uj.axis.y, uj.axis.z);
    if (!axis.allFinite()) fail(source_, "joint '" + uj.name + "': axis is not finite");
    if (!(axis.stableNorm() > 1e-12)) fail(source_, "joint '" + uj.name + "': axis is zero");
    j.axis = axis.stableNormalized();  // scaled first: components near 1e308 would overflow the plain norm
    for (int k = 0; k < 3; ++k) {
      if (std::abs(std::abs(j.axis[k]) - 1.0) < 1e-15) {
        j.axis = Vector3::Zero();
        j.axis[k] = axis[k] > 0 ? 1.0 : -1.0;
        j.axis_index = k;
      }
    }
    if (uj.limits) {
      if (j.type != JointType::Continuous) {
        j.lower = uj.limits->lower;
        j.upper = uj.limits->upper;
        if (j.lower > j.upper)
          fail(source_, "joint '" + uj.name + "': lower limit " + std::to_string(j.lower) + " > upper limit " +
                            std::to_string(j.upper));
      }
      if (uj.limits->velocity > 0.0) j.velocity_limit = uj.limits->velocity;
      if (uj.limits->effort > 0.0) j.effort_limit = uj.limits->effort;
    }
    model_.joints.push_back(j);
    Body body;
    body.name = uj.child_link_name;
    body.parent = parent;
    model_.bodies.push_back(body);
    return j.child;
  }

  Model& model_;
  const std::string& source_;
};

Model build(const urdf::ModelInterface& urdf_model, const std::string& source) {
  Model model;
  model.name = urdf_model.getName();
  model.source = source;
  urdf::LinkConstSharedPtr root = urdf_model.getRoot();
  if (!root) fail(source, "no root link");
  // A massless "world"-like root with one floating joint: the floating joint's child is the free flyer.
  if (!root->inertial && root->child_joints.size() == 1 && root->child_joints[0]->type == urdf::Joint::FLOATING)
    root = root->child_links[0];
  Body base;
  base.name = root->name;
  model.bodies.push_back(base);
  TreeBuilder(model, source).visit(*root, 0, Placement{}, true);
  model.nj = static_cast<int>(model.joints.size());
  model.nq = 7 + model.nj;
  model.nv = 6 + model.nj;
  if (!(totalMass(model) > 0.0)) fail(source, "the robot has no mass (no link has an <inertial>)");
  return model;
}

/// Every link is the child of at most one joint and following parents never comes back: urdfdom accepts a joint
/// whose child is its own parent (or joints in a cycle) and builds links that own each other (a leak, also when
/// it fails on something else afterwards, and links the root never reaches), and puts a link with two parents
/// twice in the tree. Checked before urdfdom builds anything, on the document as urdfdom reads it: with its
/// own parser, TinyXML (lenient: another parser may read other link names), and its own element look-ups.
void checkJointGraph(const std::string& xml, const std::string& source) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.Error() ? nullptr : doc.FirstChildElement("robot");
  if (!robot) return;  // urdfdom reports it
  std::map<std::string, std::string> parent_of;  // child link -> parent link
  for (const auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const auto* parent = j->FirstChildElement("parent");
    const auto* child = j->FirstChildElement("child");
    const char* p = parent ? parent->Attribute("link") : nullptr;
    const char* c = child ? child->Attribute("link") : nullptr;
    if (!p || !c) continue;  // urdfdom names what is missing
    if (!parent_of.emplace(c, p).second)
      fail(source, "joint '" + std::string(j->Attribute("name") ? j->Attribute("name") : "") + "' (line " +
                       std::to_string(j->Row()) + "): link '" + c + "' is already the child of another joint");
  }
  std::set<std::string> reach_a_root;  // links whose chain of parents is known to end
  for (const auto& entry : parent_of) {
    std::set<std::string> chain;
    for (std::string link = entry.first; parent_of.count(link) && !reach_a_root.count(link); link = parent_of.at(link))
      if (!chain.insert(link).second) fail(source, "the joints form a cycle through link '" + link + "'");
    reach_a_root.insert(chain.begin(), chain.end());
  }
}

/// The document is text: well-formed UTF-8 without NUL bytes. TinyXML (urdfdom's parser) skips a multi-byte
/// character by its lead byte without checking what follows, so a lead byte at the end of the text (or before a
/// NUL) makes it read past the end of the buffer.
void checkUtf8Text(const std::string& xml, const std::string& source) {
  int line = 1;
  for (std::size_t i = 0; i < xml.size();) {
    const auto lead = static_cast<unsigned char>(xml[i]);
    const std::size_t length = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : (lead >> 3) == 0x1E ? 4 : 0;
    bool valid = length != 0 && i + length <= xml.size() && lead != 0 && !(lead == 0xC0 || lead == 0xC1) && lead <= 0xF4;
    for (std::size_t k = 1; valid && k < length; ++k) valid = (static_cast<unsigned char>(xml[i + k]) & 0xC0) == 0x80;
    if (!valid)
      fail(source, "line " + std::to_string(line) + ", byte " + std::to_string(i) + ": " +
                       (lead == 0 ? std::string("a NUL byte") : "not UTF-8 text") + " (a URDF is an XML document in UTF-8)");
    if (lead == '\n') ++line;
    i += length;
  }
}

urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const std::string& source) {
  checkUtf8Text(xml, source);
  checkJointGraph(xml, source);
  // console_bridge's output handler is one per process: one parse at a time holds it.
  static std::mutex parsing;
  const std::lock_guard<std::mutex> lock(parsing);
  CaptureHandler capture;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr m;
  try {
    m = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    console_bridge::useOutputHandler(previous);
    fail(source, e.what());
  }
  console_bridge::useOutputHandler(previous);
  if (!m) {
    const std::string what = capture.messages.str();
    fail(source, what.empty() ? "not a valid URDF document" : what);
  }
  return m;
}

}  // namespace

Model loadUrdfString(const std::string& xml, const std::string& source) { return build(*parse(xml, source), source); }

Model loadUrdf(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("URDF '" + path + "': cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return loadUrdfString(text.str(), path);
}

}  // namespace stride
