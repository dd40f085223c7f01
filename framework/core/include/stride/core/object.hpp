/// \file
/// The two things a plugin provides: components (shared state other objects use: robot model, contact
/// schedule, point-mass preview) and terms (rows of the hierarchy: tasks and constraints).
///
/// Life of an object:
///  1. load time: constructed with a `SetupContext` (read parameters, look up components, declare or use
///     variable blocks, declare the maximum number of rows, signals, outputs). May allocate. Throw
///     (preferably `ctx.fail(...)`) on bad values.
///  2. every cycle: components `update()` in dependency order, then every active term `rowCount()` and
///     `fillRows()`/`fillBounds()`, then the solve, then `afterSolve()` on everyone. No allocation.
///  3. between cycles the host may change parameters: `onParameterChanged()` is called.
#pragma once

#include <stride/core/cycle.hpp>
#include <stride/core/errors.hpp>
#include <stride/core/parameters.hpp>
#include <stride/core/rows.hpp>
#include <stride/core/signals.hpp>
#include <stride/core/variables.hpp>
#include <stride/hqp/hierarchy.hpp>

#include <Eigen/Core>

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeinfo>

namespace stride::core {

class Component;

/// Base of components and terms: hooks common to both. All have defaults.
class PluginObject {
 public:
  virtual ~PluginObject();

  /// The host changed parameter `name` (the Param<T> handles already see the new value).
  virtual void onParameterChanged(std::string_view name) { (void)name; }

  /// Hot start: builds this cycle's guess of a block this object declared from last cycle's value.
  /// `previous` has last cycle's size, `guess` this cycle's. Default: copy the overlap, zero the rest.
  /// A preview shifted by one sample, or a footstep that left the horizon, says so here.
  virtual void shiftGuess(const VariableRef& block, const Eigen::Ref<const Eigen::VectorXd>& previous,
                          Eigen::Ref<Eigen::VectorXd> guess) const;

  /// Safe value of a block this object declared, used by the `safe` failure policy (default: zero).
  /// E.g. the robot gives q̈ = −k_d v (damping).
  virtual void safeValue(const VariableRef& block, const CycleInput& in, Eigen::Ref<Eigen::VectorXd> out) const;

  /// After the solve (or the fallback): post-process the solution into outputs (e.g. τ = H₁q̈ + h₁ − J₁ᵀf).
  virtual void afterSolve(const CycleInput& in, const Solution& solution) { (void)in; (void)solution; }
};

/// Shared state used by other objects, named in the XML and looked up by name. Updated once per cycle,
/// after the components it depends on (the ones its Component-type parameters name).
class Component : public PluginObject {
 public:
  ~Component() override;
  /// Updates the state for this cycle; set the sizes of the blocks this component declared here.
  virtual void update(const CycleInput& in) = 0;
};

/// Rows of the hierarchy. The XML decides the level; the same term type can sit on any level.
class Term : public PluginObject {
 public:
  ~Term() override;
  /// Rows (or bounds) this cycle, 0 ≤ count ≤ the maximum declared at construction. Called after every
  /// component has been updated and the variable blocks laid out.
  virtual int rowCount(const CycleInput& in) = 0;
  /// Terms that declared rows: fill them (A is zero on entry, weights 1).
  virtual void fillRows(const CycleInput& in, Rows& rows) { (void)in; (void)rows; }
  /// Terms that declared bounds: set every bound.
  virtual void fillBounds(const CycleInput& in, Bounds& bounds) { (void)in; (void)bounds; }
  /// Hot start of the active set: `status` (the declared maximum of entries) holds last cycle's final
  /// status of each of this term's rows (`previous_rows` of them); rearrange it for this cycle's `rows`
  /// when the meaning of row i moved (e.g. a preview shifted by one sample). Default: keep row i as row i.
  virtual void shiftActiveSet(std::span<hqp::RowStatus> status, int previous_rows, int rows) {
    (void)status;
    (void)previous_rows;
    (void)rows;
  }
};

/// What an object can ask the core for while it is constructed.
class SetupContext {
 public:
  virtual ~SetupContext();

  /// The object's name and type as written in the XML.
  virtual const std::string& name() const = 0;
  virtual const std::string& typeName() const = 0;
  /// Where the object was declared (for messages).
  virtual const Location& where() const = 0;

  /// Handle on the current value of a declared parameter (see parameters.hpp): one pointer, always the
  /// current value, also after a run-time change.
  template <class T>
  Param<T> get(ParamKey<T> key) {
    const ParamValue* v = paramValueAt(key.index);
    if (!std::holds_alternative<T>(*v)) throw paramTypeMismatch(key.index, typeid(T));
    return Param<T>(v);
  }

  /// The component a Component-type parameter names, as interface C (checked by the core before this
  /// object is built: ConfigError UnknownComponent / WrongComponentType at the parameter's line).
  template <class C>
  C& get(ComponentKey<C> key) {
    Component& c = componentAt(key.index);
    if (C* t = dynamic_cast<C*>(&c)) return *t;
    throw wrongComponentType(key.index, c, typeid(C));
  }
  /// The component an optional Component-type parameter names, as interface C; nullptr when it names none.
  template <class C>
  C* get(OptionalComponentKey<C> key) {
    const auto* name = std::get_if<std::string>(paramValueAt(key.index));
    if (name && name->empty()) return nullptr;
    return &get(ComponentKey<C>{key.index});
  }

  /// Declares a block of decision variables owned by this object (sizes may change per cycle up to max).
  /// Columns are laid out once per cycle, right after the components' update(): a component resizes its
  /// blocks in update(); a term resizes its own blocks only between cycles (e.g. in onParameterChanged).
  virtual VariableHandle declareVariable(std::string name, int max_size, int initial_size) = 0;
  /// A block declared by a component (or an earlier term); ConfigError UnknownVariable if none.
  virtual VariableRef variable(std::string_view name) = 0;

  /// Terms only: this term produces up to `max_rows` general rows per cycle.
  virtual void declareRows(int max_rows) = 0;
  /// Terms only: this term produces up to `max_bounds` simple bounds per cycle.
  virtual void declareBounds(int max_bounds) = 0;

  /// A vector published to the logger every cycle.
  virtual SignalHandle declareSignal(std::string name, int size, std::string unit = {}) = 0;
  /// A vector that is part of the command (read by the host with Controller::output("<object>.<name>")).
  virtual SignalHandle declareOutput(std::string name, int size, std::string unit = {}) = 0;

  /// Throws ConfigError(InvalidValue) located at this object's element, e.g. "frames must differ".
  [[noreturn]] virtual void fail(const std::string& message) const = 0;
  /// The same, located at the parameter's attribute or element.
  template <class K>
  [[noreturn]] void fail(const K& key, const std::string& message) const {
    throw errorAt(key.index, message);
  }
  /// Runs `check` (a parser or a check of a value against the robot or another parameter) and turns the
  /// std::invalid_argument it throws into fail(key, what): the error names the parameter's file:line. Returns
  /// what `check` returns. \code joints_ = ctx.locatedAt(p.joints, [&] { return selectJoints(); }); \endcode
  template <class K, class Check>
  decltype(auto) locatedAt(const K& key, Check&& check) const {
    try {
      return check();
    } catch (const std::invalid_argument& e) {
      fail(key, e.what());
    }
  }

 protected:
  virtual const ParamValue* paramValueAt(int index) = 0;
  virtual std::logic_error paramTypeMismatch(int index, const std::type_info& requested) = 0;
  virtual Component& componentAt(int index) = 0;
  virtual ConfigError wrongComponentType(int index, const Component& found, const std::type_info& requested) = 0;
  virtual ConfigError errorAt(int index, const std::string& message) const = 0;
};

}  // namespace stride::core
