// Exact primitive distances against brute-force sampling: for random poses of each pair of kinds, the
// distance is ≤ the smallest sampled one (samples are feasible points) and ≥ it minus the sampling
// resolution; witness points lie on the surfaces and point_b − point_a = d · normal.
#include <stride/geometry/distance.hpp>
#include <stride/geometry/shape_text.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace stride::geometry;
using Eigen::Vector3d;

std::mt19937 rng(7);
double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
Vector3d randomPoint(double s) { return Vector3d(uniform(-s, s), uniform(-s, s), uniform(-s, s)); }

Shape randomShape(ShapeKind kind) {
  Shape s;
  s.kind = kind;
  switch (kind) {
    case ShapeKind::Sphere: s.sphere = {randomPoint(0.3), uniform(0.02, 0.12)}; break;
    case ShapeKind::Capsule: {
      const Vector3d c = randomPoint(0.3);
      s.capsule = {c, c + randomPoint(0.2), uniform(0.0, 0.08)};
      break;
    }
    case ShapeKind::Box: {
      s.box.pose.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
      s.box.pose.translation() = randomPoint(0.3);
      s.box.half = Vector3d(uniform(0.02, 0.15), uniform(0.02, 0.15), uniform(0.02, 0.15));
      break;
    }
  }
  return s;
}

/// Independent signed distance of a point to a box (no clamping code shared with the library):
/// q = |u| − h, sd = ‖max(q, 0)‖ + min(max_k q_k, 0).
double boxSd(const Box& b, const Vector3d& x) {
  const Vector3d u = b.pose.linear().transpose() * (x - b.pose.translation());
  const Vector3d q = u.cwiseAbs() - b.half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

/// Sampled core (centre, segment points, or box surface grid) of a shape with the radius to subtract,
/// and the resolution: every point of the core is within `resolution` of a sample.
struct Samples {
  std::vector<Vector3d> points;
  double radius = 0.0;
  double resolution = 0.0;
};

Samples sample(const Shape& s) {
  Samples out;
  switch (s.kind) {
    case ShapeKind::Sphere:
      out.points.push_back(s.sphere.center);
      out.radius = s.sphere.radius;
      break;
    case ShapeKind::Capsule: {
      const int n = 4000;
      for (int i = 0; i <= n; ++i) out.points.push_back(s.capsule.a + (double(i) / n) * (s.capsule.b - s.capsule.a));
      out.radius = s.capsule.radius;
      out.resolution = 0.5 * (s.capsule.b - s.capsule.a).norm() / n;
      break;
    }
    case ShapeKind::Box: {
      const int n = 60;
      double step = 0.0;
      for (int k = 0; k < 3; ++k)
        for (int sign = -1; sign <= 1; sign += 2) {
          const int i = (k + 1) % 3, j = (k + 2) % 3;
          for (int a = 0; a <= n; ++a)
            for (int b = 0; b <= n; ++b) {
              Vector3d u;
              u[k] = sign * s.box.half[k];
              u[i] = s.box.half[i] * (2.0 * a / n - 1.0);
              u[j] = s.box.half[j] * (2.0 * b / n - 1.0);
              out.points.push_back(s.box.pose * u);
            }
          step = std::max(step, std::hypot(2 * s.box.half[i] / n, 2 * s.box.half[j] / n));
        }
      out.resolution = 0.5 * step;
      break;
    }
  }
  return out;
}

/// Brute-force signed distance of B to the sampled core of A: min over samples x of sd_B(x) − r_A, with
/// sd_B sampled too for capsules (a segment of 4000 points) and exact (independent formula) for boxes.
double bruteForce(const Shape& a, const Shape& b, double& resolution) {
  const Samples sa = sample(a);
  Samples sb = sample(b);
  resolution = sa.resolution + (b.kind == ShapeKind::Box ? 0.0 : sb.resolution);
  double best = std::numeric_limits<double>::infinity();
  for (const Vector3d& x : sa.points) {
    double sd;
    if (b.kind == ShapeKind::Box) {
      sd = boxSd(b.box, x);
    } else {
      sd = std::numeric_limits<double>::infinity();
      for (const Vector3d& y : sb.points) sd = std::min(sd, (x - y).norm());
      sd -= sb.radius;
    }
    best = std::min(best, sd - sa.radius);
  }
  return best;
}

void checkPair(ShapeKind ka, ShapeKind kb, int trials) {
  int separated = 0, penetrating = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const Shape a = randomShape(ka), b = randomShape(kb);
    const Distance d = distance(a, b);
    SCOPED_TRACE(std::string(toString(ka)) + "-" + toString(kb) + " trial " + std::to_string(trial) + ": A = " +
                 formatShape(a) + ", B = " + formatShape(b) + ", d = " + std::to_string(d.distance));
    EXPECT_NEAR(d.normal.norm(), 1.0, 1e-12);
    EXPECT_LT((d.point_b - d.point_a - d.distance * d.normal).norm(), 1e-9);
    const bool box_box = ka == ShapeKind::Box && kb == ShapeKind::Box;
    const bool with_box = ka == ShapeKind::Box || kb == ShapeKind::Box;
    if (d.distance > 0.0 || !with_box) {
      // Witness points on the surfaces (with a box and penetrating, the capsule's witness is the deepest
      // core point moved by r along the face normal, not necessarily on the capsule's surface).
      EXPECT_NEAR(signedDistance(a, d.point_a), 0.0, 1e-9);
      EXPECT_NEAR(signedDistance(b, d.point_b), 0.0, 1e-9);
    }
    if (box_box && d.distance <= 0.0) {
      // Overlapping boxes: the value is only ≤ 0; some sample of A is then inside B or of B inside A.
      double ra, rb;
      EXPECT_LE(std::min(bruteForce(a, b, ra), bruteForce(b, a, rb)), ra + rb + 1e-9);
      ++penetrating;
      continue;
    }
    // The sampled minimum is attained at feasible points: the exact distance cannot exceed it. When
    // both are positive, A's and B's roles are symmetric; the brute force samples the coarser side.
    double resolution = 0.0;
    const double brute = ka == ShapeKind::Box && kb != ShapeKind::Box ? bruteForce(b, a, resolution) : bruteForce(a, b, resolution);
    if (d.distance > 0.0 || ka != ShapeKind::Box) {
      EXPECT_LE(d.distance, brute + 1e-9);
      EXPECT_GE(d.distance, brute - resolution - 1e-9);
    }
    (d.distance > 0 ? separated : penetrating)++;
  }
  EXPECT_GT(separated, trials / 10) << "too few separated cases";
}

TEST(GeometryDistance, SphereSphere) { checkPair(ShapeKind::Sphere, ShapeKind::Sphere, 200); }
TEST(GeometryDistance, SphereCapsule) { checkPair(ShapeKind::Sphere, ShapeKind::Capsule, 100); }
TEST(GeometryDistance, CapsuleSphere) { checkPair(ShapeKind::Capsule, ShapeKind::Sphere, 100); }
TEST(GeometryDistance, CapsuleCapsule) { checkPair(ShapeKind::Capsule, ShapeKind::Capsule, 30); }
TEST(GeometryDistance, SphereBox) { checkPair(ShapeKind::Sphere, ShapeKind::Box, 200); }
TEST(GeometryDistance, CapsuleBox) { checkPair(ShapeKind::Capsule, ShapeKind::Box, 100); }
TEST(GeometryDistance, BoxCapsule) { checkPair(ShapeKind::Box, ShapeKind::Capsule, 20); }
TEST(GeometryDistance, BoxBox) { checkPair(ShapeKind::Box, ShapeKind::Box, 40); }

TEST(GeometryDistance, ClosedForms) {
  // Two parallel capsules 0.5 apart, radii 0.1 and 0.05: d = 0.35 along +y.
  const Capsule a{Vector3d(0, 0, 0), Vector3d(1, 0, 0), 0.1}, b{Vector3d(0.2, 0.5, 0), Vector3d(2, 0.5, 0), 0.05};
  const Distance d = distance(a, b);
  EXPECT_NEAR(d.distance, 0.35, 1e-15);
  EXPECT_LT((d.normal - Vector3d::UnitY()).norm(), 1e-15);
  // A point above a box's edge: distance to the edge.
  Box box;
  box.half = Vector3d(0.5, 0.5, 0.5);
  const Distance e = distance(Sphere{Vector3d(1.0, 0.0, 1.0), 0.1}, box);
  EXPECT_NEAR(e.distance, std::sqrt(0.5) - 0.1, 1e-15);
  // A capsule crossing a box: the depth of its deepest core point minus the radius.
  const Distance f = distance(Capsule{Vector3d(-2, 0.1, 0), Vector3d(2, 0.1, 0), 0.05}, box);
  EXPECT_NEAR(f.distance, -0.4 - 0.05, 1e-12);
}

TEST(GeometryShapeText, ParsesAndReportsErrors) {
  const auto shapes = parseShapes("A sphere 0 0 0 0.1; B capsule 0 0 0 0 0 1 0.05\nC box 0 0 0 0 0 1.5707963267948966 1 2 3", true);
  ASSERT_EQ(shapes.size(), 3u);
  EXPECT_EQ(shapes[2].link, "C");
  EXPECT_NEAR(shapes[2].shape.box.half.y(), 1.0, 1e-15);
  const auto round = parseShapes(formatShape(shapes[2].shape), false);
  EXPECT_LT((round[0].shape.box.pose.matrix() - shapes[2].shape.box.pose.matrix()).norm(), 1e-12);
  auto message = [](const char* text) {
    try {
      parseShapes(text, false);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("sphere 0 0 0 0.1; sphere 0 0 0 -1"), "entry 2 ('sphere 0 0 0 -1'): sphere radius must be > 0");
  EXPECT_EQ(message("box 0 0 0 0 0 0 1 1"), "entry 1 ('box 0 0 0 0 0 0 1 1'): box needs 9 numbers (cx cy cz roll pitch yaw sx sy sz), got 8");
  EXPECT_EQ(message("cone 1 2"), "entry 1 ('cone 1 2'): unknown shape kind 'cone'; expected sphere, capsule or box");
  EXPECT_EQ(message("capsule 0 0 0 0 0 x 0.1"), "entry 1 ('capsule 0 0 0 0 0 x 0.1'): 'x' is not a finite number");
}

}  // namespace
