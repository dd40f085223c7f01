#include <stride/core/parameters.hpp>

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
    case ParamType::Vector: return "vector";
    case ParamType::Vec3: return "vec3";
    case ParamType::Frame: return "frame";
    case ParamType::Component: return "component";
  }
  return "?";
}

namespace {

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

ParameterSpec& ParamDecl::spec() const { return schema_->spec(index_); }

namespace {
ParamDecl& setDefault(ParamDecl& d, const ParamValue& v) {
  try {
    d.spec().default_value = convertParamValue(d.spec(), v);
  } catch (const std::invalid_argument& e) {
    throw std::logic_error("default of parameter '" + d.spec().name + "': " + e.what());
  }
  return d;
}
}  // namespace

ParamDecl& ParamDecl::value(double v) { return setDefault(*this, v); }
ParamDecl& ParamDecl::value(int v) { return setDefault(*this, v); }
ParamDecl& ParamDecl::value(bool v) { return setDefault(*this, v); }
ParamDecl& ParamDecl::value(const char* v) { return setDefault(*this, std::string(v)); }
ParamDecl& ParamDecl::value(std::string v) { return setDefault(*this, std::move(v)); }
ParamDecl& ParamDecl::value(Eigen::VectorXd v) { return setDefault(*this, std::move(v)); }
ParamDecl& ParamDecl::value(const Eigen::Vector3d& v) { return setDefault(*this, v); }
ParamDecl& ParamDecl::unit(std::string u) {
  spec().unit = std::move(u);
  return *this;
}
ParamDecl& ParamDecl::doc(std::string d) {
  spec().doc = std::move(d);
  return *this;
}
ParamDecl& ParamDecl::fixedSize(int n) {
  if (spec().type != ParamType::Vector) throw std::logic_error("fixedSize() on non-vector parameter " + spec().name);
  spec().size = n;
  return *this;
}

ParamValue parseParamValue(const ParameterSpec& spec, std::string_view text_in) {
  const std::string text = trim(text_in);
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
      return text;
    case ParamType::Frame:
    case ParamType::Component:
      if (text.empty()) throw std::invalid_argument(std::string("expected a ") + toString(spec.type) + " name");
      return text;
    case ParamType::Vector: {
      Eigen::VectorXd v = parseVector(text, "a vector");
      return convertParamValue(spec, v);
    }
    case ParamType::Vec3: {
      Eigen::VectorXd v = parseVector(text, "3 numbers");
      if (v.size() != 3)
        throw std::invalid_argument("expected 3 numbers (x y z), got " + std::to_string(v.size()));
      return Eigen::Vector3d(v);
    }
  }
  throw std::invalid_argument("unknown type");
}

ParamValue convertParamValue(const ParameterSpec& spec, const ParamValue& value) {
  const std::string expected = std::string("expected a value of type ") + toString(spec.type);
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
    case ParamType::Frame:
    case ParamType::Component:
      if (auto* s = std::get_if<std::string>(&value)) return *s;
      break;
    case ParamType::Vector: {
      Eigen::VectorXd v;
      if (auto* x = std::get_if<Eigen::VectorXd>(&value)) v = *x;
      else if (auto* y = std::get_if<Eigen::Vector3d>(&value)) v = *y;
      else break;
      if (spec.size >= 0 && v.size() != spec.size)
        throw std::invalid_argument("expected a vector of " + std::to_string(spec.size) + " elements, got " +
                                    std::to_string(v.size()));
      return v;
    }
    case ParamType::Vec3:
      if (auto* y = std::get_if<Eigen::Vector3d>(&value)) return *y;
      if (auto* x = std::get_if<Eigen::VectorXd>(&value)) {
        if (x->size() == 3) return Eigen::Vector3d(*x);
        throw std::invalid_argument("expected 3 numbers (x y z), got " + std::to_string(x->size()));
      }
      break;
  }
  throw std::invalid_argument(expected);
}

namespace {
// Shortest text that reads back to the same double (0.3, not 0.29999999999999999).
void appendShortest(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}
}  // namespace

std::string formatParamValue(const ParamValue& value) {
  std::string out;
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) out = v ? "true" : "false";
        else if constexpr (std::is_same_v<T, Eigen::VectorXd> || std::is_same_v<T, Eigen::Vector3d>) {
          for (Eigen::Index i = 0; i < v.size(); ++i) {
            if (i) out += ' ';
            appendShortest(out, v[i]);
          }
        } else if constexpr (std::is_same_v<T, double>) appendShortest(out, v);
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
