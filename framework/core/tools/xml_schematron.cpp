/// \file
/// `stride-check --schematron`: the per-type rules of the hierarchy format.
#include "xml_schematron.hpp"
#include "xml_text.hpp"

#include <sstream>

namespace stride::core {
namespace {

std::string escape(const std::string& text) { return escapeXml(text); }

/// XPath: the element is of type `type` (`robot_model` is also the robot's type when it has none).
std::string isType(const std::string& element, const std::string& type) {
  std::string test = "@type='" + type + "'";
  if (element == "robot" && type == "robot_model") test += " or not(@type)";
  return "not(" + test + ")";
}

std::string assertion(const std::string& test, const std::string& message) {
  return "      <assert test=\"" + escape(test) + "\">" + escape(message) + "</assert>\n";
}

/// The asserts of one type on one element: required parameters present, no other parameter.
std::string typeRules(const std::string& element, const TypeInfo& t, const std::vector<std::string>& reserved) {
  const std::string skip = isType(element, t.name) + " or ";
  std::string rules, allowed_attributes, allowed_params, names;
  for (const auto& r : reserved) allowed_attributes += (allowed_attributes.empty() ? "" : " or ") + ("name()='" + r + "'");
  for (const auto& s : t.schema.specs()) {
    allowed_attributes += " or name()='" + s.name + "'";
    allowed_params += (allowed_params.empty() ? "" : " or ") + ("@name='" + s.name + "'");
    names += (names.empty() ? "" : ", ") + s.name;
    if (s.required())
      rules += assertion(skip + "@" + s.name + " or param[@name='" + s.name + "']",
                         "<" + element + "> of type '" + t.name + "' requires the parameter '" + s.name + "' (" +
                             toString(s.type) + ")");
  }
  const std::string expected = "; expected one of: " + (names.empty() ? std::string("(none)") : names);
  rules += assertion(skip + "not(@*[not(" + allowed_attributes + ")])",
                     "<" + element + "> of type '" + t.name + "' has an attribute that is not one of its parameters" + expected);
  rules += assertion(skip + "not(param[not(" + (allowed_params.empty() ? "false()" : allowed_params) + ")])",
                     "<" + element + "> of type '" + t.name + "' has a <param> that is not one of its parameters" + expected);
  return rules;
}

std::string elementPattern(const std::vector<std::shared_ptr<Library>>& libraries, const std::string& element,
                           TypeKind kind, const std::vector<std::string>& reserved) {
  std::string rules;
  for (const auto& lib : libraries)
    for (const auto& t : lib->registry().types())
      if (t.kind == kind) rules += typeRules(element, t, reserved);
  return "  <pattern id=\"" + element + "\">\n    <rule context=\"" + element + "\">\n" + rules + "    </rule>\n  </pattern>\n";
}

}  // namespace

std::string hierarchySchematron(const std::vector<std::shared_ptr<Library>>& libraries) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- The per-type rules of the Stride hierarchy format (docs/hierarchy-xml.md), written by\n"
      << "     stride-check (option schematron): with its XML Schema (option schema), what xmllint can check\n"
      << "     without the plugins. -->\n"
      << "<schema xmlns=\"http://purl.oclc.org/dsdl/schematron\">\n"
      << elementPattern(libraries, "term", TypeKind::Term, {"name", "type", "library", "weight", "active"})
      << elementPattern(libraries, "component", TypeKind::Component, {"name", "type", "library"})
      << elementPattern(libraries, "robot", TypeKind::Component, {"name", "type", "library"}) << "</schema>\n";
  return out.str();
}

}  // namespace stride::core
