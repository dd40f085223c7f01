#include <stride/core/robot_description.hpp>

#include <stride/core/suggest.hpp>

#include <stride/model/configuration.hpp>

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <set>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace stride::core {
namespace {

using tinyxml2::XMLElement;

/// Reads one file with the error policy of the format: every message starts "file:line: <element>".
class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const XMLElement* e, const std::string& what) const {
    throw std::invalid_argument(file_ + ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() + ">: " + what);
  }

  /// Refuses attributes other than `allowed` and children other than `children` (their names in the message).
  void only(const XMLElement* e, std::initializer_list<const char*> allowed,
            std::initializer_list<const char*> children = {}) const {
    for (const auto* a = e->FirstAttribute(); a; a = a->Next())
      if (!contains(allowed, a->Name()))
        fail(e, std::string("has no attribute '") + a->Name() + "' (it takes: " + list(allowed) + ")" +
                    didYouMean(a->Name(), names(allowed)));
    for (const auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      if (!contains(children, c->Name()))
        fail(c, std::string("is not an element of <") + e->Name() + "> (it holds: " +
                    (children.size() ? list(children) : std::string("nothing")) + ")" +
                    didYouMean(c->Name(), names(children)));
  }

  std::string text(const XMLElement* e, const char* attribute) const {
    const char* v = e->Attribute(attribute);
    if (!v || !*v) fail(e, std::string("needs the attribute ") + attribute + "=\"...\"");
    return v;
  }

  std::string optionalText(const XMLElement* e, const char* attribute) const {
    const char* v = e->Attribute(attribute);
    return v ? v : "";
  }

  double number(const XMLElement* e, const char* attribute) const {
    double value = 0.0;
    const char* v = e->Attribute(attribute);
    if (!v) fail(e, std::string("needs the attribute ") + attribute + "=\"...\"");
    if (e->QueryDoubleAttribute(attribute, &value) != tinyxml2::XML_SUCCESS || !std::isfinite(value))
      fail(e, std::string("attribute '") + attribute + "': expected a finite number, got '" + v + "'");
    return value;
  }

  template <int N>
  Eigen::Matrix<double, N, 1> numbers(const XMLElement* e, const char* attribute) const {
    std::istringstream in(text(e, attribute));
    Eigen::Matrix<double, N, 1> v;
    std::string extra;
    for (int i = 0; i < N; ++i)
      if (!(in >> v[i]) || !std::isfinite(v[i])) break;
      else if (i == N - 1 && !(in >> extra)) return v;
    fail(e, std::string("attribute '") + attribute + "': expected " + std::to_string(N) + " finite numbers, got '" +
                e->Attribute(attribute) + "'");
  }

  bool flag(const XMLElement* e, const char* attribute) const {
    bool value = false;
    if (e->Attribute(attribute) && e->QueryBoolAttribute(attribute, &value) != tinyxml2::XML_SUCCESS)
      fail(e, std::string("attribute '") + attribute + "': expected true or false, got '" + e->Attribute(attribute) + "'");
    return value;
  }

  const std::string& file() const { return file_; }

 private:
  static bool contains(std::initializer_list<const char*> set, const char* name) {
    for (const char* s : set)
      if (std::strcmp(s, name) == 0) return true;
    return false;
  }
  static std::vector<std::string> names(std::initializer_list<const char*> set) { return {set.begin(), set.end()}; }
  static std::string list(std::initializer_list<const char*> set) {
    std::string out;
    for (const char* s : set) out += (out.empty() ? "" : ", ") + std::string(s);
    return out;
  }

  std::string file_;
};

/// Refuses a second entry of `name` among `seen` (surfaces, corners, postures, frames of one kind).
void unique(const Reader& r, const XMLElement* e, std::set<std::string>& seen, const std::string& name) {
  if (!seen.insert(name).second) r.fail(e, "'" + name + "' is given twice");
}

DescriptionSurface readSurface(const Reader& r, const XMLElement* s) {
  r.only(s, {"name", "frame", "link"}, {"rectangle", "corner"});
  DescriptionSurface surface;
  surface.name = r.text(s, "name");
  surface.frame = r.text(s, "frame");
  surface.link = r.optionalText(s, "link");
  surface.line = s->GetLineNum();
  const XMLElement* rect = s->FirstChildElement("rectangle");
  if (!rect) r.fail(s, "surface '" + surface.name + "' has no <rectangle x_min x_max y_min y_max>");
  if (rect->NextSiblingElement("rectangle")) r.fail(rect->NextSiblingElement("rectangle"), "a surface has one rectangle");
  r.only(rect, {"x_min", "x_max", "y_min", "y_max"});
  surface.x_min = r.number(rect, "x_min");
  surface.x_max = r.number(rect, "x_max");
  surface.y_min = r.number(rect, "y_min");
  surface.y_max = r.number(rect, "y_max");
  if (!(surface.x_min < surface.x_max) || !(surface.y_min < surface.y_max))
    r.fail(rect, "needs x_min < x_max and y_min < y_max");
  std::set<std::string> corners;
  for (const auto* c = s->FirstChildElement("corner"); c; c = c->NextSiblingElement("corner")) {
    r.only(c, {"name", "xyz", "collision"});
    DescriptionCorner corner{r.text(c, "name"), r.numbers<3>(c, "xyz"), r.optionalText(c, "collision"), c->GetLineNum()};
    if (std::abs(corner.xyz.z()) > 1e-9) r.fail(c, "corner '" + corner.name + "' is off the contact plane (z must be 0)");
    unique(r, c, corners, corner.name);
    surface.corners.push_back(corner);
  }
  return surface;
}

void readFrames(const Reader& r, const XMLElement* frames, RobotDescription& d) {
  r.only(frames, {}, {"hand", "torso", "camera", "imu", "force_sensor"});
  std::set<std::string> seen;
  for (const auto* f = frames->FirstChildElement(); f; f = f->NextSiblingElement()) {
    DescriptionFrame frame;
    frame.kind = f->Name();
    frame.line = f->GetLineNum();
    if (frame.kind == "hand") {
      r.only(f, {"side", "frame"});
      frame.name = r.text(f, "side");
    } else if (frame.kind == "camera") {
      r.only(f, {"name", "frame", "optical_axis"});
      frame.name = r.text(f, "name");
      frame.optical_axis = r.text(f, "optical_axis");
      const std::string& a = frame.optical_axis;
      if (!(a == "x" || a == "y" || a == "z" || a == "-x" || a == "-y" || a == "-z"))
        r.fail(f, "attribute 'optical_axis': expected x, y, z, -x, -y or -z, got '" + a + "'");
    } else if (frame.kind == "force_sensor") {
      r.only(f, {"name", "frame"});
      frame.name = r.text(f, "name");
    } else {
      r.only(f, {"frame"});
      frame.name = frame.kind;
    }
    frame.frame = r.text(f, "frame");
    unique(r, f, seen, frame.kind + " '" + frame.name + "'");
    d.frames.push_back(frame);
  }
}

DescriptionPosture readPosture(const Reader& r, const XMLElement* p) {
  r.only(p, {"name", "default"}, {"base", "joint"});
  DescriptionPosture posture;
  posture.name = r.text(p, "name");
  posture.is_default = r.flag(p, "default");
  posture.line = p->GetLineNum();
  if (const auto* b = p->FirstChildElement("base")) {
    r.only(b, {"xyz", "quaternion_xyzw"});
    if (b->NextSiblingElement("base")) r.fail(b->NextSiblingElement("base"), "a posture has one base");
    if (b->Attribute("xyz")) posture.base_xyz = r.numbers<3>(b, "xyz");
    if (b->Attribute("quaternion_xyzw")) {
      const Eigen::Vector4d q = r.numbers<4>(b, "quaternion_xyzw");
      if (std::abs(q.norm() - 1.0) > 1e-6)
        r.fail(b, "attribute 'quaternion_xyzw': expected a unit quaternion, its norm is " + std::to_string(q.norm()));
      posture.base_quaternion_xyzw = q;
    }
  }
  std::set<std::string> joints;
  for (const auto* j = p->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    r.only(j, {"name", "q"});
    const std::string name = r.text(j, "name");
    unique(r, j, joints, name);
    posture.joints.push_back({name, r.number(j, "q"), j->GetLineNum()});
  }
  return posture;
}

void readDefaults(const Reader& r, const XMLElement* defaults, RobotDescription& d) {
  r.only(defaults, {}, {"contact_friction", "com_height"});
  if (const auto* f = defaults->FirstChildElement("contact_friction")) {
    r.only(f, {"force", "torsional"});
    if (f->Attribute("force")) d.contact_friction = r.number(f, "force");
    if (f->Attribute("torsional")) d.torsional_friction = r.number(f, "torsional");
    if (d.contact_friction && !(*d.contact_friction > 0.0)) r.fail(f, "attribute 'force' must be > 0");
    if (d.torsional_friction && !(*d.torsional_friction >= 0.0)) r.fail(f, "attribute 'torsional' must be >= 0");
  }
  if (const auto* c = defaults->FirstChildElement("com_height")) {
    r.only(c, {"value"});
    d.com_height = r.number(c, "value");
    if (!(*d.com_height > 0.0)) r.fail(c, "attribute 'value' must be > 0");
  }
}

/// A frame of the model named by an entry at `line`, else the error with the closest frame names.
void requireFrame(const RobotDescription& d, const stride::Model& model, int line, const std::string& element,
                  const std::string& frame, bool must_be_link) {
  const auto named = [&](const stride::Frame& f) { return f.name == frame && (!must_be_link || f.is_body); };
  if (std::any_of(model.frames.begin(), model.frames.end(), named)) return;
  std::vector<std::string> names;  // for the message only
  for (const auto& f : model.frames)
    if (!must_be_link || f.is_body) names.push_back(f.name);
  throw std::invalid_argument(d.where(line, element) + ": the URDF" + (d.urdf.empty() ? "" : " '" + d.urdf + "'") + " has no " +
                              (must_be_link ? "moving link" : "frame") + " '" + frame + "'" + didYouMean(frame, names));
}

}  // namespace

const DescriptionSurface* RobotDescription::surfaceOnFrame(const std::string& frame) const {
  for (const auto& s : surfaces)
    if (s.frame == frame) return &s;
  return nullptr;
}

const DescriptionPosture* RobotDescription::posture(const std::string& posture_name) const {
  for (const auto& p : postures)
    if (p.name == posture_name) return &p;
  return nullptr;
}

const DescriptionPosture* RobotDescription::defaultPosture() const {
  for (const auto& p : postures)
    if (p.is_default) return &p;
  return nullptr;
}

std::string RobotDescription::where(int line, const std::string& element) const {
  return file + ":" + std::to_string(line) + ": <" + element + ">";
}

RobotDescription readRobotDescription(const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::invalid_argument("cannot read robot description '" + file + "': " + doc.ErrorStr());
  const Reader r(file);
  const XMLElement* root = doc.RootElement();
  if (!root || std::strcmp(root->Name(), "robot_description") != 0)
    throw std::invalid_argument(file + ": the root element must be <robot_description>" +
                                (root ? std::string(", not <") + root->Name() + ">" : std::string()));
  r.only(root, {"name", "version"}, {"urdf", "contacts", "frames", "posture", "controller_defaults"});
  if (root->Attribute("version") && r.number(root, "version") != 1.0)
    r.fail(root, std::string("version '") + root->Attribute("version") + "' is not supported (this reader knows version 1)");
  RobotDescription d;
  d.file = file;
  d.name = r.optionalText(root, "name");
  for (const char* single : {"urdf", "contacts", "frames", "controller_defaults"})
    if (const auto* e = root->FirstChildElement(single); e && e->NextSiblingElement(single))
      r.fail(e->NextSiblingElement(single), "is given twice");
  if (const auto* u = root->FirstChildElement("urdf")) {
    r.only(u, {"file"});
    fs::path p = r.text(u, "file");
    if (p.is_relative()) p = fs::path(file).parent_path() / p;
    d.urdf = p.lexically_normal().string();
  }
  if (const auto* contacts = root->FirstChildElement("contacts")) {
    r.only(contacts, {}, {"surface"});
    std::set<std::string> names, frames;
    for (const auto* s = contacts->FirstChildElement("surface"); s; s = s->NextSiblingElement("surface")) {
      d.surfaces.push_back(readSurface(r, s));
      unique(r, s, names, d.surfaces.back().name);
      unique(r, s, frames, "frame " + d.surfaces.back().frame);
    }
  }
  if (const auto* frames = root->FirstChildElement("frames")) readFrames(r, frames, d);
  std::set<std::string> postures;
  const XMLElement* first_default = nullptr;
  for (const auto* p = root->FirstChildElement("posture"); p; p = p->NextSiblingElement("posture")) {
    d.postures.push_back(readPosture(r, p));
    unique(r, p, postures, d.postures.back().name);
    if (d.postures.back().is_default && first_default)
      r.fail(p, "a second posture marked default=\"true\" (the first is at line " +
                    std::to_string(first_default->GetLineNum()) + ")");
    if (d.postures.back().is_default) first_default = p;
  }
  if (const auto* defaults = root->FirstChildElement("controller_defaults")) readDefaults(r, defaults, d);
  return d;
}

void checkAgainst(const RobotDescription& d, const stride::Model& model) {
  for (const auto& s : d.surfaces) {
    requireFrame(d, model, s.line, "surface", s.frame, false);
    if (!s.link.empty()) requireFrame(d, model, s.line, "surface", s.link, true);
  }
  for (const auto& f : d.frames) requireFrame(d, model, f.line, f.kind, f.frame, false);
  for (const auto& p : d.postures)
    for (const auto& joint : p.joints)
      if (!model.hasJoint(joint.name)) {
        std::vector<std::string> names;
        for (const auto& j : model.joints) names.push_back(j.name);
        throw std::invalid_argument(d.where(joint.line, "joint") + ": posture '" + p.name + "' names the joint '" +
                                    joint.name + "', which the URDF does not have" + didYouMean(joint.name, names));
      }
}

Eigen::VectorXd postureConfiguration(const DescriptionPosture& posture, const stride::Model& model) {
  Eigen::VectorXd q = stride::neutralConfiguration(model);
  if (posture.base_xyz) q.head<3>() = *posture.base_xyz;
  if (posture.base_quaternion_xyzw) q.segment<4>(3) = posture.base_quaternion_xyzw->normalized();
  for (const auto& joint : posture.joints) q[stride::Model::idxQ(model.jointIndex(joint.name))] = joint.q;
  return q;
}

}  // namespace stride::core
