#pragma once
// summary.json: the run's numbers (docs/sim.md), from the summary and the trackers.
#include "contact_mismatch.hpp"
#include "cycle_stats.hpp"
#include "drift.hpp"
#include "footstep_plan.hpp"
#include "hand_tracker.hpp"
#include "obstacle_tracker.hpp"
#include "recovery_tracker.hpp"
#include "support_tracker.hpp"

#include <stride/sim/host.hpp>

#include <filesystem>

namespace stride::sim::detail {

/// Everything summary.json reports besides RunSummary.
struct SummaryInputs {
  const Scenario& sc;
  const RunOptions& opt;
  EngineKind engine_kind;
  double period, duration;  ///< control period, requested duration [s]
  const Engine& engine;
  const std::vector<core::LevelSummary>& levels;
  const CycleStats& stats;
  const LevelViolations& violations;
  const HandTracker& hand;
  const SupportTracker& support;
  const PushLandings& landings;
  const RecoveryTracker& recovery;
  const ObstacleTracker& obstacles;
  const ContactMismatchTracker& contact_mismatch;
  double base_drift, com_drift;  ///< [m]
  double wall_s;                 ///< wall-clock time of the loop [s]
};

/// The `survived` rule and its text (ScenarioOutputs::recovery_window; docs/sim.md).
constexpr double kSurvivalAfterPush = 4.0;  ///< s a run must last after the last pulse to count as survived

/// A number as JSON (non-finite: null, else %.9g), a text as a JSON string.
std::string jsonNumber(double x);
std::string jsonString(const std::string& text);
/// summary.json's "soles" (each sole rectangle in its frame) and "obstacles" arrays.
std::string solesJson(const SupportTracker& support);
std::string obstaclesJson(const ObstacleTracker& obstacles);

/// Writes the summary of a run that has not finished to `path`: stop_reason "interrupted". The run writes
/// it first, so that the folder of a killed run says so.
void writeUnfinishedSummary(const std::filesystem::path& path, const Scenario& sc, EngineKind engine);

/// Writes `path` (overwritten through a temporary file: a reader sees the unfinished summary or this one).
void writeSummaryJson(const std::filesystem::path& path, const RunSummary& sum, const SummaryInputs& in);

}  // namespace stride::sim::detail
