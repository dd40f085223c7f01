/// \file
/// The Controller: loads a hierarchy file, builds every component and term, and runs one control cycle
/// per `update()`.
///
/// One cycle (no heap allocation once the first cycle has run):
///   1. model:    every component `update()`s, in the dependency order resolved at load time; the variable
///                blocks are laid out (column offsets).
///   2. assembly: every active term gives its row count and fills its rows into the hierarchy (level by
///                level, in XML order); weights are applied (row · term weight · level weight).
///   3. solve:    the HQP solver, hot-started from last cycle's active set and x (each block shifted by
///                its owner, see PluginObject::shiftGuess).
///   4. post:     the failure policy decides the command; every object's `afterSolve()` computes its
///                outputs (e.g. τ); residuals and signals go to the logger.
///
/// Failure policy (documented in docs/hierarchy-xml.md, `<failure>`):
///   - solver status Solved                         → CycleStatus::Solved, the solution is the command;
///   - IterationLimit / TimeLimit, and the first `critical_levels` XML levels are satisfied
///     (‖v_k‖² ≤ tolerance for each)                → CycleStatus::Degraded, the solver's point is used;
///   - otherwise (or InvalidInput, or a non-finite x) → CycleStatus::Fallback: the command is
///       policy "last": last cycle's accepted command (blocks shifted like a hot start), or
///       policy "safe": each block's safe value (PluginObject::safeValue: q̈ = −k_d v for the robot);
///     "last" without a previous command uses "safe". The next solve is a cold start, except after a
///     solver limit: the working set it reached is progress (each change a step of the same active-set
///     path), so the next cycle continues from it.
///   A state with a non-finite q or v is refused: no plugin sees it, the status is Fallback (the policy's
///   command, the safe value computed from the last accepted state).
///   Whenever the status is not Solved the failure callback (if set) is called with the result.
///   With `<failure cycle_budget>`, a cycle longer than the budget is marked over_budget (its command and
///   status are kept: nothing is interrupted).
/// The returned command is therefore never an unchecked solver output.
///
/// Threads: a Controller is used from one thread; the run-time setters (setParameter, setActive, setWeight…)
/// are called between cycles, not concurrently with update().
#pragma once

#include <stride/core/config.hpp>
#include <stride/core/cycle.hpp>
#include <stride/core/errors.hpp>
#include <stride/core/object.hpp>
#include <stride/core/parameters.hpp>
#include <stride/core/robot.hpp>
#include <stride/core/signals.hpp>
#include <stride/hqp/hierarchy.hpp>
#include <stride/hqp/solver.hpp>

#include <Eigen/Core>

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

namespace stride::core {

/// How the command of a cycle was obtained.
enum class CycleStatus {
  Solved,    ///< the solver found the optimum
  Degraded,  ///< the solver stopped at its cap with the critical levels satisfied; its point is used
  Fallback,  ///< the failure policy produced the command (see the file comment)
};
const char* toString(CycleStatus status);

/// Wall-clock time of the parts of one cycle, in seconds.
struct CycleTiming {
  double model = 0.0;     ///< component updates and variable layout
  double assembly = 0.0;  ///< terms' rows into the hierarchy
  double solve = 0.0;     ///< HQP solver
  double post = 0.0;      ///< failure policy, afterSolve hooks, residuals, logging
  double total = 0.0;
};

/// Result of one cycle. The values are read with Controller::value() / output().
struct CycleResult {
  CycleStatus status = CycleStatus::Solved;
  hqp::SolveStatus solver_status = hqp::SolveStatus::Solved;
  int iterations = 0;        ///< active-set changes in the solve
  int held_wrong_sign = 0;   ///< Solved with rows the solver's anti-cycling rule kept despite a wrong-sign
                             ///< multiplier (hqp::SolveInfo::held_wrong_sign; 0: the optimum)
  int variables = 0;         ///< n this cycle
  CycleTiming timing;
  bool over_budget = false;  ///< timing.total exceeded `<failure cycle_budget>` (the command is kept)
  const char* message = "";  ///< why the status is not Solved (static text or the solver's message: at
                             ///< its iteration cap or time budget, the row it dropped most often)
  long index = 0;            ///< cycle number
  double time = 0.0;
};

/// Options given when loading.
struct ControllerOptions {
  /// Extra plugin directories searched before STRIDE_PLUGIN_PATH (after the XML's own).
  std::vector<std::string> plugin_dirs;
};

/// Per-level summary of the assembled hierarchy (stride-check, logs).
struct LevelSummary {
  std::string name;
  int equalities = 0;    ///< general rows with lb = ub
  int inequalities = 0;  ///< other general rows
  int bounds = 0;        ///< simple bounds (only on the first level, when it holds only bound terms)
  struct TermRows {
    std::string name, type;
    bool active = true;
    bool bounds = false;  ///< the term produces simple bounds
    int rows = 0;         ///< this cycle
    int max_rows = 0;
    double weight = 1.0;
    double assembly_time = 0.0;  ///< s: its rowCount and fill in the last cycle (0 unless
                                 ///< Controller::measureTermTimes is on, or the term is inactive)
  };
  std::vector<TermRows> terms;
  double weight = 1.0;
};

/// Summary of a variable block.
struct VariableSummary {
  std::string name, owner;
  int size = 0, max_size = 0, offset = 0;
};

class Controller {
 public:
  /// Loads and validates `xml_path`: every library, type, parameter, frame, component dependency and
  /// variable is checked here, before the first solve. Throws a stride::core::Error subclass.
  explicit Controller(const std::string& xml_path, ControllerOptions options = {});
  /// Same from an already parsed document.
  explicit Controller(ConfigDocument document, ControllerOptions options = {});
  ~Controller();
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  /// Exchanges the loaded hierarchies of two controllers (every component, term, parameter, signal and the
  /// solver's state): a host that takes a reloaded hierarchy keeps its references to this object, and the
  /// other one runs the previous hierarchy (e.g. while the host blends from one command to the other).
  /// References to components, signals and outputs follow their hierarchy, not the Controller object.
  void swap(Controller& other) noexcept;

  /// Runs one control cycle at `time` (s) with the measured `state` (q of size nq, v of size nv).
  /// Never throws: a non-finite state, a solver failure, a plugin hook that throws, a term that exceeds its
  /// declared rows or writes a non-finite row all end in the failure policy, with the reason in
  /// CycleResult::message.
  const CycleResult& update(const RobotState& state, double time);

  /// Steps 1–2 only (no solve): the hierarchy as it would be sent to the solver. Used by stride-check.
  void assemble(const RobotState& state, double time);

  /// The initial state of the `<robot>` component (throws if the file has no robot).
  RobotState initialState() const;
  /// The robot component's interface, nullptr if the file has no `<robot>`.
  const RobotInterface* robot() const;
  /// The component (or robot) called `name`, as interface T (e.g. a host reading the contact schedule).
  /// Throws ConfigError: UnknownName (listing the components) or WrongComponentType.
  template <class T>
  const T& component(std::string_view name) const {
    const Component& c = componentByName(name);
    if (const T* t = dynamic_cast<const T*>(&c)) return *t;
    throw wrongComponentType(name, typeid(T));
  }

  /// Values of block `name` in the last command (size = the block's size this cycle).
  Eigen::Ref<const Eigen::VectorXd> value(std::string_view name) const;
  /// The whole last command x (size = n of the last cycle).
  Eigen::Ref<const Eigen::VectorXd> command() const;
  /// Output `object.name` declared by a plugin (e.g. "dynamics.tau").
  Eigen::Ref<const Eigen::VectorXd> output(std::string_view qualified_name) const;
  /// Signal `object.name` (including every term's `residual`).
  Eigen::Ref<const Eigen::VectorXd> signal(std::string_view qualified_name) const;
  /// The signal (`output` false) or output `object.name` itself, at a stable address for the controller's
  /// life: what a log reads every cycle without looking it up (core::addSignal). Throws like signal().
  const NamedVector& namedVector(std::string_view qualified_name, bool output = false) const;

  /// Changes a parameter of a term or component between cycles (type-checked; frames checked against the
  /// robot). Throws ConfigError (UnknownName, UnknownParameter, WrongType, UnknownFrame).
  void setParameter(std::string_view object, std::string_view parameter, const ParamValue& value);
  /// Same from text, as it would be written in the XML.
  void setParameterText(std::string_view object, std::string_view parameter, std::string_view text);
  /// Current value of a parameter.
  const ParamValue& parameter(std::string_view object, std::string_view parameter) const;
  /// The declared parameters of a term or component (its type's schema, in declaration order: names, types,
  /// ranges, units, whether live). Throws ConfigError UnknownName like parameter().
  const ParameterSchema& schema(std::string_view object) const;
  /// The type of a term or component, as written in the XML (e.g. "joint_pd"; "robot_model" for the robot).
  /// Throws ConfigError UnknownName like parameter().
  const std::string& typeName(std::string_view object) const;
  /// Activates or deactivates a term (an inactive term produces no rows; the hierarchy is not rebuilt).
  /// While it is inactive its signals read NaN each cycle (what it writes in afterSolve() excepted).
  void setActive(std::string_view term, bool active);
  bool active(std::string_view term) const;
  /// Weight of a term's rows (> 0).
  void setWeight(std::string_view term, double weight);
  /// Weight of every row of a level (> 0).
  void setLevelWeight(std::string_view level, double weight);

  /// Called after every cycle whose status is not Solved (set before the loop; the callback is the
  /// host's: it may allocate).
  void onFailure(std::function<void(const CycleResult&)> callback);
  /// Receives every signal every cycle (nullptr = none). The logger must outlive the controller.
  void setLogger(Logger* logger);
  /// Writes every cycle's hierarchy (with guess and solution) in LexLS text format to `out`
  /// (nullptr = stop). Each cycle starts with one comment line `# stride cycle <index> t=<time> status=<s>`
  /// that a LexLS reader must skip. Allocates: for debugging, not for real-time runs.
  void setProblemDump(std::ostream* out);

  /// The hierarchy of the last cycle (assembled; row statuses = last active set).
  const hqp::Hierarchy& hierarchy() const;
  /// Solver (e.g. for violation() and multipliers() of the last solve).
  const hqp::Solver& solver() const;
  const CycleResult& lastResult() const;

  /// Measures, from the next cycle on, the wall-clock time of every term's part of the assembly (its
  /// rowCount, fill and weighting), read in levels() as TermRows::assembly_time. Off by default: it costs
  /// two clock reads per term and cycle. Used by `stride-check --time`.
  void measureTermTimes(bool on);

  std::vector<LevelSummary> levels() const;
  std::vector<VariableSummary> variables() const;
  /// Names of every component in update order.
  std::vector<std::string> componentOrder() const;
  /// Every signal and output every plugin declared (and every term's `residual`), in declaration order, at
  /// stable addresses for the controller's life (e.g. to list what can be logged or read).
  std::vector<const NamedVector*> namedVectors() const;

  struct Impl;

 private:
  const Component& componentByName(std::string_view name) const;
  ConfigError wrongComponentType(std::string_view name, const std::type_info& requested) const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stride::core
