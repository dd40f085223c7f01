#include "drift.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stride::sim::detail {

double windowDrift(const std::vector<Eigen::Vector2d>& xy, double window_cycles) {
  if (xy.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t window = std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(window_cycles)), 1, xy.size());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t i = xy.size() - window; i < xy.size(); ++i) mean += xy[i];
  return (mean / static_cast<double>(window) - xy.front()).norm();
}

DriftTracker::DriftTracker(long cycles) {
  base_.reserve(static_cast<std::size_t>(cycles));
  com_.reserve(static_cast<std::size_t>(cycles));
}

void DriftTracker::cycle(const Eigen::Vector2d& base, const Eigen::Vector2d& com) {
  base_.push_back(base);
  com_.push_back(com);
}

}  // namespace stride::sim::detail
