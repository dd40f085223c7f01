#pragma once
// How far the floating base and the CoM wandered from where they started (base_drift_m, com_drift_m).
#include <Eigen/Core>

#include <vector>

namespace stride::sim::detail {

/// |mean of the last `window_cycles` samples − the first sample| (NaN without samples): a walk that sways
/// around a place does not count, a walk away from it does.
double windowDrift(const std::vector<Eigen::Vector2d>& xy, double window_cycles);

class DriftTracker {
 public:
  explicit DriftTracker(long cycles);
  /// One cycle: the floating base's origin and the CoM, horizontal [m, world].
  void cycle(const Eigen::Vector2d& base, const Eigen::Vector2d& com);
  double base(double window_cycles) const { return windowDrift(base_, window_cycles); }  ///< [m]
  double com(double window_cycles) const { return windowDrift(com_, window_cycles); }    ///< [m]

 private:
  std::vector<Eigen::Vector2d> base_, com_;
};

}  // namespace stride::sim::detail
