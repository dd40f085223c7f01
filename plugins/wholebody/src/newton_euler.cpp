#include "stride/wholebody/newton_euler.hpp"

#include "checks.hpp"

namespace stride::wholebody {

void contactGeneralizedForce(const Model& model, const Data& data, std::span<const Contact> contacts,
                             const Eigen::Ref<const Eigen::VectorXd>& wrenches, Eigen::Ref<Eigen::VectorXd> out) {
  const char* fn = "contactGeneralizedForce";
  const auto m = static_cast<Eigen::Index>(contacts.size());
  detail::requireVector(fn, "wrenches", wrenches, kWrenchVariables * m);
  detail::requireVector(fn, "out", out, model.nv);
  out.setZero();
  for (Eigen::Index i = 0; i < m; ++i) {
    const Contact& c = contacts[static_cast<std::size_t>(i)];
    const auto f = static_cast<std::size_t>(c.frame);
    const Vector6 wrench = worldWrenchMap(data.frame_rotation[f], c.parameters.friction) *
                           wrenches.segment<kWrenchVariables>(kWrenchVariables * i);
    out.noalias() += data.frame_jacobian[f].transpose() * wrench;
  }
}

void newtonEulerRows(const Model& model, const Data& data, std::span<const Contact> contacts,
                     Eigen::Ref<Eigen::MatrixXd> A_qdd, Eigen::Ref<Eigen::MatrixXd> A_wrench,
                     Eigen::Ref<Eigen::VectorXd> b) {
  const char* fn = "newtonEulerRows";
  const auto m = static_cast<Eigen::Index>(contacts.size());
  detail::requireMatrix(fn, "A_qdd", A_qdd, kNewtonEulerRows, model.nv);
  detail::requireMatrix(fn, "A_wrench", A_wrench, kNewtonEulerRows, kWrenchVariables * m);
  detail::requireVector(fn, "b", b, kNewtonEulerRows);
  A_qdd = data.H.topRows<kNewtonEulerRows>();
  b = -data.h.head<kNewtonEulerRows>();
  for (Eigen::Index i = 0; i < m; ++i) {
    const Contact& c = contacts[static_cast<std::size_t>(i)];
    const auto f = static_cast<std::size_t>(c.frame);
    // J_{i,2}ᵀ = (root columns of the sole Jacobian)ᵀ maps the world wrench at the sole to [f; n about p].
    const Eigen::Matrix<double, 6, 6> J_root = data.frame_jacobian[f].leftCols<6>();
    A_wrench.middleCols<kWrenchVariables>(kWrenchVariables * i).noalias() =
        -J_root.transpose() * worldWrenchMap(data.frame_rotation[f], c.parameters.friction);
  }
}

}  // namespace stride::wholebody
