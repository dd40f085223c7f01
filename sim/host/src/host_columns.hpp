#pragma once
// The columns of log.csv: every quantity the host logs, declared once on a core::ColumnRegistry with the
// getter that reads it, and the controller signals named in `<outputs signals>`.
#include "cycle_stats.hpp"
#include "measure.hpp"
#include "obstacle_tracker.hpp"
#include "support_tracker.hpp"
#include "vector_mirrors.hpp"

#include <stride/core/log_columns.hpp>

namespace stride::sim::detail {

/// One cycle's values owned by the loop, at stable addresses for the getters.
struct CycleValues {
  /// At `initial`, with a zero command.
  CycleValues(const Model& model, core::RobotState initial)
      : state(std::move(initial)), qdd(Eigen::VectorXd::Zero(model.nv)), tau(Eigen::VectorXd::Zero(model.nj)) {}
  long k = 0;
  double t = 0;               ///< [s]
  core::RobotState state;     ///< the simulated state the command was computed for
  Eigen::VectorXd qdd, tau;   ///< the command handed to the engine (nv, nj)
  Measured measured;
  double ms_sim = 0;          ///< wall-clock time of the engine's advance [ms]
};

/// What the columns read besides CycleValues; every reference outlives the registry's rows.
struct ColumnSources {
  const Scenario& sc;
  const Model& model;
  const Data& data;
  const HostFrames& frames;
  const core::Controller& controller;
  const Engine& engine;
  const SupportTracker& support;
  const ObstacleTracker& obstacles;
  const LevelViolations& violations;
  const std::vector<core::LevelSummary>& levels;
  VectorMirrors& mirrors;  ///< the signals are logged from their copies
};

/// Declares the host's columns (time, state, command, CoM, CoP, feet, hand, statuses, violations, feet
/// wrenches, timings) then `<outputs signals>`, in the order of log.csv (docs/sim.md). Throws ScenarioError
/// for a signal the controller does not publish or a column declared twice.
void declareHostColumns(core::ColumnRegistry& log, const CycleValues& v, const ColumnSources& s);

}  // namespace stride::sim::detail
