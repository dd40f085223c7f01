/// \file
/// The kinematics most terms are made of, on top of RobotTerm::frame(): two frames' relative position and
/// distance at the acceleration level, and the bounds that drive a quantity into a band with a PD. Everything
/// is fixed-size or an Eigen expression on the robot's data: nothing allocates, and the rows are written by
/// the term (rows.A(qdd()) = …), so the checked blocks of rows.hpp still check every size.
///
/// Notation: for a quantity x(q) of the robot, ẍ = J q̈ + J̇ q̇; "bias" is J̇ q̇ (the acceleration at q̈ = 0).
///
/// \code
///   // Keep the hands 0.2–0.6 m apart: one row J q̈ ∈ [lb, ub].
///   const FramePair pair{frame(left_), frame(right_)};
///   const PointDistance d = pointDistance(pair, state().v);
///   rows.A(qdd()) = d.jacobian(pair);
///   const BandBounds band = bandBounds(d.distance, d.rate, d.bias, 0.2, 0.6, *kp_, *kd_);
///   rows.lb()(0) = band.lower;
///   rows.ub()(0) = band.upper;
/// \endcode
#pragma once

#include <stride/core/robot_term.hpp>

#include <Eigen/Core>

#include <cmath>
#include <limits>

namespace stride::core {

/// Frame a's origin relative to frame b's, in world axes: d = p_a − p_b.
struct FramePair {
  FrameKinematics a, b;

  /// d (3) [m].
  Eigen::Vector3d position() const { return a.position - b.position; }
  /// ∂ḋ/∂v = J_a,lin − J_b,lin (3 × nv), an expression on the robot's data (assign it to a row block).
  auto jacobian() const { return a.jacobian.topRows<3>() - b.jacobian.topRows<3>(); }
  /// J̇_d q̇ = bias_a,lin − bias_b,lin (3): d̈ = jacobian() q̈ + bias().
  Eigen::Vector3d bias() const { return a.bias.head<3>() - b.bias.head<3>(); }
  /// ḋ = jacobian() v (3) [m/s].
  template <class V>
  Eigen::Vector3d velocity(const Eigen::MatrixBase<V>& v) const {
    return a.jacobian.topRows<3>() * v - b.jacobian.topRows<3>() * v;
  }
};

/// The distance δ = |d| of a frame pair, its rate and acceleration terms: δ̈ = nᵀ (J_d q̈) + bias, with
/// n = d / δ and bias = nᵀ J̇_d q̇ + (|ḋ|² − δ̇²) / δ (the second term is the centripetal part of |d|).
struct PointDistance {
  double distance = 0.0;                               ///< δ [m]
  double rate = 0.0;                                   ///< δ̇ = nᵀ ḋ [m/s]
  double bias = 0.0;                                   ///< J̇_δ q̇ [m/s²]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();   ///< n = d / δ (x when δ = 0: the distance has no gradient)

  /// ∂δ̇/∂v = nᵀ J_d (1 × nv), an expression on the robot's data (coefficient-wise: a general product would
  /// first copy J_d to the heap).
  auto jacobian(const FramePair& pair) const { return normal.transpose().lazyProduct(pair.jacobian()); }
};

/// The distance of `pair` at velocity `v` (nv). Below 1e-12 m the direction is undefined: normal = x and the
/// centripetal term is left out (a term should keep its frames apart before that).
template <class V>
PointDistance pointDistance(const FramePair& pair, const Eigen::MatrixBase<V>& v) {
  PointDistance out;
  const Eigen::Vector3d d = pair.position();
  const Eigen::Vector3d d_dot = pair.velocity(v);
  out.distance = d.norm();
  if (out.distance > 1e-12) out.normal = d / out.distance;
  out.rate = out.normal.dot(d_dot);
  out.bias = out.normal.dot(pair.bias());
  if (out.distance > 1e-12) out.bias += (d_dot.squaredNorm() - out.rate * out.rate) / out.distance;
  return out;
}

/// Bounds of the row J q̈ (with ẍ = J q̈ + bias) that keep x in [lower, upper] with stiffness kp and
/// damping kd: ẍ lies between the PD accelerations toward the two edges,
///   lower_bound = kp (lower − x) − kd ẋ − bias,   upper_bound = kp (upper − x) − kd ẋ − bias,
/// so inside the band (at low speed) no acceleration is demanded, outside it the nearer edge's PD pulls x in,
/// and an edge approached too fast is braked by its PD: once in, x stays in (tests/core/test_frame_rows.cpp
/// runs the loop). A side at ±∞ stays ±∞ (a one-sided band). Requires lower ≤ upper.
struct BandBounds {
  double lower, upper;
};

inline BandBounds bandBounds(double x, double x_dot, double bias, double lower, double upper, double kp, double kd) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double common = -kd * x_dot - bias;
  return {std::isfinite(lower) ? kp * (lower - x) + common : -inf,
          std::isfinite(upper) ? kp * (upper - x) + common : inf};
}

}  // namespace stride::core
