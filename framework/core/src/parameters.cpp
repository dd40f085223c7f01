#include <stride/core/parameters.hpp>

#include <cxxabi.h>

#include <cctype>
#include <charconv>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace stride::core {

const char* toString(ParamType type) {
  switch (type) {
    case ParamType::Real: return "real";
    case ParamType::Integer: return "int";
    case ParamType::Boolean: return "bool";
    case ParamType::String: return "string";
    case ParamType::Path: return "path";
    case ParamType::Choice: return "choice";
    case ParamType::Vector: return "vector";
    case ParamType::Vec3: return "vec3";
    case ParamType::Frame: return "frame";
    case ParamType::Component: return "component";
  }
  return "?";
}

namespace {

// Shortest text that reads back to the same double (0.3, not 0.29999999999999999).
void appendShortestText(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

std::optional<ParamValue> convertType(const ParameterSpec& spec, const ParamValue& value);

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

bool parseDouble(const std::string& t, double& out) {
  if (t.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(t.c_str(), &end);
  // ERANGE is an overflow (±HUGE_VAL) or an underflow; a subnormal result is a value, an overflow is not.
  return end == t.c_str() + t.size() && !(errno == ERANGE && std::isinf(out));
}

std::vector<std::string> splitNumbers(std::string_view text) {
  std::vector<std::string> items;
  std::string cur;
  for (char c : text) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',') {
      if (!cur.empty()) items.push_back(cur), cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) items.push_back(cur);
  return items;
}

Eigen::VectorXd parseVector(std::string_view text, const char* what) {
  const auto items = splitNumbers(text);
  Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!parseDouble(items[i], v[static_cast<Eigen::Index>(i)]))
      throw std::invalid_argument(std::string("expected ") + what + " (numbers separated by spaces or commas), "
                                  "element " + std::to_string(i + 1) + " is '" + items[i] + "'");
  }
  return v;
}

}  // namespace

ParamDecl ParameterSchema::add(std::string name, ParamType type) {
  if (find(name) >= 0) throw std::logic_error("parameter '" + name + "' declared twice");
  ParameterSpec s;
  s.name = std::move(name);
  s.type = type;
  if (type == ParamType::Vec3) s.size = 3;
  specs_.push_back(std::move(s));
  return ParamDecl(*this, static_cast<int>(specs_.size()) - 1);
}

void ParameterSchema::checkDefaults() const {
  for (const auto& spec : specs_) {
    if (!spec.default_value) continue;
    try {
      convertParamValue(spec, *spec.default_value);
    } catch (const std::exception& e) {
      throw std::logic_error("default of parameter '" + spec.name + "': " + e.what());
    }
  }
}

int ParameterSchema::find(std::string_view name) const {
  for (std::size_t i = 0; i < specs_.size(); ++i)
    if (specs_[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string ParameterSchema::names() const {
  std::string s;
  for (const auto& p : specs_) s += (s.empty() ? "" : ", ") + p.name;
  return s.empty() ? "(none)" : s;
}

std::string ParameterSchema::interfaceName(const std::type_info& t) {
  int status = 0;
  char* d = abi::__cxa_demangle(t.name(), nullptr, nullptr, &status);
  std::string out = status == 0 && d ? d : t.name();
  std::free(d);
  return out;
}

Decl<std::string> ParameterSchema::choice(std::string name, std::vector<std::string> choices) {
  if (choices.empty()) throw std::logic_error("choice parameter '" + name + "' declared without choices");
  ParamDecl d = add(std::move(name), ParamType::Choice);
  d.spec().choices = std::move(choices);
  return Decl<std::string>(d);
}

ParameterSpec& ParamDecl::spec() const { return schema_->spec(index_); }

ParamDecl& ParamDecl::defaultValue(const ParamValue& v) {
  std::optional<ParamValue> converted;
  try {
    converted = convertType(spec(), v);
  } catch (const std::invalid_argument& e) {
    throw std::logic_error("default of parameter '" + spec().name + "': " + e.what());
  }
  if (!converted)
    throw std::logic_error("default of parameter '" + spec().name + "' is not a " + toString(spec().type));
  spec().default_value = std::move(*converted);  // range, finiteness and choices: ParameterSchema::checkDefaults
  return *this;
}
ParamDecl& ParamDecl::unit(std::string u) {
  spec().unit = std::move(u);
  return *this;
}
ParamDecl& ParamDecl::doc(std::string d) {
  spec().doc = std::move(d);
  return *this;
}
ParamDecl& ParamDecl::range(double min, double max) {
  ParameterSpec& s = spec();
  const bool numeric = s.type == ParamType::Real || s.type == ParamType::Integer || s.type == ParamType::Vector ||
                       s.type == ParamType::Vec3;
  if (!numeric) throw std::logic_error(std::string("range on the ") + toString(s.type) + " parameter '" + s.name + "'");
  if (!(min <= max)) throw std::logic_error("range of parameter '" + s.name + "' is empty");
  s.min = min;
  s.max = max;
  return *this;
}
ParamDecl& ParamDecl::infinite() {
  ParameterSpec& s = spec();
  if (s.type != ParamType::Real && s.type != ParamType::Vector && s.type != ParamType::Vec3)
    throw std::logic_error("infinite() on the " + std::string(toString(s.type)) + " parameter '" + s.name + "'");
  s.infinite = true;
  return *this;
}
ParamDecl& ParamDecl::live() {
  if (spec().type == ParamType::Component)
    throw std::logic_error("component parameter '" + spec().name + "' declared live; references are fixed at load time");
  spec().live = true;
  return *this;
}
ParamDecl& ParamDecl::fixedSize(int n) {
  if (spec().type != ParamType::Vector) throw std::logic_error("fixedSize() on non-vector parameter " + spec().name);
  spec().size = n;
  return *this;
}

namespace {
std::string formatBound(double v) {
  std::string out;
  appendShortestText(out, v);
  return out;
}
}  // namespace

std::string ParameterSpec::describe() const {
  std::string d = "'" + name + "' (" + toString(type);
  if (type == ParamType::Vector && size >= 0) d += " of " + std::to_string(size);
  const bool lo = min > -std::numeric_limits<double>::infinity(), hi = max < std::numeric_limits<double>::infinity();
  if (lo && hi) d += " in [" + formatBound(min) + ", " + formatBound(max) + "]";
  else if (lo) d += " >= " + formatBound(min);
  else if (hi) d += " <= " + formatBound(max);
  if (type == ParamType::Choice) {
    d += ":";
    for (std::size_t i = 0; i < choices.size(); ++i) d += (i ? "|" : " ") + choices[i];
  }
  if (type == ParamType::Component && !interface.empty()) d += " providing " + interface;
  if (type == ParamType::Component && optional) d += ", or none";
  if (!unit.empty()) d += ", " + unit;
  if (live) d += ", live";
  d += ")";
  if (!doc.empty()) d += ": " + doc;
  return d;
}

namespace {

ParamValue parseText(const ParameterSpec& spec, const std::string& text) {
  switch (spec.type) {
    case ParamType::Real: {
      double d;
      if (!parseDouble(text, d)) throw std::invalid_argument("expected a real number, got '" + text + "'");
      return d;
    }
    case ParamType::Integer: {
      char* end = nullptr;
      errno = 0;
      const long l = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || l < INT32_MIN || l > INT32_MAX)
        throw std::invalid_argument("expected an integer, got '" + text + "'");
      return static_cast<int>(l);
    }
    case ParamType::Boolean:
      if (text == "true" || text == "1") return true;
      if (text == "false" || text == "0") return false;
      throw std::invalid_argument("expected true or false, got '" + text + "'");
    case ParamType::String:
    case ParamType::Path:
    case ParamType::Choice:
      return text;
    case ParamType::Frame:
    case ParamType::Component:
      if (text.empty() && !spec.optional)
        throw std::invalid_argument(std::string("expected a ") + toString(spec.type) + " name");
      return text;
    case ParamType::Vector:
      return parseVector(text, "a vector");
    case ParamType::Vec3: {
      Eigen::VectorXd v = parseVector(text, "3 numbers");
      if (v.size() != 3)
        throw std::invalid_argument("expected 3 numbers (x y z), got " + std::to_string(v.size()));
      return Eigen::Vector3d(v);
    }
  }
  throw std::invalid_argument("unknown type");
}

/// A value of the right C++ type, converted from what was given (int → real, vec3 ↔ vector), unchecked.
std::optional<ParamValue> convertType(const ParameterSpec& spec, const ParamValue& value) {
  switch (spec.type) {
    case ParamType::Real:
      if (auto* d = std::get_if<double>(&value)) return *d;
      if (auto* i = std::get_if<int>(&value)) return static_cast<double>(*i);
      break;
    case ParamType::Integer:
      if (auto* i = std::get_if<int>(&value)) return *i;
      break;
    case ParamType::Boolean:
      if (auto* b = std::get_if<bool>(&value)) return *b;
      break;
    case ParamType::String:
    case ParamType::Path:
    case ParamType::Choice:
    case ParamType::Frame:
    case ParamType::Component:
      if (auto* s = std::get_if<std::string>(&value)) return *s;
      break;
    case ParamType::Vector:
      if (auto* x = std::get_if<Eigen::VectorXd>(&value)) return *x;
      if (auto* y = std::get_if<Eigen::Vector3d>(&value)) return Eigen::VectorXd(*y);
      break;
    case ParamType::Vec3:
      if (auto* y = std::get_if<Eigen::Vector3d>(&value)) return *y;
      if (auto* x = std::get_if<Eigen::VectorXd>(&value)) {
        if (x->size() == 3) return Eigen::Vector3d(*x);
        throw std::invalid_argument("expected 3 numbers (x y z), got " + std::to_string(x->size()));
      }
      break;
  }
  return std::nullopt;
}

/// Throws std::invalid_argument when number `x` (element `element` of a vector, -1 for a scalar) breaks the
/// declaration: NaN, ±∞ without infinite(), or outside [min, max] (std::domain_error).
void checkNumber(const ParameterSpec& spec, double x, int element) {
  const std::string what = element < 0 ? std::string("the value") : "element " + std::to_string(element + 1);
  std::string text;
  appendShortestText(text, x);
  if (std::isnan(x)) throw std::domain_error(what + " is NaN");
  if (std::isinf(x) && !spec.infinite) throw std::domain_error(what + " must be finite, got " + text);
  if (x < spec.min || x > spec.max) {
    const bool lo = spec.min > -std::numeric_limits<double>::infinity();
    const bool hi = spec.max < std::numeric_limits<double>::infinity();
    std::string a, b;
    appendShortestText(a, spec.min);
    appendShortestText(b, spec.max);
    throw std::domain_error(what + " must be " +
                                (lo && hi ? "in [" + a + ", " + b + "]" : lo ? ">= " + a : "<= " + b) + ", got " + text);
  }
}

void checkValue(const ParameterSpec& spec, const ParamValue& v) {
  if (auto* d = std::get_if<double>(&v)) checkNumber(spec, *d, -1);
  else if (auto* i = std::get_if<int>(&v)) checkNumber(spec, static_cast<double>(*i), -1);
  else if (auto* x = std::get_if<Eigen::VectorXd>(&v)) {
    if (spec.size >= 0 && x->size() != spec.size)
      throw std::invalid_argument("expected a vector of " + std::to_string(spec.size) + " elements, got " +
                                  std::to_string(x->size()));
    for (Eigen::Index k = 0; k < x->size(); ++k) checkNumber(spec, (*x)[k], static_cast<int>(k));
  } else if (auto* y = std::get_if<Eigen::Vector3d>(&v)) {
    for (int k = 0; k < 3; ++k) checkNumber(spec, (*y)[k], k);
  } else if (spec.type == ParamType::Choice) {
    const std::string& word = std::get<std::string>(v);
    for (const auto& c : spec.choices)
      if (c == word) return;
    std::string list;
    for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
    throw std::domain_error("expected one of " + list + ", got '" + word + "'");
  }
}

}  // namespace

ParamValue parseParamValue(const ParameterSpec& spec, std::string_view text_in) {
  return convertParamValue(spec, parseText(spec, trim(text_in)));
}

ParamValue convertParamValue(const ParameterSpec& spec, const ParamValue& value) {
  std::optional<ParamValue> v = convertType(spec, value);
  if (!v) throw std::invalid_argument(std::string("expected a value of type ") + toString(spec.type));
  checkValue(spec, *v);
  return std::move(*v);
}


std::string formatParamValue(const ParamValue& value) {
  std::string out;
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) out = v ? "true" : "false";
        else if constexpr (std::is_same_v<T, Eigen::VectorXd> || std::is_same_v<T, Eigen::Vector3d>) {
          for (Eigen::Index i = 0; i < v.size(); ++i) {
            if (i) out += ' ';
            appendShortestText(out, v[i]);
          }
        } else if constexpr (std::is_same_v<T, double>) appendShortestText(out, v);
        else if constexpr (std::is_same_v<T, std::string>) out = v;
        else out = std::to_string(v);
      },
      value);
  return out;
}

ParameterValues::ParameterValues(const ParameterSchema* schema, std::vector<ParamValue> values)
    : schema_(schema), values_(std::move(values)) {}

void ParameterValues::set(int index, const ParamValue& value) {
  ParamValue converted = convertParamValue(schema_->specs()[static_cast<std::size_t>(index)], value);
  ParamValue& slot = values_[static_cast<std::size_t>(index)];
  // Assign in place so that the variant (and handles pointing at it) stay put.
  std::visit([&](auto& dst) { dst = std::get<std::decay_t<decltype(dst)>>(converted); }, slot);
}

}  // namespace stride::core
