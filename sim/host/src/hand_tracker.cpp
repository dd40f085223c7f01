#include "hand_tracker.hpp"

#include <algorithm>

namespace stride::sim::detail {

void HandTracker::cycle(double t, const Eigen::Vector3d& target, double error) {
  if (targets_.empty() || targets_.back().target != target) {
    targets_.emplace_back();
    targets_.back().from = t;
    targets_.back().target = target;
  }
  TargetSpan& span = targets_.back();
  span.error_at_end = error;
  if (error < span.min_error) {
    span.min_error = error;
    span.min_error_time = t;
  }
  final_error_ = error;
  if (t - last_change_ >= settle_time_ && t >= settle_time_) max_settled_ = std::max(max_settled_, error);
}

}  // namespace stride::sim::detail
