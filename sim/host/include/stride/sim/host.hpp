#pragma once
/// \file
/// The simulation host: runs a scenario (controller + engine + timeline + pushes), writes the per-cycle log
/// (log.stlog, docs/logs.md; log.csv on request), summary.json and the figures.

#include <stride/sim/engine.hpp>
#include <stride/sim/scenario.hpp>

#include <atomic>
#include <functional>
#include <optional>
#include <limits>
#include <string>
#include <vector>

namespace stride::live {
class Channel;
}

namespace stride::sim {

/// A live run (stride-sim --live; docs/viewer.md, "Live sessions"): paced to the wall clock, taking the
/// page's commands at each cycle boundary and publishing every row to the channel (the server sends the
/// latest `stream_hz` times a second).
struct LiveOptions {
  live::Channel* channel = nullptr;  ///< the server's side of the session (not owned)
  double speed = 1.0;                ///< simulated seconds per wall-clock second
  double stream_hz = 30;             ///< states sent to each page per wall-clock second (the server's)
  /// Length of the blend from the old hierarchy's command to the new one's after a reload [s] (0: switch at
  /// once). Both controllers run during it.
  double ramp = 0.2;
  bool start_paused = false;         ///< wait for the page's resume or step before the first cycle
  std::string save_scenario;         ///< "" or the scenario file that reruns the session, written at the end
  /// The command line's --set and --push (written into the saved scenario: they are not in its file).
  std::vector<TimelineEntry> command_line_sets;
  std::vector<Push> command_line_pushes;
  /// Called once the hierarchy is loaded, before the first cycle, with the robot's URDF (the server starts).
  std::function<void(const std::string& urdf)> ready;
};

/// Command-line overrides of a scenario.
struct RunOptions {
  std::optional<EngineKind> engine;
  std::optional<double> duration;        ///< s
  std::optional<double> control_period;  ///< s
  std::string out_dir;                   ///< "" = out/<scenario name>
  bool dump_problems = false;            ///< every cycle's hierarchy to <out>/problems.lexls
  std::optional<bool> plots;             ///< overrides <outputs plots>
  std::string python;                    ///< interpreter for the plots ("" = the one found at build time)
  Perturbation perturbation;             ///< of the simulated robot, its sensing and its timing
  std::vector<SensingFault> faults;      ///< of the state the controller reads (stride-sim --fault)
  std::vector<GroundFault> ground_faults;  ///< holes in the ground under a foot (stride-sim --fault no_ground)
  bool csv_log = false;                  ///< also log.csv and log_columns.csv (the same rows as log.stlog)
  /// Significant bits log.stlog keeps of the `general` columns (53: all, lossless; 24: float precision,
  /// about half the size; log::LogWriterOptions::significant_bits). log.csv is written from the full values.
  int log_significant_bits = 53;
  /// When set and true, the run stops after the cycle's row: stop_reason "interrupted" (stride-sim: SIGINT,
  /// SIGTERM). Read once per cycle.
  const std::atomic<bool>* cancel = nullptr;
  /// Set: a live run (the options above). Its commands go to <out>/live_commands.jsonl.
  std::optional<LiveOptions> live;
};

/// Statistics of a per-cycle quantity.
struct Stats {
  double mean = 0, p50 = 0, p99 = 0, max = 0;
};

/// What summary.json holds (the main numbers).
struct RunSummary {
  bool fell = false;
  std::string fall_reason;  ///< "com_low", "torso_tilt", "non_foot_contact", "diverged"
  std::string fall_link;    ///< non_foot_contact: the link that touched the ground
  double fall_time = -1;
  double final_hand_error = -1;            ///< m, −1 without a target
  double max_hand_error_after_settle = -1; ///< m, −1 without a target or no settled cycle
  int steps_taken = 0;
  /// Strict: no fall, the run lasts ≥ 4 s after the end of the last pulse, and the robot settled again
  /// (ScenarioOutputs::recovery_window). Without pushes: no fall.
  bool survived = false;
  double cop_inside_support_ratio = -1;    ///< −1 when no CoP was available
  /// Smallest signed distance between the robot's simulated collision geometry and the scenario's
  /// obstacles over all cycles [m] (+∞ without obstacles), when and which link.
  double min_obstacle_distance = std::numeric_limits<double>::infinity();
  double min_obstacle_distance_time = -1;
  std::string min_obstacle_distance_link;
  Stats cycle_ms, solve_ms;
  /// Per phase of the control cycle (core::CycleTiming): component updates, row assembly, solve, post.
  Stats model_ms, assembly_ms, post_ms;
  /// The cycle that set cycle_ms.max: its index, time [s], active-set changes and solver status.
  long slowest_cycle = -1;
  double slowest_cycle_time = -1;
  int slowest_cycle_iterations = 0;
  const char* slowest_cycle_solver_status = "";
  double iterations_mean = 0;
  int iterations_max = 0;
  /// The first cycle with iterations_max active-set changes: its index and time [s] (−1 without cycles). The
  /// timing-free mark of a run's worst cycle (the slowest cycle's wall time depends on the machine's load).
  long iterations_max_cycle = -1;
  double iterations_max_time = -1;
  long cycles = 0;
  /// "" or why the run was stopped: "non_finite_command" (stride-sim exits 3), "interrupted" (RunOptions::cancel;
  /// stride-sim exits 130). A killed run's summary.json says "interrupted" too (it is written first).
  std::string stop_reason;
  long over_budget_cycles = 0;  ///< cycles marked over `<failure cycle_budget>`
  long non_finite_commands = 0; ///< cycles whose q̈ or τ was not finite (never expected: a defect)
  double max_torque_ratio = 0;  ///< max over cycles and joints of |τ_j| / effort limit_j (URDF)
  double max_torque_rate = 0;   ///< max over cycles and joints of |τ_j,k − τ_j,k−1| / control period (N·m/s)
  long at_effort_cycles = 0;    ///< cycles with some |τ_j| at or above its effort limit (a torque guard clamped)
  /// max over cycles and joints of |q̇_j| / velocity limit_j (URDF) of the engine's state, its joint and time (s)
  double max_velocity_ratio = 0;
  std::string max_velocity_joint;
  double max_velocity_time = 0;
  double simulated_time = 0;  ///< s
  std::string out_dir;
};

/// Runs `scenario` with the overrides. Throws stride::core::Error (hierarchy), ScenarioError (a timeline
/// entry or output that does not fit the hierarchy, located in the scenario file) or std::runtime_error.
RunSummary runScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace stride::sim
