#pragma once
/// \file
/// Geometry of an OdeWorld as plain values: the robot's collision geometries at their current poses and
/// the static obstacles of the environment.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace stride::sim {

/// One geometry, world frame.
struct SimGeometry {
  enum class Kind { Sphere, Box, Cylinder, Capsule };
  Kind kind = Kind::Sphere;
  /// sphere: (r, ·, ·); box: full edge lengths (x, y, z); cylinder and capsule: (r, length of the axis
  /// segment, ·), the axis along the pose's z (a capsule is that segment swept by r) [m].
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  /// Centre and orientation [m].
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  /// The URDF link it belongs to (robot geometries), empty for obstacles.
  std::string link;
  /// A foot contact point of the robot description (robot geometries).
  bool contact_point = false;
};

}  // namespace stride::sim
