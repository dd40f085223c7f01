#pragma once
/// \file
/// A scenario stepped one control cycle at a time by the caller's own loop (the Python package's
/// `stride.sim.Sim`, docs/python.md): the host's controller, engine, parameter timeline and pushes, without
/// the log, the trackers, the summary or the figures of runScenario.
///
/// Each step() is one cycle of the host loop: the timeline entries due at the current time are applied, the
/// controller runs on the engine's state (perfect sensing, no latency), and the engine advances one control
/// period holding the command (τ for `ode`, q̈ for `ideal`).

#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/sim/engine.hpp>
#include <stride/sim/scenario.hpp>

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <vector>

namespace stride::sim {

class Session {
 public:
  /// Loads the scenario's hierarchy (as the file `<controller as>` names, with its includes' copies) and
  /// builds the engine (`engine`, else the scenario's) at the scenario's initial posture, with its pushes
  /// and obstacles. A scenario with `<reload>` entries is refused (ScenarioError at the entry). Throws what
  /// runScenario throws for the same scenario (stride::core::Error for the hierarchy, ScenarioError,
  /// std::runtime_error, std::invalid_argument).
  explicit Session(Scenario scenario, std::optional<EngineKind> engine = {});
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// Back to the start: a new controller loaded from the hierarchy file (parameters as written there), a new
  /// engine at the initial posture, time 0. Pushes added with addPush() are dropped; the scenario's stay.
  void reset();

  /// One control cycle (see the file comment); returns the controller's result. Throws std::runtime_error,
  /// and leaves the robot where it was, when the command is not finite or the engine diverges; the session
  /// then needs reset().
  const core::CycleResult& step();

  /// A push delivered from push.time on (not before the current time; the body a frame of the robot).
  /// Throws std::invalid_argument saying which.
  void addPush(const Push& push);

  /// Simulated time [s]: the time of the next cycle.
  double time() const { return engine_->time(); }
  /// Cycles run since the start.
  long cycles() const { return cycles_; }
  /// The simulated state (q: nq, v: nv) now, i.e. the state the next cycle reads.
  const core::RobotState& state() const { return state_; }
  /// q̈ (nv) and τ (nj; zeros when the hierarchy has no torque output, possible on `ideal`) of the last cycle.
  const Eigen::VectorXd& qdd() const { return qdd_; }
  const Eigen::VectorXd& tau() const { return tau_; }

  core::Controller& controller() { return *controller_; }
  const core::Controller& controller() const { return *controller_; }
  const Model& model() const { return robot_->model(); }
  const Engine& engine() const { return *engine_; }
  EngineKind engineKind() const { return kind_; }
  double controlPeriod() const { return period_; }
  const Scenario& scenario() const { return scenario_; }

 private:
  Scenario scenario_;
  EngineKind kind_;
  double period_;
  std::unique_ptr<core::Controller> controller_;
  const core::RobotModel* robot_ = nullptr;
  const core::NamedVector* tau_output_ = nullptr;
  std::unique_ptr<Engine> engine_;
  core::RobotState state_;
  Eigen::VectorXd qdd_, tau_;
  std::size_t next_entry_ = 0;
  long cycles_ = 0;
  bool broken_ = false;
};

}  // namespace stride::sim
