#pragma once
/// \file
/// Exact signed distances between primitive shapes, with witness points and the separating normal.
///
/// Convention for every `distance(A, B)`: `distance` is the signed distance (> 0 separated, < 0
/// penetrating), `normal` the unit vector from A toward B along which the distance is measured,
/// `point_a` on the surface of A and `point_b` on the surface of B, with
///     point_b − point_a = distance · normal.
/// Moving B by δ along `normal` increases the distance by δ (to first order); for body-fixed witness
/// points this gives ḋ = normalᵀ (v_b − v_a) (envelope theorem: the witness points' own motion on the
/// surfaces does not change d to first order).
///
/// Methods (all closed forms except one 1-D convex minimisation):
///  - sphere–sphere, sphere–capsule, capsule–capsule: closest points between two segments (clamped
///    normal equations, exact in floating point up to rounding), minus the radii;
///  - sphere–box: the signed distance of the centre to the box (clamping in the box frame), minus the
///    radius;
///  - capsule–box: the signed distance of a point to a box is a convex function of the point, so along
///    the capsule's segment it is a convex function of the parameter t ∈ [0, 1]; it is minimised by a
///    golden-section search to |Δt| < 1e-15 (|Δd| ≤ 1e-15 · segment length), then the radius is
///    subtracted. No iteration limit is reached and nothing depends on a tolerance of the geometry;
///  - box–box: when two convex polytopes are apart, their closest pair involves an edge of one of them
///    (vertex–face, edge–edge), and when they overlap an edge of one meets the other; so the minimum of
///    the 24 edge–box signed distances is the exact distance when apart and ≤ 0 when overlapping (then
///    it is the depth of the deepest edge point, not the penetration depth).
/// Degenerate normals (coincident centres, a point on a segment) are resolved deterministically
/// (a direction perpendicular to the segment, else +z). Allocation-free.

#include <stride/geometry/shapes.hpp>

namespace stride::geometry {

/// Result of a distance query between shape A and shape B (see the file comment).
struct Distance {
  double distance = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< unit, from A toward B
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();   ///< witness on A's surface
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();   ///< witness on B's surface
};

/// Closest points of the segments [p0, p1] and [q0, q1]: parameters s, t ∈ [0, 1] minimising
/// ‖(p0 + s (p1 − p0)) − (q0 + t (q1 − q0))‖. Parallel and point-like segments give one of the minimisers.
void closestSegmentParameters(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                              const Eigen::Vector3d& q1, double& s, double& t);

/// Signed distance of point x to the box (negative inside), the closest point of the box surface and the
/// outward unit normal at it (x = closest + distance · normal).
double pointBoxDistance(const Eigen::Vector3d& x, const Box& box, Eigen::Vector3d& closest, Eigen::Vector3d& normal);

Distance distance(const Sphere& a, const Sphere& b);
Distance distance(const Sphere& a, const Capsule& b);
Distance distance(const Capsule& a, const Sphere& b);
Distance distance(const Capsule& a, const Capsule& b);
Distance distance(const Sphere& a, const Box& b);
Distance distance(const Box& a, const Sphere& b);
Distance distance(const Capsule& a, const Box& b);
Distance distance(const Box& a, const Capsule& b);
Distance distance(const Box& a, const Box& b);
/// Any two shapes (dispatch on the kinds).
Distance distance(const Shape& a, const Shape& b);

/// Signed distance of point x to shape s (negative inside; exact for every kind).
double signedDistance(const Shape& s, const Eigen::Vector3d& x);

}  // namespace stride::geometry
