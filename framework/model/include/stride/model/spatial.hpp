#pragma once
/// \file
/// Fixed-size spatial algebra used by the rigid-body algorithms.
///
/// All spatial vectors here are expressed in world axes about the world origin O ("spatial" coordinates in
/// Featherstone's sense), stored linear part first:
///  - a motion (twist) is m = [v_O; ω], where v_O is the velocity of the body point that coincides with O;
///  - a force (wrench) is f = [f; n_O], n_O being the moment about O.
/// With a single common reference point, inertias of different bodies add directly and no 6×6 transforms
/// are ever formed.

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace stride {

using Vector3 = Eigen::Vector3d;                         ///< 3-vector
using Matrix3 = Eigen::Matrix3d;                         ///< 3×3 matrix (rotations, inertias)
using Vector6 = Eigen::Matrix<double, 6, 1>;             ///< spatial motion or force, [linear; angular]
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;  ///< 6×n Jacobian, rows [linear; angular]
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;  ///< 3×n Jacobian

/// Skew-symmetric matrix [a]× such that [a]× b = a × b.
inline Matrix3 skew(const Vector3& a) {
  Matrix3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

/// Motion cross product m₁ ×ₘ m₂ = [ω₁ × v₂ + v₁ × ω₂; ω₁ × ω₂] (both [linear; angular]).
inline Vector6 crossMotion(const Vector6& m1, const Vector6& m2) {
  Vector6 r;
  r.head<3>() = m1.tail<3>().cross(m2.head<3>()) + m1.head<3>().cross(m2.tail<3>());
  r.tail<3>() = m1.tail<3>().cross(m2.tail<3>());
  return r;
}

/// Force cross product m ×* f = [ω × f; ω × n + v × f] for a motion m = [v; ω] and a force f = [f; n].
inline Vector6 crossForce(const Vector6& m, const Vector6& f) {
  Vector6 r;
  r.head<3>() = m.tail<3>().cross(f.head<3>());
  r.tail<3>() = m.tail<3>().cross(f.tail<3>()) + m.head<3>().cross(f.head<3>());
  return r;
}

/// Spatial inertia about the world origin in world axes, stored as (m, h = m c, I_O) — 10 numbers instead of
/// a 6×6 matrix:
///   Y = [ m I₃    −[h]× ]
///       [ [h]×     I_O  ],   I_O = I_c + m [c]×ᵀ[c]×   (I_c: rotational inertia about the centre of mass c).
/// Inertias about the same point add: (Y₁ + Y₂) is the inertia of the union of the two bodies.
struct SpatialInertia {
  double mass = 0.0;                       ///< m (kg)
  Vector3 first_moment = Vector3::Zero();  ///< h = m c (kg·m), c = world position of the centre of mass
  Matrix3 rotational = Matrix3::Zero();    ///< I_O (kg·m²), rotational inertia about the world origin

  /// Y m = [m v − h × ω; h × v + I_O ω]: the spatial momentum of the motion m = [v; ω].
  Vector6 operator*(const Vector6& m) const {
    Vector6 r;
    r.head<3>() = mass * m.head<3>() - first_moment.cross(m.tail<3>());
    r.tail<3>() = first_moment.cross(m.head<3>()) + rotational * m.tail<3>();
    return r;
  }
  /// Adds another inertia expressed about the same point.
  SpatialInertia& operator+=(const SpatialInertia& o) {
    mass += o.mass;
    first_moment += o.first_moment;
    rotational += o.rotational;
    return *this;
  }
};

}  // namespace stride
