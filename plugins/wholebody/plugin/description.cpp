#include "description.hpp"

#include <stdexcept>

#include <tinyxml2.h>

namespace stride::wholebody::plugin {
namespace {

std::string at(const std::string& file, const tinyxml2::XMLElement* e) {
  return file + ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() + ">";
}

double number(const std::string& file, const tinyxml2::XMLElement* e, const char* attribute) {
  double value = 0.0;
  if (e->QueryDoubleAttribute(attribute, &value) != tinyxml2::XML_SUCCESS)
    throw std::invalid_argument(at(file, e) + ": attribute '" + attribute + "' must be a number");
  return value;
}

}  // namespace

RobotDescription readRobotDescription(const std::string& file) {
  RobotDescription d;
  if (file.empty()) return d;
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::invalid_argument("cannot read robot description '" + file + "': " + doc.ErrorStr());
  const auto* root = doc.FirstChildElement("robot_description");
  if (!root) throw std::invalid_argument("'" + file + "' has no <robot_description> root element");
  if (const auto* contacts = root->FirstChildElement("contacts")) {
    for (const auto* s = contacts->FirstChildElement("surface"); s; s = s->NextSiblingElement("surface")) {
      stride::plugins::ContactSurface surface;
      const char* name = s->Attribute("name");
      const char* frame = s->Attribute("frame");
      if (!name || !frame) throw std::invalid_argument(at(file, s) + ": needs 'name' and 'frame' attributes");
      surface.name = name;
      surface.frame = frame;
      const auto* r = s->FirstChildElement("rectangle");
      if (!r) throw std::invalid_argument(at(file, s) + ": surface '" + surface.name + "' has no <rectangle>");
      surface.x_min = number(file, r, "x_min");
      surface.x_max = number(file, r, "x_max");
      surface.y_min = number(file, r, "y_min");
      surface.y_max = number(file, r, "y_max");
      if (!(surface.x_min < surface.x_max) || !(surface.y_min < surface.y_max))
        throw std::invalid_argument(at(file, r) + ": needs x_min < x_max and y_min < y_max");
      d.surfaces.push_back(surface);
    }
  }
  for (const auto* p = root->FirstChildElement("posture"); p; p = p->NextSiblingElement("posture"))
    if (p->BoolAttribute("default", false) && p->Attribute("name")) d.default_posture = p->Attribute("name");
  if (const auto* defaults = root->FirstChildElement("controller_defaults")) {
    if (const auto* f = defaults->FirstChildElement("contact_friction")) {
      if (f->Attribute("force")) d.friction = number(file, f, "force");
      if (f->Attribute("torsional")) d.torsional = number(file, f, "torsional");
    }
    if (const auto* c = defaults->FirstChildElement("com_height")) d.com_height = number(file, c, "value");
  }
  return d;
}

}  // namespace stride::wholebody::plugin
