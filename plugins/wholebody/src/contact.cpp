#include "stride/wholebody/contact.hpp"

#include <algorithm>
#include <cmath>

#include "checks.hpp"

namespace stride::wholebody {

void validate(const ContactParameters& p) {
  const char* fn = "validate(ContactParameters)";
  detail::requireParameter(std::isfinite(p.friction) && p.friction > 0.0, fn, "friction", p.friction,
                           "a finite value > 0");
  detail::requireParameter(std::isfinite(p.torsional) && p.torsional >= 0.0, fn, "torsional", p.torsional,
                           "a finite value >= 0");
  detail::requireParameter(std::isfinite(p.x_min), fn, "x_min", p.x_min, "a finite value");
  detail::requireParameter(std::isfinite(p.x_max) && p.x_max > p.x_min, fn, "x_max", p.x_max,
                           "a finite value > x_min");
  detail::requireParameter(std::isfinite(p.y_min), fn, "y_min", p.y_min, "a finite value");
  detail::requireParameter(std::isfinite(p.y_max) && p.y_max > p.y_min, fn, "y_max", p.y_max,
                           "a finite value > y_min");
}

ContactParameters withCopMargin(const ContactParameters& parameters, double margin) {
  validate(parameters);
  const double half_side = 0.5 * std::min(parameters.x_max - parameters.x_min, parameters.y_max - parameters.y_min);
  detail::requireParameter(std::isfinite(margin) && margin >= 0.0 && margin < half_side, "withCopMargin", "margin",
                           margin, "a finite value >= 0 and below half of the smaller side of the rectangle");
  ContactParameters shrunk = parameters;
  shrunk.x_min += margin;
  shrunk.x_max -= margin;
  shrunk.y_min += margin;
  shrunk.y_max -= margin;
  return shrunk;
}

Matrix34 frictionConeEdges(double friction) {
  detail::requireParameter(std::isfinite(friction) && friction > 0.0, "frictionConeEdges", "friction", friction,
                           "a finite value > 0");
  // Tangential components μ (±1/√2, ±1/√2) have norm μ: every edge lies on the circular cone.
  const double scale = 1.0 / std::sqrt(1.0 + friction * friction);
  const double t = friction * std::sqrt(0.5) * scale;
  Matrix34 G;
  // Order of the LexLS snapshot: θ = 225°, 315°, 45°, 135°.
  G << -t, t, t, -t,  //
      -t, -t, t, t,   //
      scale, scale, scale, scale;
  return G;
}

Matrix67 localWrenchMap(double friction) {
  Matrix67 E = Matrix67::Zero();
  E.topLeftCorner<3, kConeEdges>() = frictionConeEdges(friction);
  E.bottomRightCorner<3, 3>().setIdentity();
  return E;
}

Matrix67 worldWrenchMap(const Matrix3& sole_rotation, double friction) {
  Matrix67 TE = Matrix67::Zero();
  TE.topLeftCorner<3, kConeEdges>().noalias() = sole_rotation * frictionConeEdges(friction);
  TE.bottomRightCorner<3, 3>() = sole_rotation;
  return TE;
}

Vector6 localContactWrench(const ContactParameters& parameters, const Eigen::Ref<const Vector7>& w) {
  return localWrenchMap(parameters.friction) * w;
}

Vector6 worldContactWrench(const Matrix3& sole_rotation, const ContactParameters& parameters,
                           const Eigen::Ref<const Vector7>& w) {
  return worldWrenchMap(sole_rotation, parameters.friction) * w;
}

bool centerOfPressure(const Vector6& local_wrench, Vector2& cop, double min_normal_force) {
  const double fz = local_wrench[2];
  if (!(fz > min_normal_force)) return false;
  cop << -local_wrench[4] / fz, local_wrench[3] / fz;
  return true;
}

ContactReport evaluateContact(const Data& data, const Contact& contact, const Eigen::Ref<const Vector7>& w,
                              double min_normal_force) {
  const auto f = static_cast<std::size_t>(contact.frame);
  const Matrix3& R = data.frame_rotation[f];
  ContactReport report;
  report.local_wrench = localContactWrench(contact.parameters, w);
  report.world_wrench << R * report.local_wrench.head<3>(), R * report.local_wrench.tail<3>();
  report.has_cop = centerOfPressure(report.local_wrench, report.cop_local, min_normal_force);
  if (report.has_cop) {
    report.cop_world = data.frame_translation[f] + R * Vector3(report.cop_local.x(), report.cop_local.y(), 0.0);
  }
  return report;
}

void coneCoefficientBounds(Eigen::Ref<Eigen::VectorXd> lb, Eigen::Ref<Eigen::VectorXd> ub) {
  detail::requireVector("coneCoefficientBounds", "lb", lb, kConeEdges);
  detail::requireVector("coneCoefficientBounds", "ub", ub, kConeEdges);
  lb.setZero();
  ub.setConstant(kInfinity);
}

void contactWrenchRows(const ContactParameters& parameters, Eigen::Ref<Eigen::MatrixXd> A,
                       Eigen::Ref<Eigen::VectorXd> lb, Eigen::Ref<Eigen::VectorXd> ub) {
  const char* fn = "contactWrenchRows";
  detail::requireMatrix(fn, "A", A, kContactWrenchRows, kWrenchVariables);
  detail::requireVector(fn, "lb", lb, kContactWrenchRows);
  detail::requireVector(fn, "ub", ub, kContactWrenchRows);
  validate(parameters);
  // f_z = n λ with n the normal components of the edges; μ = w[4..6].
  const Eigen::Matrix<double, 1, kConeEdges> n = frictionConeEdges(parameters.friction).row(2);
  const double g = parameters.torsional;
  A.setZero();
  A.row(0).head<kConeEdges>() = g * n;                 // γ f_z − μ_z
  A(0, 6) = -1.0;
  A.row(1).head<kConeEdges>() = g * n;                 // γ f_z + μ_z
  A(1, 6) = 1.0;
  A.row(2).head<kConeEdges>() = parameters.x_max * n;  // x_max f_z + μ_y
  A(2, 5) = 1.0;
  A.row(3).head<kConeEdges>() = -parameters.x_min * n; // −x_min f_z − μ_y
  A(3, 5) = -1.0;
  A.row(4).head<kConeEdges>() = parameters.y_max * n;  // y_max f_z − μ_x
  A(4, 4) = -1.0;
  A.row(5).head<kConeEdges>() = -parameters.y_min * n; // −y_min f_z + μ_x
  A(5, 4) = 1.0;
  lb.setZero();
  ub.setConstant(kInfinity);
}

}  // namespace stride::wholebody
