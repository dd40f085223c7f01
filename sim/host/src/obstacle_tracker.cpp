#include "obstacle_tracker.hpp"

#include <spdlog/spdlog.h>

namespace stride::sim::detail {

ObstacleTracker::ObstacleTracker(const std::vector<SimGeometry>& obstacles) {
  for (const auto& o : obstacles) shapes_.push_back(toShape(o));
}

void ObstacleTracker::cycle(double t, const Engine& engine) {
  if (shapes_.empty()) return;
  engine.robotGeometry(robot_);
  now_ = robotObstacleDistance(robot_, shapes_, link_);
  if (min_time_ < 0) {
    start_ = now_;
    start_link_ = link_;
    if (now_ < 0)
      spdlog::warn("t = {:.3f} s: an obstacle of the scenario intersects link '{}' of the robot at its initial posture "
                   "(signed distance {:.3f} m): collision rows start violated and only stop the approach "
                   "(docs/collision.md, \"Starting too close\")",
                   t, link_, now_);
  }
  if (now_ < min_) {
    min_ = now_;
    min_time_ = t;
    min_link_ = link_;
  }
}

}  // namespace stride::sim::detail
