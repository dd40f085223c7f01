#include "stride/wholebody/torques.hpp"

#include <cmath>

#include "checks.hpp"

namespace stride::wholebody {

namespace {

// A_wrench(j, 7i:7i+7) = −J_i[:, 6 + j]ᵀ T_i E_i: joint rows of −J_{c,1}ᵀ T E, one joint at a time (fixed sizes).
void actuatedContactBlock(const Model& model, const Data& data, std::span<const Contact> contacts,
                          Eigen::Ref<Eigen::MatrixXd> A_wrench) {
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const auto f = static_cast<std::size_t>(contacts[i].frame);
    const Matrix67 TE = worldWrenchMap(data.frame_rotation[f], contacts[i].parameters.friction);
    const auto col = static_cast<Eigen::Index>(kWrenchVariables * i);
    for (JointIndex j = 0; j < model.nj; ++j) {
      A_wrench.row(j).segment<kWrenchVariables>(col).noalias() =
          -data.frame_jacobian[f].col(Model::idxV(j)).transpose() * TE;
    }
  }
}

}  // namespace

void jointTorques(const Model& model, const Data& data, std::span<const Contact> contacts,
                  const Eigen::Ref<const Eigen::VectorXd>& qdd, const Eigen::Ref<const Eigen::VectorXd>& wrenches,
                  Eigen::Ref<Eigen::VectorXd> tau) {
  const char* fn = "jointTorques";
  const auto m = static_cast<Eigen::Index>(contacts.size());
  detail::requireVector(fn, "qdd", qdd, model.nv);
  detail::requireVector(fn, "wrenches", wrenches, kWrenchVariables * m);
  detail::requireVector(fn, "tau", tau, model.nj);
  tau = data.h.tail(model.nj);
  tau.noalias() += data.H.bottomRows(model.nj) * qdd;
  for (Eigen::Index i = 0; i < m; ++i) {
    const Contact& c = contacts[static_cast<std::size_t>(i)];
    const auto f = static_cast<std::size_t>(c.frame);
    const Vector6 wrench = worldWrenchMap(data.frame_rotation[f], c.parameters.friction) *
                           wrenches.segment<kWrenchVariables>(kWrenchVariables * i);
    tau.noalias() -= data.frame_jacobian[f].rightCols(model.nj).transpose() * wrench;
  }
}

void torqueLimitRows(const Model& model, const Data& data, std::span<const Contact> contacts,
                     Eigen::Ref<Eigen::MatrixXd> A_qdd, Eigen::Ref<Eigen::MatrixXd> A_wrench,
                     Eigen::Ref<Eigen::VectorXd> lb, Eigen::Ref<Eigen::VectorXd> ub, double scale) {
  const char* fn = "torqueLimitRows";
  const auto m = static_cast<Eigen::Index>(contacts.size());
  detail::requireMatrix(fn, "A_qdd", A_qdd, model.nj, model.nv);
  detail::requireMatrix(fn, "A_wrench", A_wrench, model.nj, kWrenchVariables * m);
  detail::requireVector(fn, "lb", lb, model.nj);
  detail::requireVector(fn, "ub", ub, model.nj);
  detail::requireParameter(scale > 0.0 && scale <= 1.0, fn, "scale", scale, "a value in (0, 1]");
  A_qdd = data.H.bottomRows(model.nj);
  actuatedContactBlock(model, data, contacts, A_wrench);
  for (JointIndex j = 0; j < model.nj; ++j) {
    const double limit = scale * model.joints[static_cast<std::size_t>(j)].effort_limit;
    const double h1 = data.h[Model::idxV(j)];
    lb[j] = std::isfinite(limit) ? -limit - h1 : -kInfinity;
    ub[j] = std::isfinite(limit) ? limit - h1 : kInfinity;
  }
}

}  // namespace stride::wholebody
