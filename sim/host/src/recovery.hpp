#pragma once
// Recovery after the last push of a run: has the robot settled again, how long did it take, how far did the
// capture point leave the support (docs/sim.md, "Recovery after a push").
#include <Eigen/Core>

#include <vector>

namespace stride::sim::detail {

/// What the recovery from one push looked like.
struct RecoveryReport {
  double push_time = 0;        ///< start of the push [s]
  double push_end = 0;         ///< end of its pulse [s]
  double speed_band = 0;       ///< largest horizontal CoM speed over the window before the push, + margin [m/s]
  bool settled = false;        ///< a whole window after the pulse with the capture point in the support and the speed in the band
  double settle_time = -1;     ///< start of that window [s] (−1: never)
  int steps_to_recover = 0;    ///< touch-downs after the push start and up to settle_time (all of them when never settled)
  double max_capture_point_error = 0;  ///< largest distance of the capture point outside the support after the push [m]
  double peak_cycle_ms = 0;    ///< slowest control cycle from the push on [ms]
};

/// Fed once per control cycle, in time order. The support is the convex hull of both soles, each where it
/// last stood, so that the capture point of normal walking, which swings between the feet, counts as inside.
/// A window is one gait cycle (two steps): walking is periodic over it.
class RecoveryMonitor {
 public:
  /// `window` [s] before the push defines the speed band and after it the settling; `speed_margin` [m/s]
  /// widens the band; `capture_margin` [m] is the distance outside the support still counted as inside.
  RecoveryMonitor(double push_time, double push_end, double window, double speed_margin, double capture_margin);

  /// One cycle at time t: the capture point ξ = c + ċ/ω (horizontal, world), the horizontal CoM speed, the
  /// support hull (read from the push on only), whether a touch-down was seen, the cycle's computing time.
  void cycle(double t, const Eigen::Vector2d& capture_point, double com_speed, const std::vector<Eigen::Vector2d>& support,
             bool touchdown, double cycle_ms);

  const RecoveryReport& report() const { return r_; }

 private:
  double window_, speed_margin_, capture_margin_;
  double pre_push_speed_ = 0;   // largest speed seen in the window before the push
  double last_unsettled_ = 0;   // last time the capture point or the speed was out (or the pulse acting)
  std::vector<double> touchdowns_;  // times of the touch-downs seen since the push
  RecoveryReport r_;
};

}  // namespace stride::sim::detail
