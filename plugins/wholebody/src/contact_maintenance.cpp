#include "stride/wholebody/contact_maintenance.hpp"

#include "checks.hpp"

namespace stride::wholebody {

void contactMaintenanceRows(const Model& model, const Data& data, FrameIndex frame, Eigen::Ref<Eigen::MatrixXd> A_qdd,
                            Eigen::Ref<Eigen::VectorXd> b, const Vector6& a_c) {
  const char* fn = "contactMaintenanceRows";
  detail::requireMatrix(fn, "A_qdd", A_qdd, kContactMaintenanceRows, model.nv);
  detail::requireVector(fn, "b", b, kContactMaintenanceRows);
  const auto f = static_cast<std::size_t>(frame);
  A_qdd = data.frame_jacobian[f];
  b = a_c - data.frame_bias[f];
}

}  // namespace stride::wholebody
