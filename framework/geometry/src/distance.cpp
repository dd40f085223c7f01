// Exact signed distances between spheres, capsules and boxes (see distance.hpp for the methods).
#include <stride/geometry/distance.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace stride::geometry {
namespace {

using Eigen::Vector3d;

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

/// A unit vector perpendicular to d (d ≠ 0), else +z: the normal when two cores touch.
Vector3d perpendicularOr(const Vector3d& d) {
  if (d.squaredNorm() < 1e-24) return Vector3d::UnitZ();
  const Vector3d other = std::abs(d.x()) < 0.9 * d.norm() ? Vector3d::UnitX() : Vector3d::UnitY();
  return d.cross(other).normalized();
}

/// Distance between two cores (points) P ∈ A and Q ∈ B inflated by the radii; `axis` resolves P = Q.
Distance fromCores(const Vector3d& P, double ra, const Vector3d& Q, double rb, const Vector3d& axis) {
  Distance out;
  const Vector3d diff = Q - P;
  const double len = diff.norm();
  out.normal = len > 1e-12 ? Vector3d(diff / len) : perpendicularOr(axis);
  out.distance = len - ra - rb;
  out.point_a = P + ra * out.normal;
  out.point_b = Q - rb * out.normal;
  return out;
}

Distance flipped(const Distance& d) {
  Distance out;
  out.distance = d.distance;
  out.normal = -d.normal;
  out.point_a = d.point_b;
  out.point_b = d.point_a;
  return out;
}

/// The 12 edges of a box as segments: its 8 vertices (bit k of the index = sign along axis k), each edge
/// joining two vertices that differ in one bit.
template <class F>
void forEachEdge(const Box& box, F&& f) {
  std::array<Vector3d, 8> v;
  for (int i = 0; i < 8; ++i) {
    const Vector3d u((i & 1 ? 1 : -1) * box.half.x(), (i & 2 ? 1 : -1) * box.half.y(), (i & 4 ? 1 : -1) * box.half.z());
    v[static_cast<std::size_t>(i)] = box.pose * u;
  }
  for (int i = 0; i < 8; ++i)
    for (int k = 0; k < 3; ++k)
      if (!(i & (1 << k))) f(v[static_cast<std::size_t>(i)], v[static_cast<std::size_t>(i | (1 << k))]);
}

/// Segment [p0, p1] (radius r) meeting a box: golden-section minimisation of the convex function
/// t ↦ signed distance of p0 + t (p1 − p0) to the box (the depth of the deepest segment point).
Distance segmentInBox(const Vector3d& p0, const Vector3d& p1, double r, const Box& box) {
  const Vector3d d = p1 - p0;
  Vector3d closest, normal;
  auto f = [&](double t) { return pointBoxDistance(p0 + t * d, box, closest, normal); };
  constexpr double kInvPhi = 0.6180339887498949;  // 1/φ
  double lo = 0.0, hi = 1.0;
  double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  // 0.618^80 ≈ 2e-17: the bracket is below rounding of t ∈ [0, 1] well before the loop ends.
  for (int k = 0; k < 80 && hi - lo > 1e-16; ++k) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = f(x2);
    }
  }
  // The minimiser of a convex function on [0, 1]: the bracket's centre, or an end point when better
  // (the bracket never reaches exactly 0 or 1).
  double best_t = 0.5 * (lo + hi);
  double best = f(best_t);
  for (double t : {0.0, 1.0}) {
    const double v = f(t);
    if (v < best) {
      best = v;
      best_t = t;
    }
  }
  const Vector3d P = p0 + best_t * d;
  const double dc = pointBoxDistance(P, box, closest, normal);
  Distance out;
  out.distance = dc - r;
  out.normal = -normal;  // from the segment toward the box
  out.point_a = P - r * normal;
  out.point_b = closest;
  return out;
}


/// Does the segment [p0, p1] meet the box (closed)? Clipping of the segment by the three slabs.
bool segmentMeetsBox(const Vector3d& p0, const Vector3d& p1, const Box& box) {
  const Eigen::Matrix3d Rt = box.pose.linear().transpose();
  const Vector3d u0 = Rt * (p0 - box.pose.translation()), du = Rt * (p1 - p0);
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(du[k]) < 1e-300) {
      if (std::abs(u0[k]) > box.half[k]) return false;
      continue;
    }
    double t1 = (-box.half[k] - u0[k]) / du[k], t2 = (box.half[k] - u0[k]) / du[k];
    if (t1 > t2) std::swap(t1, t2);
    lo = std::max(lo, t1);
    hi = std::min(hi, t2);
    if (lo > hi) return false;
  }
  return true;
}

/// Segment [p0, p1] (radius r) against a box. Apart: the closest pair is an end point against the box or
/// the segment against one of the 12 edges (a segment passing over a face crosses an edge of it in
/// projection, at the same height), so the least of these 14 closed forms is exact. Meeting: segmentInBox.
Distance segmentBox(const Vector3d& p0, const Vector3d& p1, double r, const Box& box) {
  Vector3d closest, normal;
  Distance out;
  auto fromEnd = [&](const Vector3d& x) {
    const double dc = pointBoxDistance(x, box, closest, normal);
    out.distance = dc - r;
    out.normal = -normal;
    out.point_a = x - r * normal;
    out.point_b = closest;
  };
  if ((p1 - p0).squaredNorm() == 0.0) {
    fromEnd(p0);
    return out;
  }
  if (segmentMeetsBox(p0, p1, box)) return segmentInBox(p0, p1, r, box);
  fromEnd(p0);
  const Distance at_p0 = out;
  fromEnd(p1);
  if (at_p0.distance <= out.distance) out = at_p0;
  forEachEdge(box, [&](const Vector3d& e0, const Vector3d& e1) {
    double s, t;
    closestSegmentParameters(p0, p1, e0, e1, s, t);
    const Vector3d P = p0 + s * (p1 - p0), Q = e0 + t * (e1 - e0);
    const double len = (Q - P).norm();
    if (len - r < out.distance && len > 0.0) {
      out.normal = (Q - P) / len;
      out.distance = len - r;
      out.point_a = P + r * out.normal;
      out.point_b = Q;
    }
  });
  return out;
}

}  // namespace

void closestSegmentParameters(const Vector3d& p0, const Vector3d& p1, const Vector3d& q0, const Vector3d& q1,
                              double& s, double& t) {
  // Minimise ‖r + s d1 − t d2‖², r = p0 − q0: normal equations [a −b; −b e] [s; t] = [−c; f], clamped.
  const Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kTiny = 1e-24;
  if (a <= kTiny && e <= kTiny) {
    s = t = 0.0;
    return;
  }
  if (a <= kTiny) {
    s = 0.0;
    t = clamp01(f / e);
    return;
  }
  const double c = d1.dot(r);
  if (e <= kTiny) {
    t = 0.0;
    s = clamp01(-c / a);
    return;
  }
  const double b = d1.dot(d2);
  const double denom = a * e - b * b;  // ≥ 0; 0 for parallel segments
  s = denom > 1e-14 * a * e ? clamp01((b * f - c * e) / denom) : 0.0;
  // Best t for this s, then the best s for a clamped t (the minimiser of a convex quadratic on the square
  // lies on the boundary line found this way).
  t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = clamp01(-c / a);
  } else if (t > 1.0) {
    t = 1.0;
    s = clamp01((b - c) / a);
  }
}

double pointBoxDistance(const Vector3d& x, const Box& box, Vector3d& closest, Vector3d& normal) {
  const Eigen::Matrix3d& R = box.pose.linear();
  const Vector3d u = R.transpose() * (x - box.pose.translation());
  const Vector3d q = u.cwiseMax(-box.half).cwiseMin(box.half);
  const Vector3d diff = u - q;
  const double out = diff.norm();
  if (out > 0.0) {
    closest = box.pose * q;
    normal = R * (diff / out);
    return out;
  }
  // Inside: the nearest face.
  int k = 0;
  double depth = box.half[0] - std::abs(u[0]);
  for (int i = 1; i < 3; ++i) {
    const double di = box.half[i] - std::abs(u[i]);
    if (di < depth) {
      depth = di;
      k = i;
    }
  }
  const double sign = u[k] >= 0.0 ? 1.0 : -1.0;
  Vector3d on = u;
  on[k] = sign * box.half[k];
  closest = box.pose * on;
  normal = sign * R.col(k);
  return -depth;
}

Distance distance(const Sphere& a, const Sphere& b) {
  return fromCores(a.center, a.radius, b.center, b.radius, Vector3d::Zero());
}

Distance distance(const Sphere& a, const Capsule& b) {
  double s, t;
  closestSegmentParameters(a.center, a.center, b.a, b.b, s, t);
  return fromCores(a.center, a.radius, b.a + t * (b.b - b.a), b.radius, b.b - b.a);
}

Distance distance(const Capsule& a, const Sphere& b) { return flipped(distance(b, a)); }

Distance distance(const Capsule& a, const Capsule& b) {
  double s, t;
  closestSegmentParameters(a.a, a.b, b.a, b.b, s, t);
  const Vector3d da = a.b - a.a;
  return fromCores(a.a + s * da, a.radius, b.a + t * (b.b - b.a), b.radius, da.squaredNorm() > 0 ? da : Vector3d(b.b - b.a));
}

Distance distance(const Sphere& a, const Box& b) { return segmentBox(a.center, a.center, a.radius, b); }
Distance distance(const Box& a, const Sphere& b) { return flipped(distance(b, a)); }
Distance distance(const Capsule& a, const Box& b) { return segmentBox(a.a, a.b, a.radius, b); }
Distance distance(const Box& a, const Capsule& b) { return flipped(distance(b, a)); }

Distance distance(const Box& a, const Box& b) {
  Distance best;
  best.distance = std::numeric_limits<double>::infinity();
  forEachEdge(a, [&](const Vector3d& p0, const Vector3d& p1) {
    const Distance d = segmentBox(p0, p1, 0.0, b);
    if (d.distance < best.distance) best = d;
  });
  forEachEdge(b, [&](const Vector3d& p0, const Vector3d& p1) {
    const Distance d = segmentBox(p0, p1, 0.0, a);
    if (d.distance < best.distance) best = flipped(d);
  });
  return best;
}

Distance distance(const Shape& a, const Shape& b) {
  switch (a.kind) {
    case ShapeKind::Sphere:
      switch (b.kind) {
        case ShapeKind::Sphere: return distance(a.sphere, b.sphere);
        case ShapeKind::Capsule: return distance(a.sphere, b.capsule);
        case ShapeKind::Box: return distance(a.sphere, b.box);
      }
      break;
    case ShapeKind::Capsule:
      switch (b.kind) {
        case ShapeKind::Sphere: return distance(a.capsule, b.sphere);
        case ShapeKind::Capsule: return distance(a.capsule, b.capsule);
        case ShapeKind::Box: return distance(a.capsule, b.box);
      }
      break;
    case ShapeKind::Box:
      switch (b.kind) {
        case ShapeKind::Sphere: return distance(a.box, b.sphere);
        case ShapeKind::Capsule: return distance(a.box, b.capsule);
        case ShapeKind::Box: return distance(a.box, b.box);
      }
      break;
  }
  return {};
}

double signedDistance(const Shape& s, const Vector3d& x) {
  switch (s.kind) {
    case ShapeKind::Sphere: return (x - s.sphere.center).norm() - s.sphere.radius;
    case ShapeKind::Capsule: {
      double u, t;
      closestSegmentParameters(x, x, s.capsule.a, s.capsule.b, u, t);
      return (x - (s.capsule.a + t * (s.capsule.b - s.capsule.a))).norm() - s.capsule.radius;
    }
    case ShapeKind::Box: {
      Vector3d c, n;
      return pointBoxDistance(x, s.box, c, n);
    }
  }
  return 0.0;
}

}  // namespace stride::geometry
