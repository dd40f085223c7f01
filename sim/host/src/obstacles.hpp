#pragma once
// Static obstacles of a scenario: their text form for the controller, and the distance between the robot's
// simulated collision geometry and the obstacles (what the host reports as min_obstacle_distance_m).

#include <stride/geometry/shapes.hpp>
#include <stride/sim/ode_geometry.hpp>

#include <string>
#include <vector>

namespace stride::sim {

/// The capsule of segment a–b swept by `radius` as a SimGeometry (axis z from a to b).
SimGeometry capsuleGeometry(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);

/// A SimGeometry as a collision shape. A cylinder becomes the capsule of the same axis and radius, which
/// contains it: its distance to anything is ≤ the cylinder's (a conservative measure).
geometry::Shape toShape(const SimGeometry& g);

/// The obstacles in the text form of stride/geometry/shape_text.hpp (what the collision plugin's `obstacles`
/// parameter reads).
std::string obstaclesText(const std::vector<SimGeometry>& obstacles);

/// `{"kind": "sphere", "center": [..], "radius": r}`, `{"kind": "capsule", "a": [..], "b": [..], "radius": r}` or
/// `{"kind": "box", "center": [..], "size": [..], "yaw": ψ}` (for the figures; world frame, m, rad).
std::string obstacleJson(const geometry::Shape& s);

/// Smallest signed distance between the robot geometries and the obstacles [m] (+∞ without obstacles);
/// `link` gets the robot link of the closest pair. Exact for spheres, boxes and capsules
/// (stride/geometry), conservative for cylinders (see toShape).
double robotObstacleDistance(const std::vector<SimGeometry>& robot, const std::vector<geometry::Shape>& obstacles,
                             std::string& link);

}  // namespace stride::sim
