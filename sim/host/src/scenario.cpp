// Scenario file reader: every element and attribute is known, every value checked, every error located.
#include <stride/sim/scenario.hpp>

#include "obstacles.hpp"

#include <stride/core/number_text.hpp>

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

namespace stride::sim {

const char* toString(EngineKind kind) { return kind == EngineKind::Ode ? "ode" : "ideal"; }

EngineKind engineKindFromString(const std::string& text) {
  if (text == "ode") return EngineKind::Ode;
  if (text == "ideal") return EngineKind::Ideal;
  throw std::invalid_argument("unknown engine '" + text + "'; expected ode or ideal");
}

namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const XMLElement* e, const std::string& what) const {
    std::ostringstream s;
    s << file_ << ":" << (e ? e->GetLineNum() : 0) << ": <" << (e ? e->Name() : "?") << ">: " << what;
    throw ScenarioError(s.str());
  }

  /// The `object.signal` names listed in attribute `name` (separated by spaces; none when it is absent).
  std::vector<std::string> signalNames(const XMLElement* e, const char* name) const {
    std::vector<std::string> names;
    const char* text = e->Attribute(name);
    std::istringstream in(text ? text : "");
    for (std::string w; in >> w;) {
      if (w.find('.') == std::string::npos)
        fail(e, std::string("attribute '") + name + "': expected object.signal names separated by spaces, got '" + w +
                    "'");
      names.push_back(w);
    }
    return names;
  }

  /// Every attribute of `e` must be in `allowed`.
  void checkAttributes(const XMLElement* e, std::initializer_list<const char*> allowed) const {
    for (const auto* a = e->FirstAttribute(); a; a = a->Next()) {
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* n) { return std::string(n) == a->Name(); })) {
        std::string list;
        for (const char* n : allowed) list += std::string(list.empty() ? "" : ", ") + n;
        fail(e, std::string("unknown attribute '") + a->Name() + "'; expected one of: " + list);
      }
    }
  }

  std::string text(const XMLElement* e, const char* name, bool required, const std::string& fallback = "") const {
    const char* v = e->Attribute(name);
    if (!v) {
      if (required) fail(e, std::string("missing attribute '") + name + "'");
      return fallback;
    }
    return v;
  }

  double real(const XMLElement* e, const char* name, bool required, double fallback) const {
    const char* v = e->Attribute(name);
    if (!v) {
      if (required) fail(e, std::string("missing attribute '") + name + "' (a number)");
      return fallback;
    }
    char* end = nullptr;
    const double x = std::strtod(v, &end);
    if (end == v || *end != '\0' || !std::isfinite(x))
      fail(e, std::string("attribute '") + name + "': expected a finite number, got '" + v + "'");
    return x;
  }

  double positive(const XMLElement* e, const char* name, bool required, double fallback) const {
    const double x = real(e, name, required, fallback);
    if (!(x > 0)) fail(e, std::string("attribute '") + name + "': expected a value > 0, got " + std::to_string(x));
    return x;
  }

  double nonNegative(const XMLElement* e, const char* name, bool required, double fallback) const {
    const double x = real(e, name, required, fallback);
    if (x < 0) fail(e, std::string("attribute '") + name + "': expected a value >= 0, got " + std::to_string(x));
    return x;
  }

  /// Three whitespace-separated words, each of them wholly a finite number ("1.2.3" is not two numbers).
  Eigen::Vector3d vec3(const XMLElement* e, const char* name) const {
    const std::string v = text(e, name, true);
    std::istringstream in(v);
    std::vector<double> x;
    bool all_numbers = true;
    for (std::string word; in >> word;) {
      const auto number = core::finiteNumber(word);
      all_numbers = all_numbers && number;
      if (number) x.push_back(*number);
    }
    if (!all_numbers || x.size() != 3)
      fail(e, std::string("attribute '") + name + "': expected three numbers, got '" + v + "'");
    return Eigen::Vector3d(x[0], x[1], x[2]);
  }

  bool boolean(const XMLElement* e, const char* name, bool fallback) const {
    const char* v = e->Attribute(name);
    if (!v) return fallback;
    const std::string s(v);
    if (s == "true" || s == "1") return true;
    if (s == "false" || s == "0") return false;
    fail(e, std::string("attribute '") + name + "': expected true or false, got '" + s + "'");
  }

  std::string path(const XMLElement* e, const char* name, bool required) const {
    const std::string v = text(e, name, required);
    if (v.empty()) return v;
    const fs::path p(v);
    return (p.is_absolute() ? p : fs::path(file_).parent_path() / p).lexically_normal().string();
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

/// The `<include file copy>` children of `e` (a `<controller>` or a `<reload>`); any other child is an error.
std::vector<IncludeCopy> includeCopies(const Reader& r, const XMLElement* e) {
  std::vector<IncludeCopy> out;
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string(c->Name()) != "include") r.fail(c, "unknown element; expected <include file=\"...\" copy=\"...\">");
    r.checkAttributes(c, {"file", "copy"});
    out.push_back({r.path(c, "file", true), r.path(c, "copy", true)});
  }
  return out;
}

}  // namespace

Scenario loadScenario(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (!fs::exists(path)) throw ScenarioError(path + ":0: cannot read the scenario file (it does not exist)");
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    std::ostringstream s;
    s << path << ":" << doc.ErrorLineNum() << ": syntax error: " << doc.ErrorStr();
    throw ScenarioError(s.str());
  }
  Reader r(path);
  const XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "scenario") r.fail(root, "the root element must be <scenario>");
  r.checkAttributes(root, {"name", "version"});
  if (const char* v = root->Attribute("version"); v && std::string(v) != "1")
    r.fail(root, std::string("unsupported version '") + v + "'; only version=\"1\" exists");

  Scenario sc;
  sc.file = fs::absolute(path).lexically_normal().string();
  sc.name = r.text(root, "name", false, fs::path(path).stem().string());
  bool have_controller = false, have_simulation = false;
  std::set<std::string> seen;
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag != "controller" && tag != "simulation" && tag != "initial" && tag != "timeline" && tag != "pushes" &&
        tag != "outputs" && tag != "obstacles")
      r.fail(e, "unknown element; expected one of: controller, simulation, initial, timeline, pushes, obstacles, outputs");
    if (!seen.insert(tag).second) r.fail(e, "given twice");
    if (tag == "controller") {
      have_controller = true;
      r.checkAttributes(e, {"hierarchy", "as", "robot", "acceleration", "torque_output"});
      sc.hierarchy = r.path(e, "hierarchy", true);
      sc.hierarchy_as = r.path(e, "as", false);
      sc.hierarchy_includes = includeCopies(r, e);
      sc.robot = r.text(e, "robot", false, sc.robot);
      sc.acceleration = r.text(e, "acceleration", false, sc.acceleration);
      sc.torque_output = r.text(e, "torque_output", false, sc.torque_output);
    } else if (tag == "simulation") {
      have_simulation = true;
      r.checkAttributes(e, {"engine", "duration", "period", "step"});
      try {
        sc.engine = engineKindFromString(r.text(e, "engine", false, "ode"));
      } catch (const std::invalid_argument& ex) {
        r.fail(e, std::string("attribute 'engine': ") + ex.what());
      }
      sc.duration = r.positive(e, "duration", true, 0);
      sc.control_period = r.positive(e, "period", false, sc.control_period);
      sc.sim_step = r.positive(e, "step", false, sc.sim_step);
      const double ratio = sc.control_period / sc.sim_step;
      if (std::abs(ratio - std::round(ratio)) > 1e-9 || ratio < 1)
        r.fail(e, "attribute 'period': expected a whole multiple of the step " + std::to_string(sc.sim_step));
    } else if (tag == "initial") {
      r.checkAttributes(e, {"posture"});
      sc.posture = r.text(e, "posture", false);
    } else if (tag == "timeline") {
      r.checkAttributes(e, {});
      for (const XMLElement* s = e->FirstChildElement(); s; s = s->NextSiblingElement()) {
        if (std::string(s->Name()) == "reload") {
          r.checkAttributes(s, {"time", "hierarchy", "as", "ramp"});
          ReloadEntry reload;
          reload.time = r.nonNegative(s, "time", true, 0);
          reload.hierarchy = r.path(s, "hierarchy", true);
          reload.as = r.path(s, "as", false);
          if (reload.as.empty()) reload.as = reload.hierarchy;
          reload.ramp = r.nonNegative(s, "ramp", false, reload.ramp);
          reload.includes = includeCopies(r, s);
          reload.line = s->GetLineNum();
          sc.reloads.push_back(reload);
          continue;
        }
        if (std::string(s->Name()) != "set") r.fail(s, "unknown element; expected <set> or <reload>");
        r.checkAttributes(s, {"time", "object", "parameter", "value"});
        TimelineEntry t;
        t.time = r.nonNegative(s, "time", true, 0);
        t.object = r.text(s, "object", true);
        t.parameter = r.text(s, "parameter", true);
        t.value = r.text(s, "value", true);
        t.line = s->GetLineNum();
        sc.timeline.push_back(t);
      }
    } else if (tag == "pushes") {
      r.checkAttributes(e, {});
      for (const XMLElement* s = e->FirstChildElement(); s; s = s->NextSiblingElement()) {
        if (std::string(s->Name()) != "push") r.fail(s, "unknown element; expected <push>");
        r.checkAttributes(s, {"time", "body", "impulse", "duration"});
        Push p;
        p.time = r.nonNegative(s, "time", true, 0);
        p.body = r.text(s, "body", true);
        p.impulse = r.vec3(s, "impulse");
        p.duration = r.positive(s, "duration", false, p.duration);
        sc.pushes.push_back(p);
      }
    } else if (tag == "obstacles") {
      r.checkAttributes(e, {"target"});
      sc.obstacles_target = r.text(e, "target", false, sc.obstacles_target);
      if (!sc.obstacles_target.empty() && sc.obstacles_target.find('.') == std::string::npos)
        r.fail(e, "attribute 'target': expected object.parameter (e.g. collision.obstacles) or empty, got '" +
                      sc.obstacles_target + "'");
      for (const XMLElement* s = e->FirstChildElement(); s; s = s->NextSiblingElement()) {
        const std::string kind = s->Name();
        SimGeometry g;
        if (kind == "sphere") {
          r.checkAttributes(s, {"center", "radius"});
          g.kind = SimGeometry::Kind::Sphere;
          g.pose.translation() = r.vec3(s, "center");
          g.size.x() = r.positive(s, "radius", true, 0);
        } else if (kind == "capsule") {
          r.checkAttributes(s, {"a", "b", "radius"});
          const Eigen::Vector3d a = r.vec3(s, "a"), b = r.vec3(s, "b");
          g = capsuleGeometry(a, b, r.positive(s, "radius", true, 0));
        } else if (kind == "box") {
          r.checkAttributes(s, {"center", "size", "rpy"});
          g.kind = SimGeometry::Kind::Box;
          g.pose.translation() = r.vec3(s, "center");
          g.size = r.vec3(s, "size");
          if (!(g.size.minCoeff() > 0)) r.fail(s, "attribute 'size': expected three lengths > 0");
          const Eigen::Vector3d rpy = s->Attribute("rpy") ? r.vec3(s, "rpy") : Eigen::Vector3d::Zero();
          g.pose.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX())).toRotationMatrix();
        } else {
          r.fail(s, "unknown element; expected <sphere center radius>, <capsule a b radius> or <box center size rpy>");
        }
        // Finite coordinates can still be too far apart for a finite length (a capsule from 0 to 1e308).
        if (!g.size.allFinite() || !g.pose.matrix().allFinite())
          r.fail(s, "the shape's size or pose is not finite (its coordinates are too large)");
        sc.obstacles.push_back(g);
      }
      if (!sc.obstacles_target.empty() && !sc.obstacles.empty()) {
        const auto dot = sc.obstacles_target.find('.');
        sc.timeline.push_back({0.0, sc.obstacles_target.substr(0, dot), sc.obstacles_target.substr(dot + 1),
                               obstaclesText(sc.obstacles), e->GetLineNum()});
      }
    } else if (tag == "outputs") {
      r.checkAttributes(e, {"hand", "target", "feet", "torso", "settle_time", "drift_window", "recovery_window",
                              "recovery_speed_margin", "recovery_capture_margin", "planned_cop", "footsteps",
                              "footstep_plan", "plan_feet", "plots", "signals", "missing_contacts"});
      auto& o = sc.outputs;
      o.hand_frame = r.text(e, "hand", false, o.hand_frame);
      o.target = r.text(e, "target", false);
      if (!o.target.empty() && o.target.find('.') == std::string::npos)
        r.fail(e, "attribute 'target': expected object.parameter (e.g. hand.target), got '" + o.target + "'");
      if (const char* f = e->Attribute("feet")) {
        o.feet.clear();
        std::istringstream in(f);
        for (std::string w; in >> w;) o.feet.push_back(w);
        if (o.feet.empty()) r.fail(e, "attribute 'feet': expected frame names separated by spaces");
      }
      o.torso_frame = r.text(e, "torso", false, o.torso_frame);
      o.settle_time = r.nonNegative(e, "settle_time", false, o.settle_time);
      o.drift_window = r.positive(e, "drift_window", false, o.drift_window);
      o.recovery_window = r.positive(e, "recovery_window", false, o.recovery_window);
      o.recovery_speed_margin = r.nonNegative(e, "recovery_speed_margin", false, o.recovery_speed_margin);
      o.recovery_capture_margin = r.nonNegative(e, "recovery_capture_margin", false, o.recovery_capture_margin);
      o.planned_cop = r.text(e, "planned_cop", false);
      o.footsteps = r.text(e, "footsteps", false);
      o.footstep_plan = r.text(e, "footstep_plan", false);
      if (const char* f = e->Attribute("plan_feet")) {
        o.plan_feet.clear();
        std::istringstream in(f);
        for (std::string w; in >> w;) o.plan_feet.push_back(w);
        if (o.plan_feet.empty()) r.fail(e, "attribute 'plan_feet': expected frame names separated by spaces");
      }
      for (const auto& f : o.plan_feet)
        if (!o.footstep_plan.empty() && std::find(o.feet.begin(), o.feet.end(), f) == o.feet.end())
          r.fail(e, "attribute 'plan_feet': frame '" + f + "' is not one of 'feet'");
      o.plots = r.boolean(e, "plots", o.plots);
      for (auto& name : r.signalNames(e, "signals")) o.signals.push_back(std::move(name));
      for (auto& name : r.signalNames(e, "missing_contacts")) o.missing_contacts.push_back(std::move(name));
    }
  }
  if (!have_controller) r.fail(root, "missing element <controller hierarchy=\"...\"/>");
  if (!have_simulation) r.fail(root, "missing element <simulation duration=\"...\"/>");
  auto byTime = [](const auto& a, const auto& b) { return a.time < b.time; };
  std::stable_sort(sc.timeline.begin(), sc.timeline.end(), byTime);
  std::stable_sort(sc.pushes.begin(), sc.pushes.end(), byTime);
  std::stable_sort(sc.reloads.begin(), sc.reloads.end(), byTime);
  return sc;
}

}  // namespace stride::sim
