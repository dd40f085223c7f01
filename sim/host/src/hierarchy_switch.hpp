#pragma once
// Taking a reloaded hierarchy in a running loop: the check that it fits the run, the swap into the host's
// controller (whose references then see it), the parameters the session had set applied again, and the
// ramp: for `ramp` seconds both hierarchies run on the same state and the command goes linearly from the
// old one's to the new one's, so that tasks that appear, disappear or change level enter and leave
// without a torque jump. It measures the largest torque step of the ramp against the jump a switch without
// ramp would have made.
#include "vector_mirrors.hpp"

#include <stride/core/controller.hpp>
#include <stride/model/model.hpp>
#include <stride/sim/scenario.hpp>

#include <Eigen/Core>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace stride::sim::detail {

/// What a reloaded hierarchy must have to take over the run: the same robot (its joints, in order), the
/// scenario's acceleration block, its torque output (ode), the hand target parameter, every vector the run
/// logs or reads. "" when it fits, else why not.
std::string reloadMismatch(const core::Controller& fresh, const Scenario& sc, const Model& model, EngineKind engine,
                           const VectorMirrors& mirrors);

/// The torque steps of one switch [N·m, the largest over joints]. The switch's own part of the command is
/// d_k = τ_k − τ_old,k (what the command differs by from the old hierarchy's, had it kept running): 0 before
/// the switch, α_k (τ_new,k − τ_old,k) during the ramp. Its steps are what the switch adds to the run's own.
struct SwitchReport {
  double time = 0;        ///< s, the first cycle of the new hierarchy
  int ramp_cycles = 0;    ///< 1: switched at once (the old hierarchy runs that cycle only, to be measured)
  double step = 0;        ///< largest |d_k − d_k−1| over the ramp: the step the switch added
  double jump = 0;        ///< |τ_new − τ_old| at the switch's first cycle: what a switch without ramp adds at once
  /// What a switch without ramp would add over the same cycles (d_k = g_k): max(jump, max_k |g_k − g_k−1|).
  double at_once = 0;
  double first = 0;       ///< the step the switch added at its first cycle (jump / n)
  /// The ramp's bound on step: max_k |g_k| / n + |g_k − g_k−1| with g = τ_new − τ_old and n the ramp's cycles.
  double bound = 0;
  double run_step = 0;    ///< largest |τ_k − τ_k−1| over the ramp (the run's own steps included)
  double before = 0;      ///< largest |τ_k − τ_k−1| over the 64 cycles before the switch
};

class HierarchySwitch {
 public:
  /// `tau_size`: the command's torque size (nj).
  HierarchySwitch(const Scenario& sc, double period, int tau_size);

  /// Swaps `fresh` into `controller` at time t (after the cycle's parameter changes): the entries of
  /// `timeline` at or before t are applied again to it (those naming an object it lacks are skipped), the
  /// mirrors take their sources from it, and the old hierarchy runs on for `ramp` seconds (0: one cycle).
  /// Returns the entries skipped, as a sentence ("" when none).
  std::string begin(core::Controller& controller, std::unique_ptr<core::Controller> fresh, double ramp,
                    const std::vector<TimelineEntry>& timeline, VectorMirrors& mirrors, double t);
  /// After the running controller's update at t with `state`: while ramping, the old hierarchy's command for
  /// the same state is blended into qdd and tau. Then measures the step of tau. No allocation.
  void blend(const core::RobotState& state, double t, Eigen::VectorXd& qdd, Eigen::VectorXd& tau);
  /// The report of a switch whose ramp ended this cycle (once).
  bool finished(SwitchReport& report);
  bool ramping() const { return old_ != nullptr; }

 private:
  double maxAbsDiff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;

  const Scenario& sc_;
  double period_;
  std::unique_ptr<core::Controller> old_;
  const core::NamedVector* old_tau_ = nullptr;
  int cycles_ = 0, done_ = 0;
  bool first_ = false, report_ready_ = false;
  SwitchReport report_;
  Eigen::VectorXd last_tau_, last_gap_, last_dev_, gap_, dev_, old_tau_value_;
  std::array<double, 64> recent_steps_{};  // the last cycles' largest steps (the baseline), a ring
  std::size_t recent_next_ = 0;
  bool have_last_ = false;
};

}  // namespace stride::sim::detail
