/// \file
/// `stride-check --schema`: the XML Schema of the hierarchy format with the plugin types' parameters.
#include "xml_schema.hpp"
#include "xml_text.hpp"

#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace stride::core {
namespace {

// ---- simple types ---------------------------------------------------------------------------------------

/// One number as the loader reads it (strtod): decimal, exponent, inf/infinity/nan in any letter case.
const std::string kNumber =
    "[+\\-]?(([0-9]+(\\.[0-9]*)?|\\.[0-9]+)([eE][+\\-]?[0-9]+)?|[iI][nN][fF]([iI][nN][iI][tT][yY])?|[nN][aA][nN])";
/// What separates the numbers of a vector: spaces or commas.
const std::string kSeparator = "[\\s,]+";

std::string escape(const std::string& text) { return escapeXml(text); }

std::string named(const std::string& name, const std::string& body) {
  return "  <xs:simpleType name=\"" + name + "\">\n    " + body + "\n  </xs:simpleType>\n";
}

std::string restriction(const std::string& base, const std::string& facets) {
  return "<xs:restriction base=\"" + base + "\">" + facets + "</xs:restriction>";
}

std::string pattern(const std::string& regex) { return "<xs:pattern value=\"" + escape(regex) + "\"/>"; }

/// A real number: xs:double, or the spellings of infinity and nan that xs:double does not have.
SimpleType realType() {
  return {"real", named("real", "<xs:union memberTypes=\"xs:double\"><xs:simpleType>" +
                                    restriction("xs:token", pattern("[+\\-]?([iI][nN][fF]([iI][nN][iI][tT][yY])?|[nN][aA][nN])")) +
                                    "</xs:simpleType></xs:union>")};
}

/// A vector of `size` reals (-1: any size): a list (separated by spaces) or a text separated by commas.
SimpleType vectorType(const std::string& name, int size) {
  const std::string length = size < 0 ? "" : "<xs:length value=\"" + std::to_string(size) + "\"/>";
  std::string numbers = "[\\s,]*";
  if (size < 0) numbers += "(" + kNumber + "(" + kSeparator + kNumber + ")*)?[\\s,]*";
  else if (size > 0)
    numbers += kNumber + (size > 1 ? "(" + kSeparator + kNumber + "){" + std::to_string(size - 1) + "}" : "") + "[\\s,]*";
  return {name, named(name, "<xs:union><xs:simpleType>" + restriction("real_list", length) + "</xs:simpleType><xs:simpleType>" +
                                restriction("xs:string", pattern(numbers)) + "</xs:simpleType></xs:union>")};
}

/// The simple types every schema has, whatever the plugins.
std::vector<SimpleType> baseTypes() {
  return {realType(),
          {"real_list", named("real_list", "<xs:list itemType=\"real\"/>")},
          {"positive_real", named("positive_real", restriction("xs:double", "<xs:minExclusive value=\"0\"/>"))},
          {"name", named("name", restriction("xs:token", "<xs:minLength value=\"1\"/>"))}};
}

// ---- the parameters of the plugin types -------------------------------------------------------------------

/// One parameter of one type, as an attribute of the element of its kind.
struct ParameterUse {
  std::string type_name;  ///< the plugin type that declares it
  const ParameterSpec* spec;
  std::string simple_type;
};

/// The types of one kind (term, component) and their parameters by name.
struct KindSchema {
  std::vector<const TypeInfo*> types;
  std::vector<std::string> libraries;  ///< of each type
  std::map<std::string, std::vector<ParameterUse>> parameters;
};

KindSchema collect(const std::vector<std::shared_ptr<Library>>& libraries, TypeKind kind,
                   std::map<std::string, std::string>& simple_types) {
  KindSchema k;
  for (const auto& lib : libraries)
    for (const auto& t : lib->registry().types()) {
      if (t.kind != kind) continue;
      k.types.push_back(&t);
      k.libraries.push_back(lib->name());
      for (const auto& spec : t.schema.specs()) {
        SimpleType st = simpleType(spec);
        simple_types.emplace(st.name, st.definition);
        k.parameters[spec.name].push_back({t.name, &spec, st.name});
      }
    }
  return k;
}

std::string describeUse(const ParameterUse& u) {
  std::string d = u.type_name + ": " + toString(u.spec->type);
  if (!u.spec->unit.empty()) d += " (" + u.spec->unit + ")";
  d += u.spec->required() ? ", required" : ", default " + formatParamValue(*u.spec->default_value);
  if (!u.spec->doc.empty()) d += ", " + u.spec->doc;
  return d;
}

std::string documentation(const std::string& text) {
  return "<xs:annotation><xs:documentation>" + escape(text) + "</xs:documentation></xs:annotation>";
}

/// The simple type of an attribute that several types may declare: theirs, or the union of theirs.
std::string attributeType(const std::string& prefix, const std::string& name, const std::vector<ParameterUse>& uses,
                          std::map<std::string, std::string>& simple_types) {
  std::set<std::string> members;
  for (const auto& u : uses) members.insert(u.simple_type);
  if (members.size() == 1) return *members.begin();
  std::string list;
  for (const auto& m : members) list += (list.empty() ? "" : " ") + m;
  const std::string union_name = prefix + "." + name;
  simple_types.emplace(union_name, named(union_name, "<xs:union memberTypes=\"" + list + "\"/>"));
  return union_name;
}

/// The parameters of `kinds` as optional attributes (those whose name the element reserves are left out:
/// they are given as `<param>` only).
std::string parameterAttributes(const std::string& prefix, const std::vector<const KindSchema*>& kinds,
                                const std::set<std::string>& reserved, std::map<std::string, std::string>& simple_types) {
  std::map<std::string, std::vector<ParameterUse>> all;
  for (const KindSchema* k : kinds)
    for (const auto& [name, uses] : k->parameters) all[name].insert(all[name].end(), uses.begin(), uses.end());
  std::string out;
  for (const auto& [name, uses] : all) {
    if (reserved.count(name)) continue;
    std::string doc;
    for (const auto& u : uses) doc += (doc.empty() ? "" : "; ") + describeUse(u);
    out += "    <xs:attribute name=\"" + name + "\" type=\"" + attributeType(prefix, name, uses, simple_types) + "\">" +
           documentation(doc) + "</xs:attribute>\n";
  }
  return out;
}

/// An enumeration of `values` with their docs (a non-empty token when there is none).
std::string enumeration(const std::string& name, const std::vector<std::pair<std::string, std::string>>& values) {
  if (values.empty()) return named(name, restriction("xs:token", "<xs:minLength value=\"1\"/>"));
  std::string facets;
  for (const auto& [value, doc] : values)
    facets += "\n      <xs:enumeration value=\"" + escape(value) + "\">" + documentation(doc) + "</xs:enumeration>";
  return named(name, restriction("xs:token", facets + "\n    "));
}

std::string typeEnumeration(const std::string& name, const KindSchema& k) {
  std::vector<std::pair<std::string, std::string>> values;
  for (std::size_t i = 0; i < k.types.size(); ++i)
    values.emplace_back(k.types[i]->name, k.types[i]->doc + " (library " + k.libraries[i] + ")");
  return enumeration(name, values);
}

std::string parameterNameEnumeration(const std::string& name, const std::vector<const KindSchema*>& kinds) {
  std::map<std::string, std::string> names;
  for (const KindSchema* k : kinds)
    for (const auto& [param, uses] : k->parameters)
      for (const auto& u : uses) names[param] += (names[param].empty() ? "" : "; ") + describeUse(u);
  return enumeration(name, {names.begin(), names.end()});
}

/// `<param name="..." value="...">text</param>` with the names of `names_type`.
std::string paramElementType(const std::string& name, const std::string& names_type) {
  return "  <xs:complexType name=\"" + name +
         "\">\n    <xs:simpleContent>\n      <xs:extension base=\"xs:string\">\n"
         "        <xs:attribute name=\"name\" type=\"" + names_type + "\" use=\"required\"/>\n"
         "        <xs:attribute name=\"value\" type=\"xs:string\"/>\n"
         "      </xs:extension>\n    </xs:simpleContent>\n  </xs:complexType>\n";
}

std::string paramChildren(const std::string& param_type) {
  return "    <xs:sequence><xs:element name=\"param\" type=\"" + param_type +
         "\" minOccurs=\"0\" maxOccurs=\"unbounded\"/></xs:sequence>\n";
}

// ---- the elements of the format --------------------------------------------------------------------------

std::string complexType(const std::string& name, const std::string& body) {
  return "  <xs:complexType name=\"" + name + "\">\n" + body + "  </xs:complexType>\n";
}

std::string attribute(const std::string& name, const std::string& type, bool required = false) {
  return "    <xs:attribute name=\"" + name + "\" type=\"" + type + "\"" + (required ? " use=\"required\"" : "") + "/>\n";
}

std::string children(const std::string& element, const std::string& type, const char* min) {
  return "    <xs:sequence><xs:element name=\"" + element + "\" type=\"" + type + "\" minOccurs=\"" + min +
         "\" maxOccurs=\"unbounded\"/></xs:sequence>\n";
}

std::string rootElement() {
  std::string choice;
  for (const char* e : {"include", "plugins", "robot", "components", "solver", "failure", "latency", "hierarchy",
                        "override", "level", "extend"}) {
    std::string type = e;
    type[0] = static_cast<char>(type[0] - 'a' + 'A');
    if (type == "Level") type = "AddedLevel";
    choice += "      <xs:element name=\"" + std::string(e) + "\" type=\"" + type + "\"/>\n";
  }
  return "  <xs:element name=\"stride\" type=\"Stride\"/>\n" +
         complexType("Stride", "    <xs:choice minOccurs=\"0\" maxOccurs=\"unbounded\">\n" + choice + "    </xs:choice>\n" +
                                   "    <xs:attribute name=\"version\" type=\"xs:token\" fixed=\"1\"/>\n");
}

/// The elements whose attributes do not depend on the plugins.
std::string fixedElements() {
  std::string s;
  s += complexType("Include", attribute("file", "xs:string", true));
  s += complexType("Plugins", children("library", "Library", "0") + attribute("path", "xs:string"));
  s += complexType("Library", attribute("name", "name") + attribute("file", "name"));
  s += complexType("Components", children("component", "Component", "0"));
  s += complexType("Solver", attribute("max_iterations", "xs:positiveInteger") + attribute("time_budget", "real") +
                                 "    <xs:attribute name=\"budget_clock\"><xs:simpleType>" +
                                 restriction("xs:token", "<xs:enumeration value=\"wall\"/><xs:enumeration value=\"thread\"/>") +
                                 "</xs:simpleType></xs:attribute>\n" +
                                 "    <xs:attribute name=\"warm_start\"><xs:simpleType>" +
                                 restriction("xs:token", "<xs:enumeration value=\"path\"/><xs:enumeration value=\"plain\"/>") +
                                 "</xs:simpleType></xs:attribute>\n" + attribute("regularization", "real_list") +
                                 attribute("rank_tolerance", "positive_real"));
  s += complexType("Failure", "    <xs:attribute name=\"policy\"><xs:simpleType>" +
                                  restriction("xs:token", "<xs:enumeration value=\"last\"/><xs:enumeration value=\"safe\"/>") +
                                  "</xs:simpleType></xs:attribute>\n" + attribute("critical_levels", "xs:nonNegativeInteger") +
                                  attribute("tolerance", "real") + attribute("cycle_budget", "real"));
  s += complexType("Latency", "    <xs:attribute name=\"periods\"><xs:simpleType>" +
                                  restriction("xs:int", "<xs:minInclusive value=\"0\"/><xs:maxInclusive value=\"8\"/>") +
                                  "</xs:simpleType></xs:attribute>\n");
  s += complexType("Hierarchy", children("level", "Level", "1"));
  s += complexType("Level", children("term", "Term", "1") + attribute("name", "name", true) + attribute("weight", "positive_real"));
  s += complexType("AddedLevel", "    <xs:complexContent><xs:extension base=\"Level\">\n  " + attribute("before", "name") +
                                     "  " + attribute("after", "name") + "    </xs:extension></xs:complexContent>\n");
  s += complexType("Extend", children("term", "Term", "1") + attribute("level", "name", true));
  return s;
}

/// The elements that take plugin parameters: term, component, robot, override, and their `<param>`.
std::string pluginElements(const KindSchema& terms, const KindSchema& components,
                           std::map<std::string, std::string>& simple_types) {
  std::string s;
  s += typeEnumeration("term-types", terms) + typeEnumeration("component-types", components);
  s += parameterNameEnumeration("term-parameters", {&terms}) + parameterNameEnumeration("component-parameters", {&components}) +
       parameterNameEnumeration("any-parameters", {&terms, &components});
  s += paramElementType("TermParam", "term-parameters") + paramElementType("ComponentParam", "component-parameters") +
       paramElementType("AnyParam", "any-parameters");
  s += complexType("Term", paramChildren("TermParam") + attribute("type", "term-types", true) + attribute("name", "name") +
                               attribute("library", "name") + attribute("weight", "positive_real") +
                               attribute("active", "xs:boolean") +
                               parameterAttributes("term", {&terms}, {"name", "type", "library", "weight", "active"}, simple_types));
  const std::string component_params =
      parameterAttributes("component", {&components}, {"name", "type", "library"}, simple_types);
  s += complexType("Component", paramChildren("ComponentParam") + attribute("type", "component-types", true) +
                                    attribute("name", "name", true) + attribute("library", "name") + component_params);
  s += complexType("Robot", paramChildren("ComponentParam") + attribute("type", "component-types") + attribute("name", "name") +
                                attribute("library", "name") + component_params);
  s += complexType("Override", paramChildren("AnyParam") + attribute("name", "name") + attribute("level", "name") +
                                   attribute("weight", "positive_real") + attribute("active", "xs:boolean") +
                                   parameterAttributes("override", {&terms, &components}, {"name", "level", "weight", "active"},
                                                       simple_types));
  return s;
}

}  // namespace

namespace {

/// Text of a bound in a type name: 0, 1.5 → 1p5, -2 → m2.
std::string boundName(double v) {
  std::string t = formatParamValue(v), out;
  for (char c : t) out += c == '.' ? 'p' : c == '-' ? 'm' : c == '+' ? '_' : c;
  return out;
}

/// min/maxInclusive facets of a declared range ("" when unbounded), and the name suffix that tells it.
std::pair<std::string, std::string> rangeFacets(const ParameterSpec& spec) {
  std::string facets, suffix;
  if (spec.min > -std::numeric_limits<double>::infinity()) {
    facets += "<xs:minInclusive value=\"" + formatParamValue(spec.min) + "\"/>";
    suffix += "_min" + boundName(spec.min);
  }
  if (spec.max < std::numeric_limits<double>::infinity()) {
    facets += "<xs:maxInclusive value=\"" + formatParamValue(spec.max) + "\"/>";
    suffix += "_max" + boundName(spec.max);
  }
  return {facets, suffix};
}

/// A real in a declared range; ±∞ only with infinite() (then either infinity is let through: a facet
/// cannot apply to a spelling).
SimpleType rangedReal(const ParameterSpec& spec) {
  const auto [facets, suffix] = rangeFacets(spec);
  if (facets.empty() && spec.infinite) return realType();
  const std::string finite = restriction("xs:double", facets + pattern("[^iInN]*"));
  if (!spec.infinite) return {"real_finite" + suffix, named("real_finite" + suffix, finite)};
  return {"real" + suffix,
          named("real" + suffix, "<xs:union><xs:simpleType>" + finite + "</xs:simpleType><xs:simpleType>" +
                                     restriction("xs:token", pattern("[+\\-]?[iI][nN][fF]([iI][nN][iI][tT][yY])?")) +
                                     "</xs:simpleType></xs:union>")};
}

SimpleType choiceType(const ParameterSpec& spec) {
  std::string name = "choice", facets;
  for (const auto& c : spec.choices) {
    name += "_" + c;
    facets += "<xs:enumeration value=\"" + escape(c) + "\"/>";
  }
  return {name, named(name, restriction("xs:token", facets))};
}

}  // namespace

SimpleType simpleType(const ParameterSpec& spec) {
  switch (spec.type) {
    case ParamType::Real: return rangedReal(spec);
    case ParamType::Integer: {
      const auto [facets, suffix] = rangeFacets(spec);
      return {"int" + suffix, named("int" + suffix, restriction("xs:int", facets))};
    }
    case ParamType::Path: return {"path", named("path", restriction("xs:string", ""))};
    case ParamType::Choice: return choiceType(spec);
    case ParamType::Boolean: return {"bool", named("bool", restriction("xs:boolean", ""))};
    case ParamType::String: return {"string", named("string", restriction("xs:string", ""))};
    case ParamType::Frame: return {"frame", named("frame", restriction("name", ""))};
    case ParamType::Component:
      if (spec.optional) return {"optional_component", named("optional_component", restriction("xs:token", ""))};
      return {"component", named("component", restriction("name", ""))};
    case ParamType::Vector:
      return spec.size < 0 ? vectorType("vector", -1) : vectorType("vector_" + std::to_string(spec.size), spec.size);
    case ParamType::Vec3: return vectorType("vec3", 3);
  }
  return {"string", named("string", restriction("xs:string", ""))};
}

std::string hierarchySchema(const std::vector<std::shared_ptr<Library>>& libraries) {
  std::map<std::string, std::string> simple_types;
  for (const auto& t : baseTypes()) simple_types.emplace(t.name, t.definition);
  const KindSchema terms = collect(libraries, TypeKind::Term, simple_types);
  const KindSchema components = collect(libraries, TypeKind::Component, simple_types);
  const std::string plugin_elements = pluginElements(terms, components, simple_types);
  std::string libs;
  for (const auto& lib : libraries) libs += (libs.empty() ? "" : ", ") + lib->name();
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- The Stride hierarchy format (docs/hierarchy-xml.md), written by stride-check (option schema) with the types of\n"
      << "     the libraries " << escape(libs) << ".\n"
      << "     XSD 1.0 cannot make the attributes of an element depend on its type=\"...\": a <term> takes the\n"
      << "     parameters of every term type. The rules of each type are in stride-check's Schematron; the\n"
      << "     loader (stride-check FILE.xml) also checks frames, components and the values a plugin refuses. -->\n"
      << "<xs:schema xmlns:xs=\"http://www.w3.org/2001/XMLSchema\">\n"
      << rootElement() << fixedElements() << plugin_elements;
  for (const auto& [name, definition] : simple_types) out << definition;
  out << "</xs:schema>\n";
  return out.str();
}

}  // namespace stride::core
