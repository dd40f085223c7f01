#pragma once
// The distance between the robot's simulated collision geometry and the scenario's obstacles, each cycle,
// and its smallest value over the run.
#include "obstacles.hpp"

#include <stride/sim/engine.hpp>

#include <limits>
#include <string>
#include <vector>

namespace stride::sim::detail {

class ObstacleTracker {
 public:
  explicit ObstacleTracker(const std::vector<SimGeometry>& obstacles);
  bool any() const { return !shapes_.empty(); }
  /// Measures at the engine's current state (the one this cycle's command is computed for), at t [s]. At
  /// the first cycle, warns when an obstacle intersects the robot: the collision rows start violated.
  void cycle(double t, const Engine& engine);
  double now() const { return now_; }  ///< this cycle's distance [m] (+∞ without obstacles)
  double min() const { return min_; }  ///< smallest over the run [m]
  double minTime() const { return min_time_; }
  const std::string& minLink() const { return min_link_; }
  /// At the first cycle: the distance [m] and its link (+∞ and "" before it, or without obstacles).
  double start() const { return start_; }
  const std::string& startLink() const { return start_link_; }
  const std::vector<geometry::Shape>& shapes() const { return shapes_; }

 private:
  std::vector<geometry::Shape> shapes_;
  std::vector<SimGeometry> robot_;
  std::string link_;
  double now_ = std::numeric_limits<double>::infinity(), min_ = std::numeric_limits<double>::infinity(), min_time_ = -1;
  std::string min_link_;
  double start_ = std::numeric_limits<double>::infinity();
  std::string start_link_;
};

}  // namespace stride::sim::detail
