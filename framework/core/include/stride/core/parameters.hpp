/// \file
/// Typed parameters of plugin types.
///
/// Each term or component type declares its parameters once, in `declare()`: name, type, default (none =
/// required), range, unit, a one-line doc, and whether the host may change it between cycles (`live()`).
/// Each declaration returns a typed key; `declare()` returns the struct of keys, which the core hands to the
/// constructor, and the constructor reads each value through its key (`ctx.get(p.kp)`): the name is written
/// once, the type is the key's, a mismatch does not compile.
///
/// \code
/// struct Parameters {
///   ComponentKey<RobotModel> robot;
///   ParamKey<std::string> frame;
///   ParamKey<Eigen::Vector3d> target;
///   ParamKey<double> kp;
/// };
/// static Parameters declare(ParameterSchema& s) {
///   return {.robot = s.component<RobotModel>("robot").value("robot").doc("the robot"),
///           .frame = s.frame("frame").doc("frame whose origin is driven to the target"),
///           .target = s.vec3("target").unit("m").live().doc("target of the frame origin, world frame"),
///           .kp = s.real("kp").value(10.0).min(0.0).unit("1/s^2").live().doc("stiffness of the PD law")};
/// }
/// explicit MyTask(SetupContext& ctx, const Parameters& p)
///     : robot_(ctx.get(p.robot)), target_(ctx.get(p.target)), kp_(ctx.get(p.kp)) { ... }
/// \endcode
///
/// The core checks every value against its declaration — type, size, range, finiteness, choices, that a
/// frame exists, that a component exists and provides the interface, that a path names a file — when the
/// XML is read and again on every run-time change, so a plugin writes no range check of its own.
#pragma once

#include <Eigen/Core>

#include <concepts>
#include <type_traits>

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <typeinfo>
#include <variant>
#include <vector>

namespace stride::core {

class Component;

/// The value types a parameter can have.
enum class ParamType {
  Real,       ///< double; XML: a number (`1e-3`, `10`, `inf` where infinite() is declared)
  Integer,    ///< int; XML: an integer
  Boolean,    ///< bool; XML: `true`/`false` (also `1`/`0`)
  String,     ///< std::string; XML: any text
  Path,       ///< std::string; XML: a file path, relative to the file that writes it; held absolute, must exist
  Choice,     ///< std::string; XML: one of the declared choices
  Vector,     ///< Eigen::VectorXd; XML: numbers separated by spaces or commas; optional fixed size
  Vec3,       ///< Eigen::Vector3d; XML: three numbers
  Frame,      ///< std::string naming a frame of the robot; checked against the robot's frames at load time
  Component,  ///< std::string naming a shared component; makes this object depend on that component
};
/// Lower-case name used in the XML docs and in messages: real, int, bool, string, path, choice, vector,
/// vec3, frame, component.
const char* toString(ParamType type);

/// The C++ type that holds a value of each ParamType (String, Path, Choice, Frame and Component are strings).
using ParamValue = std::variant<double, int, bool, std::string, Eigen::VectorXd, Eigen::Vector3d>;

/// Declaration of one parameter. Built with the fluent `Decl<T>` returned by `ParameterSchema`.
struct ParameterSpec {
  std::string name;
  ParamType type = ParamType::Real;
  std::optional<ParamValue> default_value;  ///< none = the parameter is required
  std::string unit;                         ///< SI unit, e.g. "m", "rad/s^2", "" for none
  std::string doc;                          ///< one line
  int size = -1;                            ///< Vector only: required size, -1 = any
  /// Real, Integer, Vector, Vec3 (each element): the closed range [min, max] a value must lie in.
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool infinite = false;             ///< Real, Vector, Vec3: ±∞ is a value (NaN never is)
  std::vector<std::string> choices;  ///< Choice: the allowed words
  bool live = false;                 ///< the host may change it between cycles (Controller::setParameter)
  std::string interface;             ///< Component: the C++ interface it must provide (for docs and messages)
  bool optional = false;             ///< Component: may name no component (the empty value, its default)

  bool required() const { return !default_value.has_value(); }
  /// One line for messages and `stride-check --describe`: `'kp' (real ≥ 0, 1/s^2, live): stiffness`.
  std::string describe() const;
};

/// The lower bound `positive()` declares: ranges are closed, so "> 0" is ">= 1e-9".
inline constexpr double kSmallestPositive = 1e-9;

/// The keys of a type without parameters: `static NoParameters declare(ParameterSchema&) { return {}; }`.
struct NoParameters {};

/// Typed key of a declared parameter: what `declare()` keeps and the constructor reads with `ctx.get(key)`.
/// T is the value's C++ type: double, int, bool, std::string, Eigen::VectorXd or Eigen::Vector3d.
template <class T>
struct ParamKey {
  int index = -1;
};

/// Typed key of a Component-type parameter: `ctx.get(key)` is the component as interface C.
template <class C>
struct ComponentKey {
  int index = -1;
};

/// Typed key of an optional Component-type parameter: `ctx.get(key)` is the component as interface C, or
/// nullptr when the XML names none.
template <class C>
struct OptionalComponentKey {
  int index = -1;
};

class ParameterSchema;

/// Fluent setter of one ParameterSpec (untyped; use the typed Decl<T>).
class ParamDecl {
 public:
  ParamDecl(ParameterSchema& schema, int index) : schema_(&schema), index_(index) {}
  /// Default value (makes the parameter optional). Checked against the declaration (std::logic_error).
  ParamDecl& defaultValue(const ParamValue& v);
  ParamDecl& unit(std::string u);
  ParamDecl& doc(std::string d);
  ParamDecl& range(double min, double max);
  ParamDecl& infinite();
  ParamDecl& live();
  /// Vector only: the number of elements the value must have.
  ParamDecl& fixedSize(int n);
  ParameterSpec& spec() const;
  int index() const { return index_; }

 private:
  ParameterSchema* schema_;
  int index_;
};

/// Fluent declaration of a parameter of C++ type T; converts to its ParamKey<T>.
/// `s.real("kp").value(10.0).min(0.0).unit("1/s^2").live().doc("stiffness")`.
template <class T>
class Decl {
 public:
  explicit Decl(ParamDecl d) : d_(d) {}
  /// Default value (makes the parameter optional); a declaration without one is required. An Eigen
  /// expression of another size than a fixed-size T is refused (std::logic_error), not truncated.
  template <class V>
    requires std::convertible_to<const V&, T> && (!std::is_pointer_v<std::decay_t<V>> || std::is_same_v<T, std::string>)
  Decl& value(const V& v) {
    if constexpr (std::is_base_of_v<Eigen::EigenBase<V>, V> && std::is_base_of_v<Eigen::EigenBase<T>, T>) {
      if constexpr (T::SizeAtCompileTime != Eigen::Dynamic)
        if (v.size() != T::SizeAtCompileTime) return d_.defaultValue(ParamValue(Eigen::VectorXd(v))), *this;
    }
    return d_.defaultValue(ParamValue(T(v))), *this;
  }
  Decl& unit(std::string u) { return d_.unit(std::move(u)), *this; }
  Decl& doc(std::string d) { return d_.doc(std::move(d)), *this; }
  /// Numbers (and each element of a vector): min ≤ value ≤ max. The default is checked too.
  Decl& range(double min, double max) { return d_.range(min, max), *this; }
  Decl& min(double m) { return d_.range(m, d_.spec().max), *this; }
  Decl& max(double m) { return d_.range(d_.spec().min, m), *this; }
  /// A value > 0 (ranges are closed: the smallest value accepted is kSmallestPositive).
  Decl& positive() { return min(kSmallestPositive); }
  /// Accepts ±∞ (e.g. "no saturation"); without it a value must be finite.
  Decl& infinite() { return d_.infinite(), *this; }
  /// The host may change it between cycles; without it Controller::setParameter refuses it.
  Decl& live() { return d_.live(), *this; }
  /// Vector only: the number of elements.
  Decl& fixedSize(int n) { return d_.fixedSize(n), *this; }
  operator ParamKey<T>() const { return {d_.index()}; }
  ParamKey<T> key() const { return {d_.index()}; }
  ParameterSpec& spec() const { return d_.spec(); }

 private:
  ParamDecl d_;
};

/// Fluent declaration of a Component-type parameter providing interface C; converts to ComponentKey<C>.
template <class C>
class ComponentDecl {
 public:
  explicit ComponentDecl(ParamDecl d) : d_(d) {}
  /// The component used when the XML does not name one (e.g. "robot").
  ComponentDecl& value(std::string name) { return d_.defaultValue(ParamValue(std::move(name))), *this; }
  ComponentDecl& doc(std::string d) { return d_.doc(std::move(d)), *this; }
  operator ComponentKey<C>() const { return {d_.index()}; }

 private:
  ParamDecl d_;
};

/// Fluent declaration of an optional Component-type parameter providing interface C (default: none);
/// converts to OptionalComponentKey<C>.
template <class C>
class OptionalComponentDecl {
 public:
  explicit OptionalComponentDecl(ParamDecl d) : d_(d) {}
  OptionalComponentDecl& doc(std::string d) { return d_.doc(std::move(d)), *this; }
  operator OptionalComponentKey<C>() const { return {d_.index()}; }

 private:
  ParamDecl d_;
};

/// The list of parameters of one plugin type, in declaration order.
class ParameterSchema {
 public:
  Decl<double> real(std::string name) { return Decl<double>(add(std::move(name), ParamType::Real)); }
  Decl<int> integer(std::string name) { return Decl<int>(add(std::move(name), ParamType::Integer)); }
  Decl<bool> boolean(std::string name) { return Decl<bool>(add(std::move(name), ParamType::Boolean)); }
  Decl<std::string> string(std::string name) { return Decl<std::string>(add(std::move(name), ParamType::String)); }
  /// A file the plugin reads: written relative to the XML file that names it, held as an absolute path,
  /// checked to exist (an empty value is "none" and is not checked).
  Decl<std::string> path(std::string name) { return Decl<std::string>(add(std::move(name), ParamType::Path)); }
  /// One word of `choices`.
  Decl<std::string> choice(std::string name, std::vector<std::string> choices);
  Decl<Eigen::VectorXd> vector(std::string name) { return Decl<Eigen::VectorXd>(add(std::move(name), ParamType::Vector)); }
  Decl<Eigen::Vector3d> vec3(std::string name) { return Decl<Eigen::Vector3d>(add(std::move(name), ParamType::Vec3)); }
  /// The name of a frame of the robot (checked to exist at load time and on every change).
  Decl<std::string> frame(std::string name) { return Decl<std::string>(add(std::move(name), ParamType::Frame)); }
  /// A reference to a shared component that provides interface C. Give a default with `.value("robot")`.
  /// The object that declares it is built after that component, and component update order follows these
  /// references. The core checks that the component exists and provides C before the object is built.
  template <class C>
  ComponentDecl<C> component(std::string name) {
    ParamDecl d = add(std::move(name), ParamType::Component);
    d.spec().interface = interfaceName(typeid(C));
    return ComponentDecl<C>(d);
  }
  /// The same, but the XML may name no component (the default): `ctx.get(key)` is then nullptr. For a
  /// collaborator the object can do without, e.g. a support state that only a walking hierarchy has.
  template <class C>
  OptionalComponentDecl<C> optionalComponent(std::string name) {
    ParamDecl d = add(std::move(name), ParamType::Component);
    d.spec().interface = interfaceName(typeid(C));
    d.spec().optional = true;
    d.defaultValue(ParamValue(std::string()));
    return OptionalComponentDecl<C>(d);
  }

  /// Adds a parameter (throws std::logic_error if the name is already declared: a plugin bug).
  ParamDecl add(std::string name, ParamType type);

  const std::vector<ParameterSpec>& specs() const { return specs_; }
  ParameterSpec& spec(int index) { return specs_[static_cast<std::size_t>(index)]; }
  int size() const { return static_cast<int>(specs_.size()); }
  /// Checks every default against its declaration (range, finiteness, choices, size), whatever the order of
  /// the fluent calls; std::logic_error naming the parameter (a plugin bug). Run when a type is registered.
  void checkDefaults() const;
  /// Index of the parameter `name`, -1 if not declared.
  int find(std::string_view name) const;
  /// Comma-separated names, for messages.
  std::string names() const;

 private:
  static std::string interfaceName(const std::type_info& t);
  std::vector<ParameterSpec> specs_;
};

/// Parses the text of an XML value as `spec` says and checks it (see convertParamValue). Throws with a
/// message that says what was expected (the caller adds the location).
ParamValue parseParamValue(const ParameterSpec& spec, std::string_view text);
/// Converts a value given through the API to the declared type (int → real, vec3 ↔ vector of 3) and checks
/// it against the declaration. Throws std::invalid_argument for a wrong type or size, std::domain_error for a
/// value of the right type that the declaration excludes (range, NaN, ±∞, choices).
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
