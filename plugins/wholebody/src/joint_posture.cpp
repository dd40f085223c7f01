#include "stride/wholebody/joint_posture.hpp"

#include "checks.hpp"

namespace stride::wholebody {

void jointPDRows(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                 const Eigen::Ref<const Eigen::VectorXd>& kp, const Eigen::Ref<const Eigen::VectorXd>& kd,
                 Eigen::Ref<Eigen::MatrixXd> A_qdd, Eigen::Ref<Eigen::VectorXd> b) {
  const char* fn = "jointPDRows";
  detail::requireVector(fn, "q", q, model.nq);
  detail::requireVector(fn, "v", v, model.nv);
  detail::requireVector(fn, "q_ref", q_ref, model.nj);
  detail::requireVector(fn, "kp", kp, model.nj);
  detail::requireVector(fn, "kd", kd, model.nj);
  detail::requireMatrix(fn, "A_qdd", A_qdd, model.nj, model.nv);
  detail::requireVector(fn, "b", b, model.nj);
  A_qdd.leftCols<6>().setZero();
  A_qdd.rightCols(model.nj).setIdentity();
  b = kp.cwiseProduct(q_ref - q.tail(model.nj)) - kd.cwiseProduct(v.tail(model.nj));
}

void jointPDRows(const Model& model, std::span<const JointIndex> joints, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& q_ref,
                 const Eigen::Ref<const Eigen::VectorXd>& kp, const Eigen::Ref<const Eigen::VectorXd>& kd,
                 Eigen::Ref<Eigen::MatrixXd> A_qdd, Eigen::Ref<Eigen::VectorXd> b) {
  const char* fn = "jointPDRows";
  const auto n = static_cast<Eigen::Index>(joints.size());
  detail::requireVector(fn, "q", q, model.nq);
  detail::requireVector(fn, "v", v, model.nv);
  detail::requireVector(fn, "q_ref", q_ref, n);
  detail::requireVector(fn, "kp", kp, n);
  detail::requireVector(fn, "kd", kd, n);
  detail::requireMatrix(fn, "A_qdd", A_qdd, n, model.nv);
  detail::requireVector(fn, "b", b, n);
  A_qdd.setZero();
  for (Eigen::Index r = 0; r < n; ++r) {
    const JointIndex j = joints[static_cast<std::size_t>(r)];
    detail::requireParameter(j >= 0 && j < model.nj, fn, "joints[r]", j, "a joint index in [0, nj)");
    A_qdd(r, Model::idxV(j)) = 1.0;
    b[r] = kp[r] * (q_ref[r] - q[Model::idxQ(j)]) - kd[r] * v[Model::idxV(j)];
  }
}

}  // namespace stride::wholebody
