#pragma once
// Sole rectangles of the robot description and the support polygon they span.
#include <stride/core/robot_description.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace stride::sim::detail {

/// Extents of a sole in its frame (x forward, y left) [m].
struct SoleRectangle {
  std::string frame;
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  bool known = false;
};

/// The <contacts><surface frame><rectangle/> of the robot description, for the given frames (frames no
/// surface is on stay known = false).
std::vector<SoleRectangle> soleRectangles(const core::RobotDescription& description, const std::vector<std::string>& frames);

/// Convex hull (counter-clockwise) of points; `hull` is overwritten.
void convexHull(std::vector<Eigen::Vector2d>& points, std::vector<Eigen::Vector2d>& hull);
/// Point inside (or on, within `margin` m) a counter-clockwise convex polygon.
bool insideConvex(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p, double margin);
/// Euclidean distance from p to a counter-clockwise convex polygon: 0 inside or on it [m]; +inf for an
/// empty polygon.
double distanceOutsideConvex(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p);

}  // namespace stride::sim::detail
