#include <stride/sim/impact.hpp>

#include <stride/model/dynamics.hpp>
#include <stride/model/kinematics.hpp>

#include <stdexcept>

namespace stride::sim {

ImpactSolver::ImpactSolver(const Model& model, int max_contacts)
    : s_ldlt_(6 * max_contacts),
      Jc_(6 * max_contacts, model.nv),
      W_(model.nv, 6 * max_contacts),
      DinvW_(model.nv, 6 * max_contacts),
      S_(6 * max_contacts, 6 * max_contacts),
      J_(6, model.nv),
      Dinv_(model.nv),
      rhs_(model.nv),
      v_plus_(model.nv),
      r_c_(6 * max_contacts),
      tmp_(6 * max_contacts) {}

void ImpactSolver::solve(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& v_minus, const std::vector<FrameIndex>& contacts,
                         FrameIndex push_frame, const Eigen::Vector3d& r_d) {
  const int k = static_cast<int>(contacts.size());
  if (6 * k > Jc_.rows()) throw std::invalid_argument("ImpactSolver: more contacts than max_contacts");
  contacts_ = k;
  crba(model, data, q);  // runs forwardKinematics(q)
  // H = Lᵀ D L on the tree's sparsity (no fill-in, Σ depth² operations): a dense pivoted LDLT of H cost
  // more than the rest of the ideal engine's sub-step.
  factorizeInertia(model, data);
  // Δq̇ from the push alone: H⁻¹ J_dᵀ r_d.
  rhs_.setZero();
  if (push_frame >= 0) {
    updateFramePlacement(model, data, push_frame);
    frameJacobian(model, data, push_frame, J_);
    rhs_.noalias() = J_.topRows<3>().transpose() * r_d;
    solveInertia(model, data, rhs_);
  }
  v_plus_ = v_minus + rhs_;
  if (k == 0) return;
  for (int c = 0; c < k; ++c) {
    updateFramePlacement(model, data, contacts[c]);
    frameJacobian(model, data, contacts[c], J_);
    Jc_.middleRows(6 * c, 6) = J_;
  }
  auto Jc = Jc_.topRows(6 * k);
  // With H = Lᵀ D L: S = J_c H⁻¹ J_cᵀ = Wᵀ D⁻¹ W, W = L⁻ᵀ J_cᵀ. A sole's Jacobian is non-zero only on the
  // sole's ancestors, and L⁻ᵀ only moves entries to ancestors, so W keeps that pattern: only its non-zero
  // entries are propagated (a dense H⁻¹ J_cᵀ cost more than the rest of the sub-step).
  auto W = W_.leftCols(6 * k);
  W = Jc.transpose();
  applyInverseFactorTransposed(data, W);
  Dinv_ = data.H_factor.diagonal().cwiseInverse();
  auto DinvW = DinvW_.leftCols(6 * k);
  DinvW.noalias() = Dinv_.asDiagonal() * W;
  S_.topLeftCorner(6 * k, 6 * k).noalias() = W.transpose() * DinvW;
  s_ldlt_.compute(S_.topLeftCorner(6 * k, 6 * k));
  tmp_.head(6 * k).noalias() = -(Jc * v_plus_);
  r_c_.head(6 * k) = s_ldlt_.solve(tmp_.head(6 * k));
  // q̇⁺ += H⁻¹ J_cᵀ r_c = L⁻¹ D⁻¹ (W r_c).
  rhs_.noalias() = W * r_c_.head(6 * k);
  rhs_.array() *= Dinv_.array();
  applyInverseFactor(data, rhs_);
  v_plus_ += rhs_;
}

void ImpactSolver::applyInverseFactorTransposed(const Data& data, Eigen::Ref<Eigen::MatrixXd> X) {
  // The factor of factorizeInertia: L below the diagonal of data.H_factor (unit diagonal), on the
  // parent chains of data.dof_parent. X ← L⁻ᵀ X, column by column, skipping zero entries.
  const Eigen::MatrixXd& F = data.H_factor;
  const std::vector<int>& parent = data.dof_parent;
  for (Eigen::Index c = 0; c < X.cols(); ++c)
    for (int i = static_cast<int>(F.rows()) - 1; i >= 0; --i) {
      const double xi = X(i, c);
      if (xi == 0.0) continue;
      for (int j = parent[static_cast<std::size_t>(i)]; j >= 0; j = parent[static_cast<std::size_t>(j)]) X(j, c) -= F(i, j) * xi;
    }
}

void ImpactSolver::applyInverseFactor(const Data& data, Eigen::Ref<Eigen::VectorXd> x) {
  const Eigen::MatrixXd& F = data.H_factor;
  const std::vector<int>& parent = data.dof_parent;
  for (int i = 0; i < static_cast<int>(F.rows()); ++i)  // x ← L⁻¹ x
    for (int j = parent[static_cast<std::size_t>(i)]; j >= 0; j = parent[static_cast<std::size_t>(j)]) x[i] -= F(i, j) * x[j];
}

bool groundReactionCop(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                       const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& qdd,
                       Eigen::Vector2d& cop) {
  const Eigen::VectorXd& tau = rnea(model, data, q, v, qdd);  // = H q̈ + h
  const Eigen::Vector3d F = tau.head<3>();
  const Eigen::Vector3d N = tau.segment<3>(3) + q.head<3>().cross(F);
  if (F.z() <= 1e-6) return false;
  cop = Eigen::Vector2d(-N.y() / F.z(), N.x() / F.z());
  return true;
}

}  // namespace stride::sim
