#pragma once
// Per-cycle statistics of the controller: the command's sanity, the cycle and solver statuses, the level
// violations, the computing times (for summary.json), and the once-a-second progress line.
#include <stride/sim/host.hpp>

#include <stride/core/controller.hpp>

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace stride::sim::detail {

/// Is the command finite, how close are the torques to the joints' effort limits, how fast do they change.
/// Warns, at most once per kWarningInterval of simulated time, while some torque is at or above its effort
/// (a torque guard clamps onto it exactly).
class CommandCheck {
 public:
  static constexpr double kWarningInterval = 1.0;  ///< s
  /// |τ_j| ≥ (1 − kAtEffort) · effort_j counts as at the effort.
  static constexpr double kAtEffort = 1e-9;
  /// Commands one control period (s) apart.
  explicit CommandCheck(double period) : period_(period) {}
  /// Cycle at time t (s) with `qdd` (nv) and `tau` (nj) against the URDF's effort limits; returns whether both
  /// are finite.
  bool cycle(const Model& model, const Eigen::VectorXd& qdd, const Eigen::VectorXd& tau, double t);
  long nonFinite() const { return non_finite_; }            ///< cycles with a non-finite command
  double maxTorqueRatio() const { return max_ratio_; }      ///< max |τ_j| / limit_j over the run
  long atEffortCycles() const { return at_effort_; }        ///< cycles with some |τ_j| at or above its effort
  /// max |τ_j,k − τ_j,k−1| / period over the run and the joints (N·m/s; finite commands only)
  double maxTorqueRate() const { return max_rate_; }

 private:
  /// The largest |τ_j| / effort_j of this cycle and its joint (−1 without effort limits).
  std::pair<double, int> largestRatio(const Model& model, const Eigen::VectorXd& tau) const;
  void warnAtEffort(const Model& model, double t, double ratio, int joint);

  double period_;
  long non_finite_ = 0;
  double max_ratio_ = 0;
  double max_rate_ = 0;
  long at_effort_ = 0;
  Eigen::VectorXd previous_tau_;  // the last finite τ (empty before the first)
  // The warning: the last one's time, and the cycles at the effort since it with their largest ratio.
  double last_warning_ = -1e300;
  long at_effort_since_warning_ = 0;
  double ratio_since_warning_ = 0;
  int joint_since_warning_ = -1;
};

/// How close the joints' velocities come to the URDF's velocity limits (of the state the engine hands out).
class JointVelocityCheck {
 public:
  /// Cycle at time t (s) with the joint velocities of `v` (nv) against the joints' velocity limits.
  void cycle(const Model& model, const Eigen::VectorXd& v, double t);
  double maxRatio() const { return max_ratio_; }  ///< max |q̇_j| / velocity limit_j over the run
  /// The name of the joint of maxRatio ("" before a joint with a velocity limit moved).
  const std::string& joint() const { return joint_ ? *joint_ : none_; }
  double time() const { return time_; }  ///< the time of maxRatio (s)

 private:
  double max_ratio_ = 0;
  const std::string* joint_ = nullptr;  // in the model's joints
  std::string none_;
  double time_ = 0;
};

/// Per level of the hierarchy: the squared norm of this cycle's violation, and the cycles it was not met.
class LevelViolations {
 public:
  /// ‖v_k‖² above this: the level was not met in that cycle.
  static constexpr double kTolerance = 1e-6;
  explicit LevelViolations(std::size_t levels) : now_(levels, 0.0), violated_(levels, 0) {}
  /// Reads the last solve (0 for a level the solver did not see).
  void cycle(const core::Controller& c);
  const std::vector<double>& now() const { return now_; }       ///< ‖v_k‖² per level
  const std::vector<long>& violated() const { return violated_; }  ///< cycles above kTolerance per level

 private:
  std::vector<double> now_;
  std::vector<long> violated_;
};

/// A cycle whose command the failure policy made, and why.
struct Fallback {
  long index;
  double time;
  std::string reason;
};

/// Statuses, iterations and times of every cycle; warns about each cycle over budget, not Solved, or
/// fallen back (with the controller's reason; the first kReportedFallbacks are kept for summary.json).
class CycleStats {
 public:
  static constexpr std::size_t kReportedFallbacks = 20;
  explicit CycleStats(long cycles);
  void cycle(const core::CycleResult& r, double t);
  /// Fills the timing, iteration and over-budget fields of `sum`.
  void summarize(RunSummary& sum) const;
  const long* status() const { return status_; }         ///< per core::CycleStatus
  const long* solverStatus() const { return solver_; }   ///< per hqp::SolveStatus
  long heldCycles() const { return held_; }              ///< Solved with rows held by the anti-cycling rule
  const std::vector<Fallback>& fallbacks() const { return fallbacks_; }  ///< the first kReportedFallbacks

 private:
  std::vector<double> cycle_ms_, solve_ms_, model_ms_, assembly_ms_, post_ms_;
  long iterations_total_ = 0;  ///< active-set changes over every cycle (the mean's numerator)
  double slowest_ms_ = -1;
  long slowest_ = -1;
  double slowest_time_ = -1;
  int slowest_iterations_ = 0;
  const char* slowest_status_ = "";
  int most_iterations_ = -1;
  long most_iterations_cycle_ = -1;
  double most_iterations_time_ = -1;
  long status_[3] = {0, 0, 0}, solver_[4] = {0, 0, 0, 0}, held_ = 0, over_budget_ = 0;
  std::vector<Fallback> fallbacks_;
};

/// Once per simulated second: real-time factor, solve times, iterations and the status counts so far.
class Progress {
 public:
  using Clock = std::chrono::steady_clock;
  explicit Progress(double period) : period_(period), start_(Clock::now()) {}
  /// After the cycle at step k (time k·period).
  void cycle(long k, const core::CycleResult& r, const CycleStats& stats);

 private:
  double period_;
  Clock::time_point start_;
  double solve_ = 0, solve_max_ = 0;
  int iter_max_ = 0;
  long cycles_ = 0;
};

/// mean, p50, p99 and max of `x`.
Stats stats(std::vector<double> x);

}  // namespace stride::sim::detail
