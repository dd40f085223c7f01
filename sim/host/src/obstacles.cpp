// Static obstacles of a scenario (see obstacles.hpp).
#include "obstacles.hpp"

#include <stride/geometry/distance.hpp>
#include <stride/geometry/shape_text.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

namespace stride::sim {

SimGeometry capsuleGeometry(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  SimGeometry g;
  g.kind = SimGeometry::Kind::Capsule;
  const Eigen::Vector3d axis = b - a;
  g.size = Eigen::Vector3d(radius, axis.norm(), 0.0);
  g.pose.translation() = 0.5 * (a + b);
  g.pose.linear() = axis.norm() > 0 ? Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix()
                                    : Eigen::Matrix3d::Identity();
  return g;
}

geometry::Shape toShape(const SimGeometry& g) {
  geometry::Shape s;
  switch (g.kind) {
    case SimGeometry::Kind::Sphere:
      s.kind = geometry::ShapeKind::Sphere;
      s.sphere = {g.pose.translation(), g.size.x()};
      break;
    case SimGeometry::Kind::Box:
      s.kind = geometry::ShapeKind::Box;
      s.box = {g.pose, 0.5 * g.size};
      break;
    case SimGeometry::Kind::Cylinder:
    case SimGeometry::Kind::Capsule: {
      s.kind = geometry::ShapeKind::Capsule;
      const Eigen::Vector3d half = 0.5 * g.size.y() * g.pose.linear().col(2);
      s.capsule = {g.pose.translation() - half, g.pose.translation() + half, g.size.x()};
      break;
    }
  }
  return s;
}

std::string obstaclesText(const std::vector<SimGeometry>& obstacles) {
  std::string text;
  for (const auto& o : obstacles) text += (text.empty() ? "" : "; ") + geometry::formatShape(toShape(o));
  return text;
}

std::string obstacleJson(const geometry::Shape& s) {
  auto v3 = [](const Eigen::Vector3d& v) {
    char b[128];
    std::snprintf(b, sizeof b, "[%.9g, %.9g, %.9g]", v.x(), v.y(), v.z());
    return std::string(b);
  };
  auto num = [](double x) {
    char b[64];
    std::snprintf(b, sizeof b, "%.9g", x);
    return std::string(b);
  };
  switch (s.kind) {
    case geometry::ShapeKind::Sphere:
      return "{\"kind\": \"sphere\", \"center\": " + v3(s.sphere.center) + ", \"radius\": " + num(s.sphere.radius) + "}";
    case geometry::ShapeKind::Capsule:
      return "{\"kind\": \"capsule\", \"a\": " + v3(s.capsule.a) + ", \"b\": " + v3(s.capsule.b) +
             ", \"radius\": " + num(s.capsule.radius) + "}";
    case geometry::ShapeKind::Box: {
      const Eigen::Matrix3d& R = s.box.pose.linear();
      return "{\"kind\": \"box\", \"center\": " + v3(s.box.pose.translation()) + ", \"size\": " + v3(2.0 * s.box.half) +
             ", \"yaw\": " + num(std::atan2(R(1, 0), R(0, 0))) + "}";
    }
  }
  return "{}";
}

double robotObstacleDistance(const std::vector<SimGeometry>& robot, const std::vector<geometry::Shape>& obstacles,
                             std::string& link) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& g : robot) {
    const geometry::Shape s = toShape(g);
    for (const auto& o : obstacles) {
      const double d = geometry::distance(s, o).distance;
      if (d < best) {
        best = d;
        link = g.link;
      }
    }
  }
  return best;
}

}  // namespace stride::sim
