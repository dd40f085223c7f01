#pragma once
// Conversions between Eigen and ODE's arrays (dVector3 is 4 wide, dMatrix3 is 3×4 row-major,
// dQuaternion is (w, x, y, z)).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <ode/ode.h>

namespace stride::sim::detail {

inline Eigen::Vector3d fromOde(const dReal* v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

inline Eigen::Matrix3d rotationFromOde(const dReal* r) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[4 * i + j];
  return m;
}

inline void rotationToOde(const Eigen::Matrix3d& m, dMatrix3 r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[4 * i + j] = m(i, j);
    r[4 * i + 3] = 0.0;
  }
}

inline Eigen::Quaterniond quaternionFromOde(const dReal* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }

inline void quaternionToOde(const Eigen::Quaterniond& e, dQuaternion q) {
  q[0] = e.w();
  q[1] = e.x();
  q[2] = e.y();
  q[3] = e.z();
}

}  // namespace stride::sim::detail
