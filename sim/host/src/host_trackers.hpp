#pragma once
// The trackers the host loop feeds each cycle, each with one job (its own file), gathered so that the loop
// calls them in one place: measurements, support and steps, the footstep plan and the landings after the
// pushes, recovery, hand error, falls, command and solver statistics, drift, obstacle distance.
#include "contact_mismatch.hpp"
#include "cycle_stats.hpp"
#include "drift.hpp"
#include "fall_detector.hpp"
#include "footstep_plan.hpp"
#include "hand_tracker.hpp"
#include "host_columns.hpp"
#include "host_setup.hpp"
#include "measure.hpp"
#include "obstacle_tracker.hpp"
#include "recovery_tracker.hpp"
#include "summary_json.hpp"
#include "support_tracker.hpp"
#include "vector_mirrors.hpp"

#include <filesystem>

namespace stride::sim::detail {

struct HostTrackers {
  /// Resolves the frames and vectors `<outputs>` names (throws ScenarioError) and sizes every tracker for
  /// `cycles` control periods of `period` [s]; footsteps_plan.csv goes to `out`. `model` is the host's copy
  /// of the robot's (it outlives a reloaded hierarchy), `data` its data.
  HostTrackers(const Scenario& sc, const core::Controller& c, const core::RobotModel& robot, const Model& model,
               Data& data, EngineKind engine, double period, long cycles, const std::filesystem::path& out);

  /// After the controller's update at v.t and before the engine advances: measures v.measured, then feeds
  /// the trackers in their order (statistics, plan, landings, support, drift, recovery, hand, the
  /// controller's missing contacts).
  void cycle(CycleValues& v, const core::CycleResult& r, const Engine& engine);
  /// After the engine advanced: did the robot fall (recorded, with a warning)?
  bool fell(const CycleValues& v, bool diverged, const Engine& engine);
  /// Ends the run's outputs (footsteps_plan.csv) and fills `sum` from the trackers (cycles and
  /// simulated_time already set).
  void summarize(RunSummary& sum);

  ColumnSources columnSources(const Scenario& sc, const Model& model, const Data& data, const core::Controller& c,
                              const Engine& engine);
  SummaryInputs summaryInputs(const Scenario& sc, const RunOptions& opt, const Engine& engine, double duration,
                              double wall_s) const;

  const core::Controller& controller;
  const Scenario& sc;
  /// The controller vectors the trackers and the log read, at the host's addresses (refresh() after each
  /// update).
  VectorMirrors mirrors;
  EngineKind engine_kind;
  double period;
  HostFrames frames;
  TargetParameter target;
  std::vector<core::LevelSummary> levels;
  Measurer measurer;
  SupportTracker support;
  FootstepPlan plan;
  PushLandings landings;
  RecoveryTracker recovery;
  HandTracker hand;
  FallDetector fall;
  CommandCheck command;
  JointVelocityCheck velocity;
  CycleStats stats;
  LevelViolations violations;
  DriftTracker drift;
  ObstacleTracker obstacles;
  ContactMismatchTracker contact_mismatch;
};

}  // namespace stride::sim::detail
