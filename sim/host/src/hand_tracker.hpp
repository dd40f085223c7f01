#pragma once
// The hand's error to its target over the run: per target (while it stays in place) the error at its end
// and the least error, the final error, and the largest error once settled.
#include <Eigen/Core>

#include <limits>
#include <vector>

namespace stride::sim::detail {

/// One hand target while it stays in place.
struct TargetSpan {
  double from = 0;  ///< first cycle with this target [s]
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< [m]
  double error_at_end = 0;  ///< error at its last cycle [m]
  double min_error = std::numeric_limits<double>::infinity(), min_error_time = 0;  ///< least error [m], when [s]
};

class HandTracker {
 public:
  /// `settle_time` [s]: after a change of the target's object, cycles before this long are not settled.
  explicit HandTracker(double settle_time) : settle_time_(settle_time) {}
  /// The timeline changed the target's object at t [s].
  void targetChanged(double t) { last_change_ = t; }
  /// Cycle at t with the target [m] and the hand's error to it [m].
  void cycle(double t, const Eigen::Vector3d& target, double error);

  const std::vector<TargetSpan>& targets() const { return targets_; }
  double finalError() const { return final_error_; }          ///< [m], −1 without a target
  double maxErrorAfterSettle() const { return max_settled_; }  ///< [m], −1 without a settled cycle

 private:
  double settle_time_, last_change_ = 0;
  std::vector<TargetSpan> targets_;
  double final_error_ = -1, max_settled_ = -1;
};

}  // namespace stride::sim::detail
