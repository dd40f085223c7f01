#pragma once
// The controller's planned footsteps, and how far the first landing after each push is from where the plan
// put that step just before the push (docs/sim.md, landing shift).
#include "support_tracker.hpp"

#include <stride/sim/scenario.hpp>

#include <stride/core/signals.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <vector>

namespace stride::sim::detail {

/// A planned step: x, y [m, world], foot (index into the scenario's feet; −1: unknown, then the first step
/// is the next landing whatever the foot).
using PlannedStep = std::array<double, 3>;

/// Reads the plan every cycle (`<outputs footstep_plan>` as x, y, foot triples, else `<outputs footsteps>`
/// whose first pair is the next touch-down) and writes it to footsteps_plan.csv whenever it changes.
class FootstepPlan {
 public:
  /// Either vector may be nullptr; with neither there is no plan and no file.
  FootstepPlan(const core::NamedVector* footsteps, const core::NamedVector* plan, const ScenarioOutputs& outputs,
               const std::filesystem::path& out);
  void cycle(double t);
  /// Closes footsteps_plan.csv (before the figures read it).
  void close() { file_.reset(); }
  const std::vector<PlannedStep>& now() const { return now_; }        ///< this cycle's plan
  const std::vector<PlannedStep>& before() const { return before_; }  ///< the previous cycle's

 private:
  const core::NamedVector* footsteps_;
  const core::NamedVector* plan_;
  std::vector<int> plan_foot_;  // plan foot index -> index into the feet
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_{nullptr, &std::fclose};
  Eigen::VectorXd last_;
  std::vector<PlannedStep> now_, before_;
};

/// The first landing after a push and the plan of that same step just before the push.
struct PushLanding {
  bool seen = false;
  double time = 0;  ///< cycle at which the touch-down was seen [s]
  int foot = -1;    ///< index into the scenario's feet
  Eigen::Vector2d landed = Eigen::Vector2d::Zero();
  Eigen::Vector2d planned = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  double shift = std::numeric_limits<double>::quiet_NaN();  ///< |landed − planned| [m]
};

/// Per push: the plan at the push and the first landing counted after it.
class PushLandings {
 public:
  PushLandings(const std::vector<Push>& pushes, double period);
  /// Takes the plan of each push whose time has come: the push acts during the period that starts at the
  /// first cycle with t ≥ its time, so the plan "just before" is the last cycle's with t < its time (this
  /// cycle's for a push at 0).
  void takePlans(long k, double t, const FootstepPlan& plan);
  /// Matches this cycle's touch-downs (seen at t) with the pushes still waiting for their landing.
  void touchdowns(double t, const std::vector<Touchdown>& touchdowns);
  const std::vector<PushLanding>& landings() const { return landings_; }

 private:
  const std::vector<Push>& pushes_;
  double period_;
  std::size_t next_ = 0;
  std::vector<std::vector<PlannedStep>> plan_at_push_;
  std::vector<bool> taken_;
  std::vector<PushLanding> landings_;
};

}  // namespace stride::sim::detail
