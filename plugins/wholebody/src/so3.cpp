#include "stride/wholebody/so3.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace stride::wholebody {

Vector3 logSO3(const Matrix3& R) {
  // Through the unit quaternion (w ≥ 0 picks θ ∈ [0, π]): φ = 2 atan2(‖v‖, w) v / ‖v‖, well conditioned at both ends.
  Eigen::Quaterniond quat(R);
  if (quat.w() < 0.0) quat.coeffs() = -quat.coeffs();
  const Vector3 vec = quat.vec();
  const double s = vec.norm();
  if (s < 1e-12) return 2.0 * vec / quat.w();  // θ ≈ 2 s / w
  return (2.0 * std::atan2(s, quat.w()) / s) * vec;
}

Matrix3 expSO3(const Vector3& phi) {
  const double theta = phi.norm();
  if (theta < 1e-12) {
    Matrix3 R = Matrix3::Identity();
    R(0, 1) = -phi.z(); R(0, 2) = phi.y();
    R(1, 0) = phi.z();  R(1, 2) = -phi.x();
    R(2, 0) = -phi.y(); R(2, 1) = phi.x();
    return R;
  }
  return Eigen::AngleAxisd(theta, phi / theta).toRotationMatrix();
}

}  // namespace stride::wholebody
