#include "stride/wholebody/frame_tasks.hpp"

#include <cmath>

#include "checks.hpp"
#include "stride/wholebody/so3.hpp"

namespace stride::wholebody {

namespace {

// Scales x so that ‖x‖ ≤ limit (direction kept); limit = ∞ leaves x unchanged.
Vector3 saturateNorm(const Vector3& x, double limit) {
  const double norm = x.norm();
  return norm > limit ? Vector3(x * (limit / norm)) : x;
}

}  // namespace

Vector3 saturatedPD(const PositionGains& gains, const PositionReference& reference, const Vector3& position,
                    const Vector3& velocity) {
  const char* fn = "saturatedPD";
  detail::requireParameter(gains.kp >= 0.0, fn, "kp", gains.kp, "a value >= 0");
  detail::requireParameter(gains.kd >= 0.0, fn, "kd", gains.kd, "a value >= 0");
  detail::requireParameter(gains.max_velocity > 0.0, fn, "max_velocity", gains.max_velocity,
                           "a value > 0 (kInfinity for none)");
  detail::requireParameter(gains.max_acceleration > 0.0, fn, "max_acceleration", gains.max_acceleration,
                           "a value > 0 (kInfinity for none)");
  const Vector3 error = reference.position - position;
  Vector3 pi;
  if (gains.kd > 0.0) {
    const Vector3 desired_velocity =
        saturateNorm(reference.velocity + (gains.kp / gains.kd) * error, gains.max_velocity);
    pi = reference.acceleration + gains.kd * (desired_velocity - velocity);
  } else {
    detail::requireParameter(std::isinf(gains.max_velocity), fn, "max_velocity", gains.max_velocity,
                             "kInfinity when kd = 0 (a velocity saturation needs damping)");
    pi = reference.acceleration + gains.kp * error;
  }
  return saturateNorm(pi, gains.max_acceleration);
}

void framePositionTaskRows(const Model& model, const Data& data, FrameIndex frame,
                           const Eigen::Ref<const Eigen::VectorXd>& v, const PositionReference& reference,
                           const PositionGains& gains, Eigen::Ref<Eigen::MatrixXd> A_qdd,
                           Eigen::Ref<Eigen::VectorXd> b) {
  const char* fn = "framePositionTaskRows";
  detail::requireVector(fn, "v", v, model.nv);
  detail::requireMatrix(fn, "A_qdd", A_qdd, 3, model.nv);
  detail::requireVector(fn, "b", b, 3);
  const auto f = static_cast<std::size_t>(frame);
  const auto J_lin = data.frame_jacobian[f].topRows<3>();
  const Vector3 velocity = J_lin * v;
  A_qdd = J_lin;
  b = saturatedPD(gains, reference, data.frame_translation[f], velocity) - data.frame_bias[f].head<3>();
}

void frameOrientationTaskRows(const Model& model, const Data& data, FrameIndex frame,
                              const Eigen::Ref<const Eigen::VectorXd>& v, const OrientationReference& reference,
                              Eigen::Ref<Eigen::MatrixXd> A_qdd, Eigen::Ref<Eigen::VectorXd> b) {
  const char* fn = "frameOrientationTaskRows";
  detail::requireVector(fn, "v", v, model.nv);
  detail::requireMatrix(fn, "A_qdd", A_qdd, 3, model.nv);
  detail::requireVector(fn, "b", b, 3);
  detail::requireParameter(reference.kp >= 0.0, fn, "kp", reference.kp, "a value >= 0");
  detail::requireParameter(reference.kd >= 0.0, fn, "kd", reference.kd, "a value >= 0");
  detail::requireParameter(reference.max_acceleration > 0.0, fn, "max_acceleration", reference.max_acceleration,
                           "a value > 0 (kInfinity for none)");
  const auto f = static_cast<std::size_t>(frame);
  const auto J_ang = data.frame_jacobian[f].bottomRows<3>();
  const Vector3 omega = J_ang * v;
  const Vector3 error = logSO3(reference.rotation * data.frame_rotation[f].transpose());
  const Vector3 pi =
      reference.angular_acceleration + reference.kp * error + reference.kd * (reference.angular_velocity - omega);
  A_qdd = J_ang;
  b = saturateNorm(pi, reference.max_acceleration) - data.frame_bias[f].tail<3>();
}

void swingFootCouplingRows(const Model& model, const Data& data, FrameIndex frame,
                           const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::VectorXd>& c,
                           Eigen::Ref<Eigen::MatrixXd> A_qdd, Eigen::Ref<Eigen::MatrixXd> A_y,
                           Eigen::Ref<Eigen::VectorXd> rhs) {
  const char* fn = "swingFootCouplingRows";
  detail::requireMatrix(fn, "B", B, 3, B.cols());
  detail::requireVector(fn, "c", c, 3);
  detail::requireMatrix(fn, "A_qdd", A_qdd, 3, model.nv);
  detail::requireMatrix(fn, "A_y", A_y, 3, B.cols());
  detail::requireVector(fn, "rhs", rhs, 3);
  const auto f = static_cast<std::size_t>(frame);
  A_qdd = data.frame_jacobian[f].topRows<3>();
  A_y = -B;
  rhs = c - data.frame_bias[f].head<3>();
}

}  // namespace stride::wholebody
