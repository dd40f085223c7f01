#include "obstacle_tracker.hpp"

namespace stride::sim::detail {

ObstacleTracker::ObstacleTracker(const std::vector<SimGeometry>& obstacles) {
  for (const auto& o : obstacles) shapes_.push_back(toShape(o));
}

void ObstacleTracker::cycle(double t, const Engine& engine) {
  if (shapes_.empty()) return;
  engine.robotGeometry(robot_);
  now_ = robotObstacleDistance(robot_, shapes_, link_);
  if (now_ < min_) {
    min_ = now_;
    min_time_ = t;
    min_link_ = link_;
  }
}

}  // namespace stride::sim::detail
