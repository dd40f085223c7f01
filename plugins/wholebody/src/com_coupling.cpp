#include "stride/wholebody/com_coupling.hpp"

#include "checks.hpp"

namespace stride::wholebody {

void comCouplingRows(const Model& model, const Data& data, Eigen::Ref<Eigen::MatrixXd> A_qdd,
                     Eigen::Ref<Eigen::MatrixXd> A_com, Eigen::Ref<Eigen::VectorXd> b) {
  const char* fn = "comCouplingRows";
  detail::requireMatrix(fn, "A_qdd", A_qdd, 2, model.nv);
  detail::requireMatrix(fn, "A_com", A_com, 2, 2);
  detail::requireVector(fn, "b", b, 2);
  A_qdd = data.com_jacobian.topRows<2>();
  A_com = -Eigen::Matrix2d::Identity();
  b = -data.com_bias.head<2>();
}

void comHeightRow(const Model& model, const Data& data, const Eigen::Ref<const Eigen::VectorXd>& v,
                  const ComHeightReference& reference, Eigen::Ref<Eigen::MatrixXd> A_qdd,
                  Eigen::Ref<Eigen::VectorXd> b) {
  const char* fn = "comHeightRow";
  detail::requireVector(fn, "v", v, model.nv);
  detail::requireMatrix(fn, "A_qdd", A_qdd, 1, model.nv);
  detail::requireVector(fn, "b", b, 1);
  detail::requireParameter(reference.kp >= 0.0, fn, "kp", reference.kp, "a value >= 0");
  detail::requireParameter(reference.kd >= 0.0, fn, "kd", reference.kd, "a value >= 0");
  A_qdd = data.com_jacobian.row(2);
  const double zdot = data.com_jacobian.row(2).dot(v);
  b[0] = reference.kp * (reference.height - data.com[2]) - reference.kd * zdot - data.com_bias[2];
}

}  // namespace stride::wholebody
