#include "recovery_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace stride::sim::detail {

RecoveryTracker::RecoveryTracker(const Scenario& sc) {
  if (sc.pushes.empty()) return;
  const Push& last = sc.pushes.back();
  monitor_.emplace(last.time, last.time + last.duration, sc.outputs.recovery_window, sc.outputs.recovery_speed_margin,
                   sc.outputs.recovery_capture_margin);
}

void RecoveryTracker::cycle(double t, const Eigen::Vector3d& com, const Eigen::Vector3d& comv, SupportTracker& support,
                            double cycle_ms) {
  if (!monitor_) return;
  hull_.clear();  // the support counts only from the push on
  if (t >= monitor_->report().push_time) support.stoodHull(hull_);
  const double omega = std::sqrt(9.81 / std::max(com.z(), 1e-3));
  monitor_->cycle(t, com.head<2>() + comv.head<2>() / omega, comv.head<2>().norm(), hull_,
                  !support.touchdowns().empty(), cycle_ms);
}

}  // namespace stride::sim::detail
