#pragma once
/// \file
/// Primitive convex shapes: spheres, capsules (segments swept by a sphere) and boxes. All coordinates in
/// one frame (the world, or a link frame before placement). Units m.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace stride::geometry {

/// Ball of radius `radius` (> 0) about `center`.
struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// Points within `radius` (≥ 0) of the segment [a, b]. radius = 0 is the segment itself.
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// Box of half extents `half` (each > 0) about the origin of `pose` (rotation R, centre c): the points
/// c + R u with |u_k| ≤ half_k.
struct Box {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
};

/// Kinds of shapes.
enum class ShapeKind { Sphere, Capsule, Box };

/// "sphere", "capsule" or "box".
const char* toString(ShapeKind kind);

/// One shape of any kind (a tagged value; only the member of `kind` is meaningful).
struct Shape {
  ShapeKind kind = ShapeKind::Sphere;
  Sphere sphere;
  Capsule capsule;
  Box box;
};

/// `shape` expressed in another frame: every point x becomes T x.
Shape transformed(const Shape& shape, const Eigen::Isometry3d& T);

}  // namespace stride::geometry
