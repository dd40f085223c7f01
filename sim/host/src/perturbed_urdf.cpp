// A URDF whose inertials are off by a seeded random amount: the simulated robot is not the controller's model.
#include <stride/sim/engine.hpp>

#include <tinyxml2.h>

#include <random>
#include <sstream>
#include <stdexcept>

namespace stride::sim {
namespace {

void scaleAttribute(tinyxml2::XMLElement* e, const char* name, double factor) {
  if (e && e->Attribute(name)) e->SetAttribute(name, e->DoubleAttribute(name) * factor);
}

/// Adds `offset` to the xyz of the inertial's <origin> (creating it when absent).
void shiftOrigin(tinyxml2::XMLElement* inertial, const Eigen::Vector3d& offset) {
  tinyxml2::XMLElement* origin = inertial->FirstChildElement("origin");
  if (!origin) origin = inertial->InsertNewChildElement("origin");
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  if (const char* text = origin->Attribute("xyz")) {
    std::istringstream in(text);
    in >> xyz.x() >> xyz.y() >> xyz.z();
  }
  xyz += offset;
  std::ostringstream out;
  out.precision(17);
  out << xyz.x() << ' ' << xyz.y() << ' ' << xyz.z();
  origin->SetAttribute("xyz", out.str().c_str());
}

}  // namespace

std::string perturbedUrdf(const std::string& urdf_file, const Perturbation& p) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(urdf_file.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error(urdf_file + ": cannot perturb the robot: " + doc.ErrorStr());
  tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw std::runtime_error(urdf_file + ": cannot perturb the robot: no <robot> element");
  std::mt19937 rng(p.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  // Links in document order, three draws per CoM and one per mass, whatever is perturbed: a seed gives the
  // same robot whichever perturbations are switched on.
  for (auto* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    tinyxml2::XMLElement* inertial = link->FirstChildElement("inertial");
    const double u = unit(rng);
    const Eigen::Vector3d d(unit(rng), unit(rng), unit(rng));
    if (!inertial) continue;
    if (p.mass != 0) {
      const double factor = 1.0 + p.mass * u;
      scaleAttribute(inertial->FirstChildElement("mass"), "value", factor);
      if (auto* inertia = inertial->FirstChildElement("inertia"))
        for (const char* name : {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"}) scaleAttribute(inertia, name, factor);
    }
    if (p.com != 0) shiftOrigin(inertial, p.com * d);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace stride::sim
