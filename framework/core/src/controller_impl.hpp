// Internal state of stride::core::Controller (not installed).
#pragma once

#include <stride/core/controller.hpp>
#include <stride/core/loader.hpp>
#include <stride/core/object.hpp>

#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace stride::core {

/// One constructed component or term with everything the core keeps about it.
struct Slot {
  ObjectDecl decl;
  std::shared_ptr<Library> library;  // declared before `object`: destroyed after it
  const TypeInfo* type = nullptr;
  ParameterValues params;
  std::unique_ptr<PluginObject> object;
  Component* component = nullptr;
  Term* term = nullptr;
  bool built = false;

  // terms only
  int level = -1;
  bool bounds = false;  // produces simple bounds (else general rows)
  int max_rows = -1;
  double weight = 1.0;
  bool active = true;
  int rows = 0;       // this cycle
  int previous_rows = 0;  // last cycle (for shiftActiveSet)
  int first_row = 0;  // in its hierarchy level (or in the bounds) this cycle
  std::vector<hqp::RowStatus> status;  // persistent active set of its rows (hot start)
  std::vector<int> bound_col;          // bound staging
  Eigen::VectorXd bound_lb, bound_ub;
  Eigen::VectorXd row_scale;           // weight applied to each row this cycle
  int residual_signal = -1;
  std::vector<int> own_signals;  // the signals it publishes (not outputs): NaN while it is inactive
  double assembly_time = 0.0;  // s, last cycle (only while Impl::measure_terms)
};

struct LevelInfo {
  std::string name;
  double weight = 1.0;
  Location where;
  std::vector<Slot*> terms;
  bool simple_bounds = false;  // this level is the hierarchy's simple-bound level
  int h_index = -1;            // index in Hierarchy::levels (general levels)
  int max_rows = 0;
};

struct Controller::Impl {
  ConfigDocument doc;
  ControllerOptions options;
  std::vector<std::shared_ptr<Library>> libraries;
  std::vector<std::unique_ptr<Slot>> components;  // in update order
  std::vector<std::unique_ptr<Slot>> terms;       // in XML order
  std::vector<LevelInfo> levels;
  VariableTable vars;
  std::vector<Slot*> var_owner;
  std::deque<NamedVector> signals;  // stable addresses
  Slot* robot_slot = nullptr;
  RobotInterface* robot = nullptr;

  hqp::Hierarchy h;
  hqp::Solver solver;
  Eigen::VectorXd x, guess, command;
  std::vector<Eigen::VectorXd> prev_block;  // last command per block (max size)
  std::vector<int> prev_size;
  bool have_prev = false;
  bool warm = false;
  bool safe_policy = false;
  int critical_levels = 1;
  double tolerance = 1e-6;

  CycleInput in;
  RobotState state_copy;  // the last state accepted (finite), what plugins see when a state is refused
  double cycle_budget = 0.0;
  bool measure_terms = false;  // Controller::measureTermTimes
  RobotState predicted;  // the state `<latency periods>` ahead (latency compensation)
  double last_time = 0.0;
  long index = 0;
  CycleResult result;
  std::string message;  // storage for result.message when built at run time
  std::function<void(const CycleResult&)> on_failure;
  Logger* logger = nullptr;
  std::ostream* dump = nullptr;
  hqp::Hierarchy dumped;  // the problem as handed to the solver (only while dumping)
  char limit_message[512] = {0};  // CycleResult::message when the solver stopped at a limit
  char fault_message[512] = {0};  // CycleResult::message for a refused state, an invalid row, a cycle over budget

  ~Impl();
  void build();
  Slot* findObject(std::string_view name) const;
  Slot* findTerm(std::string_view name) const;
  std::string objectNames() const;

  // cycle steps; return false with `message` set on a plugin failure
  bool acceptState(const RobotState& state);
  void describeInvalidRows(const char* solver_message);
  bool updateComponents();
  bool assembleRows();
  void markNotComputed(const Slot& t);
  void buildGuess();
  void applyPolicy(const hqp::SolveInfo& info, bool assembled);
  void postSolve();
};

}  // namespace stride::core
