#include <stride/sim/impact.hpp>

#include <stride/model/dynamics.hpp>
#include <stride/model/kinematics.hpp>

#include <stdexcept>

namespace stride::sim {

ImpactSolver::ImpactSolver(const Model& model, int max_contacts)
    : h_ldlt_(model.nv),
      s_ldlt_(6 * max_contacts),
      Jc_(6 * max_contacts, model.nv),
      HinvJcT_(model.nv, 6 * max_contacts),
      S_(6 * max_contacts, 6 * max_contacts),
      J_(6, model.nv),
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
  h_ldlt_.compute(data.H);
  // Δq̇ from the push alone: H⁻¹ J_dᵀ r_d.
  rhs_.setZero();
  if (push_frame >= 0) {
    updateFramePlacement(model, data, push_frame);
    frameJacobian(model, data, push_frame, J_);
    rhs_.noalias() = J_.topRows<3>().transpose() * r_d;
    rhs_ = h_ldlt_.solve(rhs_);
  }
  v_plus_ = v_minus + rhs_;
  if (k == 0) return;
  for (int c = 0; c < k; ++c) {
    updateFramePlacement(model, data, contacts[c]);
    frameJacobian(model, data, contacts[c], J_);
    Jc_.middleRows(6 * c, 6) = J_;
  }
  auto Jc = Jc_.topRows(6 * k);
  HinvJcT_.leftCols(6 * k) = h_ldlt_.solve(Jc.transpose());
  S_.topLeftCorner(6 * k, 6 * k).noalias() = Jc * HinvJcT_.leftCols(6 * k);
  s_ldlt_.compute(S_.topLeftCorner(6 * k, 6 * k));
  tmp_.head(6 * k).noalias() = -(Jc * v_plus_);
  r_c_.head(6 * k) = s_ldlt_.solve(tmp_.head(6 * k));
  v_plus_.noalias() += HinvJcT_.leftCols(6 * k) * r_c_.head(6 * k);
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
