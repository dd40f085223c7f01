#include "stride/gaze/gaze_row.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::gaze {

namespace {

/// h(c) = θ / sin θ and its first two derivatives with respect to c = cos θ. Closed forms lose digits as
/// θ → 0 (h' ~ (sin θ − θ cos θ)/sin³θ), so below 0.02 rad the Taylor series (error O(θ⁶)) is used.
struct AngleScale {
  double h, dh, ddh;
};

AngleScale angleScale(double theta) {
  if (theta < 0.02) {
    const double t2 = theta * theta, t4 = t2 * t2;
    return {1.0 + t2 / 6.0 + 7.0 * t4 / 360.0, -1.0 / 3.0 - 2.0 * t2 / 15.0 - 2.0 * t4 / 63.0,
            4.0 / 15.0 + 6.0 * t2 / 35.0 + 13.0 * t4 / 210.0};
  }
  const double s = std::sin(theta), c = std::cos(theta);
  const double s2 = s * s, s3 = s2 * s;
  const double f = s - theta * c;
  return {theta / s, -f / s3, (theta * s2 - 3.0 * c * f) / (s3 * s2)};
}

void requireUnit(const Eigen::Vector3d& axis) {
  if (!(std::abs(axis.norm() - 1.0) <= 1e-9))
    throw std::invalid_argument("gaze: an axis or direction must be a unit vector, got norm " + std::to_string(axis.norm()));
}

}  // namespace

Eigen::Matrix<double, 2, 3> imageAxes(const Eigen::Vector3d& axis) {
  requireUnit(axis);
  Eigen::Vector3d u1 = Eigen::Vector3d::UnitZ().cross(axis);
  if (u1.norm() < 1e-6) u1 = axis.cross(Eigen::Vector3d::UnitX());
  u1.normalize();
  Eigen::Matrix<double, 2, 3> P;
  P.row(0) = u1.transpose();
  P.row(1) = axis.cross(u1).transpose();
  return P;
}

GazeKinematics::GazeKinematics(int nv) : jacobian(Eigen::Matrix<double, 2, Eigen::Dynamic>::Zero(2, nv)) {}

namespace {

/// The common part of gazeKinematics and axisDirectionKinematics: the direction d (unit, world) of a point at
/// distance ρ (inv_rho = 1/ρ; 0 for a fixed direction, "a point at infinity"), with ṙ = ṫ − ṗ and ẗ.
void directionKinematics(const Model& model, const Data& data, FrameIndex frame, const Eigen::Vector3d& axis,
                         const Vector3& d, double inv_rho, const Vector3& target_velocity,
                         const Vector3& target_acceleration, const Eigen::Ref<const Eigen::VectorXd>& v,
                         GazeKinematics& out) {
  if (v.size() != model.nv || out.jacobian.cols() != model.nv)
    throw std::invalid_argument("gazeKinematics: v has " + std::to_string(v.size()) + " entries and the Jacobian " +
                                std::to_string(out.jacobian.cols()) + " columns; expected nv = " +
                                std::to_string(model.nv));
  const Eigen::Matrix<double, 2, 3> P = imageAxes(axis);
  const auto f = static_cast<std::size_t>(frame);
  const Matrix3& R = data.frame_rotation[f];
  const auto J_lin = data.frame_jacobian[f].topRows<3>();
  const auto J_ang = data.frame_jacobian[f].bottomRows<3>();
  const Vector6& bias6 = data.frame_bias[f];

  const Matrix3 Pd = Matrix3::Identity() - d * d.transpose();
  const Vector3 p_dot = J_lin * v;
  const Vector3 omega = J_ang * v;
  const Vector3 r_dot = target_velocity - p_dot;
  const Vector3 d_dot = inv_rho * (Pd * r_dot);
  const double rho_dot = d.dot(r_dot);

  // Direction in the camera frame; exactly behind, turn it by 1e-6 rad toward u₁ (documented).
  Vector3 u = R.transpose() * d;
  Eigen::Vector2d Pu = P * u;
  double c = axis.dot(u);
  if (Pu.norm() < 1e-12 && c < 0.0) {
    u = std::cos(1e-6) * (-axis) + std::sin(1e-6) * P.row(0).transpose();
    Pu = P * u;
    c = axis.dot(u);
  }
  const double theta = std::atan2(Pu.norm(), c);
  const AngleScale hs = angleScale(theta);

  // G = ∂E/∂u = h P + h' (P u) aᵀ.
  const Eigen::Matrix<double, 2, 3> G = hs.h * P + hs.dh * Pu * axis.transpose();
  const Vector3 u_dot = R.transpose() * (d_dot - omega.cross(d));

  out.angle = theta;
  out.distance = inv_rho > 0.0 ? 1.0 / inv_rho : std::numeric_limits<double>::infinity();
  out.error = hs.h * Pu;
  out.error_rate = G * u_dot;

  // J_e = G Rᵀ [ −(I − d dᵀ)/ρ J_lin + [d]× J_ang ].
  const Eigen::Matrix<double, 2, 3> GR = G * R.transpose();
  const Eigen::Matrix<double, 2, 3> K_lin = -inv_rho * (GR * Pd);
  const Eigen::Matrix<double, 2, 3> K_ang = GR * skew(d);
  out.jacobian.noalias() = K_lin * J_lin;
  out.jacobian.noalias() += K_ang * J_ang;

  // β: ü at q̈ = 0 through G, plus the curvature of E along u̇.
  const Vector3 d_ddot0 =
      inv_rho * (Pd * (target_acceleration - bias6.head<3>()) - 2.0 * rho_dot * d_dot - d_dot.dot(r_dot) * d);
  const Vector3 u_ddot0 = R.transpose() * (d_ddot0 + d.cross(bias6.tail<3>()) - 2.0 * omega.cross(d_dot) +
                                           omega.cross(omega.cross(d)));
  const double au = axis.dot(u_dot);
  out.bias = G * u_ddot0 + 2.0 * hs.dh * au * (P * u_dot) + hs.ddh * au * au * Pu;
}

}  // namespace

void gazeKinematics(const Model& model, const Data& data, FrameIndex frame, const Eigen::Vector3d& axis,
                    const GazeTarget& target, const Eigen::Ref<const Eigen::VectorXd>& v, GazeKinematics& out) {
  const Vector3 r = target.position - data.frame_translation[static_cast<std::size_t>(frame)];
  const double rho = r.norm();
  if (!(rho > 1e-6))
    throw std::invalid_argument("gazeKinematics: the target is " + std::to_string(rho) +
                                " m from the camera origin; the direction to it is undefined");
  directionKinematics(model, data, frame, axis, r / rho, 1.0 / rho, target.velocity, target.acceleration, v, out);
}

void axisDirectionKinematics(const Model& model, const Data& data, FrameIndex frame, const Eigen::Vector3d& axis,
                             const Eigen::Vector3d& direction, const Eigen::Ref<const Eigen::VectorXd>& v,
                             GazeKinematics& out) {
  requireUnit(direction);
  directionKinematics(model, data, frame, axis, direction, 0.0, Vector3::Zero(), Vector3::Zero(), v, out);
}

void gazeTaskRows(const GazeKinematics& k, const GazeGains& g, Eigen::Ref<Eigen::MatrixXd> A_qdd,
                  Eigen::Ref<Eigen::VectorXd> b) {
  if (!(g.kp >= 0.0) || !(g.kd >= 0.0) || !(g.max_velocity > 0.0))
    throw std::invalid_argument("gazeTaskRows: need kp >= 0, kd >= 0 and max_velocity > 0 (got kp " +
                                std::to_string(g.kp) + ", kd " + std::to_string(g.kd) + ", max_velocity " +
                                std::to_string(g.max_velocity) + ")");
  if (A_qdd.rows() != 2 || A_qdd.cols() != k.jacobian.cols() || b.size() != 2)
    throw std::invalid_argument("gazeTaskRows: A_qdd must be 2x" + std::to_string(k.jacobian.cols()) +
                                " and b of size 2");
  Eigen::Vector2d pi;
  if (g.kd > 0.0) {
    Eigen::Vector2d v_d = -(g.kp / g.kd) * k.error;
    const double n = v_d.norm();
    if (n > g.max_velocity) v_d *= g.max_velocity / n;
    pi = g.kd * (v_d - k.error_rate);
  } else {
    if (!std::isinf(g.max_velocity))
      throw std::invalid_argument("gazeTaskRows: a finite max_velocity needs kd > 0");
    pi = -g.kp * k.error;
  }
  A_qdd = k.jacobian;
  b = pi - k.bias;
}

}  // namespace stride::gaze
