/// \file
/// Typed parameters of plugin types.
///
/// Each term or component type declares its parameters once, in a `ParameterSchema`: name, type, default
/// value (none = required), unit and a one-line doc. The core reads the values from the XML (attributes
/// or `<param>` elements), checks them against the schema before anything runs, and lets the host change
/// them at run time (`Controller::setParameter`). A plugin reads a value through a `Param<T>` handle taken
/// at construction: reading it each cycle is one pointer dereference, and it always sees the current value.
///
/// \code
/// static void declare(stride::core::ParameterSchema& s) {
///   s.frame("frame").doc("frame whose origin is driven to the target");
///   s.vec3("target").unit("m").doc("target position of the frame origin, world frame");
///   s.real("kp").value(10.0).unit("1/s^2").doc("stiffness of the PD law");
/// }
/// \endcode
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace stride::core {

/// The value types a parameter can have.
enum class ParamType {
  Real,       ///< double; XML: a number (`1e-3`, `10`)
  Integer,    ///< int; XML: an integer
  Boolean,    ///< bool; XML: `true`/`false` (also `1`/`0`)
  String,     ///< std::string; XML: any text
  Vector,     ///< Eigen::VectorXd; XML: numbers separated by spaces or commas; optional fixed size
  Vec3,       ///< Eigen::Vector3d; XML: three numbers
  Frame,      ///< std::string naming a frame of the robot; checked against the robot's frames at load time
  Component,  ///< std::string naming a shared component; makes this object depend on that component
};
/// Lower-case name used in the XML docs and in messages: real, int, bool, string, vector, vec3, frame, component.
const char* toString(ParamType type);

/// The C++ type that holds a value of each ParamType (Frame and Component are strings).
using ParamValue = std::variant<double, int, bool, std::string, Eigen::VectorXd, Eigen::Vector3d>;

/// Declaration of one parameter. Built with the fluent `ParamDecl` returned by `ParameterSchema`.
struct ParameterSpec {
  std::string name;
  ParamType type = ParamType::Real;
  std::optional<ParamValue> default_value;  ///< none = the parameter is required
  std::string unit;                         ///< SI unit, e.g. "m", "rad/s^2", "" for none
  std::string doc;                          ///< one line
  int size = -1;                            ///< Vector only: required size, -1 = any

  bool required() const { return !default_value.has_value(); }
};

/// Fluent setter of one ParameterSpec: `s.real("kp").value(10.0).unit("1/s^2").doc("stiffness")`.
/// A parameter without `.value(...)` is required.
class ParameterSchema;
class ParamDecl {
 public:
  ParamDecl(ParameterSchema& schema, int index) : schema_(&schema), index_(index) {}
  /// Default value (makes the parameter optional). Checked against the type (std::logic_error if wrong).
  ParamDecl& value(double v);
  ParamDecl& value(int v);
  ParamDecl& value(bool v);
  ParamDecl& value(const char* v);
  ParamDecl& value(std::string v);
  ParamDecl& value(Eigen::VectorXd v);
  ParamDecl& value(const Eigen::Vector3d& v);
  ParamDecl& unit(std::string u);
  ParamDecl& doc(std::string d);
  /// Vector only: the number of elements the value must have.
  ParamDecl& fixedSize(int n);
  ParameterSpec& spec() const;

 private:
  ParameterSchema* schema_;
  int index_;
};

/// The list of parameters of one plugin type, in declaration order.
class ParameterSchema {
 public:
  ParamDecl real(std::string name) { return add(std::move(name), ParamType::Real); }
  ParamDecl integer(std::string name) { return add(std::move(name), ParamType::Integer); }
  ParamDecl boolean(std::string name) { return add(std::move(name), ParamType::Boolean); }
  ParamDecl string(std::string name) { return add(std::move(name), ParamType::String); }
  ParamDecl vector(std::string name) { return add(std::move(name), ParamType::Vector); }
  ParamDecl vec3(std::string name) { return add(std::move(name), ParamType::Vec3); }
  ParamDecl frame(std::string name) { return add(std::move(name), ParamType::Frame); }
  /// A reference to a shared component by name. Give a default with `.value("robot")`. The object that
  /// declares it is built after that component, and component update order follows these references.
  ParamDecl component(std::string name) { return add(std::move(name), ParamType::Component); }

  /// Adds a parameter (throws std::logic_error if the name is already declared: a plugin bug).
  ParamDecl add(std::string name, ParamType type);

  const std::vector<ParameterSpec>& specs() const { return specs_; }
  ParameterSpec& spec(int index) { return specs_[static_cast<std::size_t>(index)]; }
  int size() const { return static_cast<int>(specs_.size()); }
  /// Index of the parameter `name`, -1 if not declared.
  int find(std::string_view name) const;
  /// Comma-separated names, for messages.
  std::string names() const;

 private:
  std::vector<ParameterSpec> specs_;
};

/// Parses the text of an XML value as `spec` says. Throws std::invalid_argument with a message that says
/// what was expected (the caller adds the location).
ParamValue parseParamValue(const ParameterSpec& spec, std::string_view text);
/// Converts a value given through the API to the declared type (int → real is allowed), or throws
/// std::invalid_argument saying what was expected.
ParamValue convertParamValue(const ParameterSpec& spec, const ParamValue& value);
/// Formats a value as it would be written in XML.
std::string formatParamValue(const ParamValue& value);

/// The values of one object's parameters (one per spec of its schema). The storage never moves after
/// construction, so `Param<T>` handles stay valid.
class ParameterValues {
 public:
  ParameterValues() = default;
  ParameterValues(const ParameterSchema* schema, std::vector<ParamValue> values);
  ParameterValues(const ParameterValues&) = delete;
  ParameterValues& operator=(const ParameterValues&) = delete;
  ParameterValues(ParameterValues&&) = default;
  ParameterValues& operator=(ParameterValues&&) = default;

  const ParameterSchema& schema() const { return *schema_; }
  const ParamValue& at(int index) const { return values_[static_cast<std::size_t>(index)]; }
  /// Replaces a value after converting it to the declared type (throws std::invalid_argument).
  void set(int index, const ParamValue& value);

 private:
  const ParameterSchema* schema_ = nullptr;
  std::vector<ParamValue> values_;
};

/// Read-only handle on one parameter's current value. T is double, int, bool, std::string (String, Frame,
/// Component), Eigen::VectorXd or Eigen::Vector3d.
template <class T>
class Param {
 public:
  Param() = default;
  explicit Param(const ParamValue* value) : value_(value) {}
  const T& get() const { return std::get<T>(*value_); }
  const T& operator*() const { return get(); }
  const T* operator->() const { return &get(); }
  bool valid() const { return value_ != nullptr; }

 private:
  const ParamValue* value_ = nullptr;
};

}  // namespace stride::core
