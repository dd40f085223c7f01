#pragma once
// Feeds the recovery monitor of the run's last push (docs/sim.md, "Recovery after a push") from the CoM and
// the support where both soles last stood.
#include "recovery.hpp"
#include "support_tracker.hpp"

#include <stride/sim/scenario.hpp>

#include <optional>

namespace stride::sim::detail {

class RecoveryTracker {
 public:
  /// Watches the push that starts last (nothing without pushes).
  explicit RecoveryTracker(const Scenario& sc);
  /// Cycle at t [s]: CoM [m] and its velocity [m/s], the support, this cycle's computing time [ms].
  void cycle(double t, const Eigen::Vector3d& com, const Eigen::Vector3d& comv, SupportTracker& support, double cycle_ms);
  /// The report, nullptr without pushes.
  const RecoveryReport* report() const { return monitor_ ? &monitor_->report() : nullptr; }

 private:
  std::optional<RecoveryMonitor> monitor_;
  std::vector<Eigen::Vector2d> hull_;
};

}  // namespace stride::sim::detail
