#include "stride/walking/point_mass.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::walking {

double pendulumFrequency(double gravity, double com_height) {
  if (!(gravity > 0.0) || !(com_height > 0.0))
    throw std::invalid_argument("pendulumFrequency: gravity (" + std::to_string(gravity) +
                                ") and com_height (" + std::to_string(com_height) +
                                ") must be positive");
  return std::sqrt(gravity / com_height);
}

Eigen::Matrix3d intervalStateMatrix(double h, double omega) {
  const double ch = std::cosh(omega * h), sh = std::sinh(omega * h);
  Eigen::Matrix3d A;
  A << 1.0, sh / omega, (ch - 1.0) / (omega * omega),
       0.0, ch, sh / omega,
       0.0, omega * sh, ch;
  return A;
}

Eigen::Vector3d intervalInputVector(double h, double omega) {
  const double ch = std::cosh(omega * h), sh = std::sinh(omega * h);
  return {h - sh / omega, 1.0 - ch, -omega * sh};
}

Eigen::Matrix3d intervalCopStateMatrix(double h, double omega) {
  const Eigen::RowVector3d D(1.0, 0.0, -1.0 / (omega * omega));
  return intervalStateMatrix(h, omega) - intervalInputVector(h, omega) * D / h;
}

Eigen::Vector3d intervalCopInputVector(double h, double omega) {
  return intervalInputVector(h, omega) / h;
}

void condensePreview(const Eigen::Ref<const Eigen::VectorXd>& T, double omega,
                     Eigen::Ref<Eigen::MatrixXd> S, Eigen::Ref<Eigen::MatrixXd> U) {
  const Eigen::Index n = T.size();
  if (S.rows() != 3 * n || S.cols() != 3 || U.rows() != 3 * n || U.cols() != n)
    throw std::invalid_argument("condensePreview: S must be 3N×3 and U 3N×N for N = " +
                                std::to_string(n));
  U.setZero();
  Eigen::Matrix3d prev = Eigen::Matrix3d::Identity();
  for (Eigen::Index k = 0; k < n; ++k) {
    if (!(T(k) > 0.0))
      throw std::invalid_argument("condensePreview: interval T[" + std::to_string(k) +
                                  "] must be positive, got " + std::to_string(T(k)));
    const Eigen::Matrix3d Ab = intervalCopStateMatrix(T(k), omega);
    const Eigen::Vector3d Bb = intervalCopInputVector(T(k), omega);
    S.middleRows<3>(3 * k) = Ab * prev;
    prev = S.middleRows<3>(3 * k);
    // Rows of sample k+1 from those of sample k: disjoint blocks, so no temporary is needed.
    if (k > 0) U.block(3 * k, 0, 3, k).noalias() = Ab * U.block(3 * (k - 1), 0, 3, k);
    U.block<3, 1>(3 * k, k) = Bb;
  }
}

}  // namespace stride::walking
