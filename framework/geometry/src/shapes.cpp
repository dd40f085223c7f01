// Names of the shape kinds and the change of frame of a shape (see shapes.hpp).
#include <stride/geometry/shapes.hpp>

namespace stride::geometry {

const char* toString(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Sphere: return "sphere";
    case ShapeKind::Capsule: return "capsule";
    case ShapeKind::Box: return "box";
  }
  return "?";
}

Shape transformed(const Shape& shape, const Eigen::Isometry3d& T) {
  Shape out = shape;
  out.sphere.center = T * shape.sphere.center;
  out.capsule.a = T * shape.capsule.a;
  out.capsule.b = T * shape.capsule.b;
  out.box.pose = T * shape.box.pose;
  return out;
}

}  // namespace stride::geometry
