// Rate and acceleration rows of a distance between two bodies (see distance_rows.hpp).
#include <stride/collision/distance_rows.hpp>

namespace stride::collision {

double addPointRow(const PointAttachment& at, const Eigen::Vector3d& p, const Eigen::Vector3d& n, double sign,
                   const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::RowVectorXd> row) {
  if (!at.jacobian) return 0.0;
  const auto& J = *at.jacobian;
  const Eigen::Vector3d r = p - at.origin;
  // nᵀ (J_v − [r]× J_ω) = nᵀ J_v + (r × n)ᵀ J_ω.
  const Eigen::Vector3d rxn = r.cross(n);
  row.noalias() += sign * (n.transpose() * J.topRows<3>());
  row.noalias() += sign * (rxn.transpose() * J.bottomRows<3>());
  const Eigen::Vector3d w = J.bottomRows<3>() * v;
  const Eigen::Vector3d acc = at.bias.head<3>() + at.bias.tail<3>().cross(r) + w.cross(w.cross(r));
  return sign * n.dot(acc);
}

double distanceRow(const PointAttachment& a, const Eigen::Vector3d& p_a, const PointAttachment& b,
                   const Eigen::Vector3d& p_b, const Eigen::Vector3d& n, const Eigen::Ref<const Eigen::VectorXd>& v,
                   Eigen::Ref<Eigen::RowVectorXd> row) {
  row.setZero();
  return addPointRow(b, p_b, n, 1.0, v, row) + addPointRow(a, p_a, n, -1.0, v, row);
}

}  // namespace stride::collision
