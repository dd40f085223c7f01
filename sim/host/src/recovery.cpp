#include "recovery.hpp"

#include "support.hpp"

#include <algorithm>

namespace stride::sim::detail {

RecoveryMonitor::RecoveryMonitor(double push_time, double push_end, double window, double speed_margin, double capture_margin)
    : window_(window), speed_margin_(speed_margin), capture_margin_(capture_margin), last_unsettled_(push_end) {
  r_.push_time = push_time;
  r_.push_end = push_end;
  r_.speed_band = speed_margin;
}

void RecoveryMonitor::cycle(double t, const Eigen::Vector2d& capture_point, double com_speed,
                            const std::vector<Eigen::Vector2d>& support, bool touchdown, double cycle_ms) {
  if (t < r_.push_time) {
    if (t >= r_.push_time - window_) {
      pre_push_speed_ = std::max(pre_push_speed_, com_speed);
      r_.speed_band = pre_push_speed_ + speed_margin_;
    }
    return;
  }
  r_.peak_cycle_ms = std::max(r_.peak_cycle_ms, cycle_ms);
  const double outside = distanceOutsideConvex(support, capture_point);
  r_.max_capture_point_error = std::max(r_.max_capture_point_error, outside);
  if (r_.settled) return;
  if (touchdown) touchdowns_.push_back(t);
  r_.steps_to_recover = static_cast<int>(touchdowns_.size());
  if (t <= r_.push_end || outside > capture_margin_ || com_speed > r_.speed_band) last_unsettled_ = t;
  if (t - last_unsettled_ >= window_ - 1e-9) {
    r_.settled = true;
    r_.settle_time = last_unsettled_;
    r_.steps_to_recover = static_cast<int>(
        std::count_if(touchdowns_.begin(), touchdowns_.end(), [&](double td) { return td <= r_.settle_time + 1e-9; }));
  }
}

}  // namespace stride::sim::detail
