#include "stride/wholebody/joint_limits.hpp"

#include <algorithm>
#include <cmath>

#include "checks.hpp"

namespace stride::wholebody {
namespace {

/// [lo, hi] of q̈ that keeps |v + h q̈| ≤ v_max (±∞ without a limit or with the limits off).
struct Interval {
  double lo, hi;
};

Interval velocityInterval(const Joint& joint, double v, const JointLimitParameters& parameters) {
  if (!parameters.velocity_limits || !std::isfinite(joint.velocity_limit)) return {-kInfinity, kInfinity};
  const double h = parameters.velocity_horizon;
  return {(-joint.velocity_limit - v) / h, (joint.velocity_limit - v) / h};
}

}  // namespace

void jointAccelerationBounds(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                             const Eigen::Ref<const Eigen::VectorXd>& v, const JointLimitParameters& parameters,
                             Eigen::Ref<Eigen::VectorXd> lb, Eigen::Ref<Eigen::VectorXd> ub) {
  const char* fn = "jointAccelerationBounds";
  detail::requireVector(fn, "q", q, model.nq);
  detail::requireVector(fn, "v", v, model.nv);
  detail::requireVector(fn, "lb", lb, model.nj);
  detail::requireVector(fn, "ub", ub, model.nj);
  const double T = parameters.horizon;
  const double a = parameters.max_acceleration;
  const double h = parameters.velocity_horizon;
  detail::requireParameter(std::isfinite(T) && T > 0.0, fn, "horizon", T, "a finite value > 0");
  detail::requireParameter(a > 0.0, fn, "max_acceleration", a, "a value > 0 (kInfinity for no clipping)");
  detail::requireParameter(std::isfinite(h) && h > 0.0, fn, "velocity_horizon", h, "a finite value > 0");
  const double k = 2.0 / (T * T);
  for (JointIndex j = 0; j < model.nj; ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    const double vj = v[Model::idxV(j)];
    // Predicted position without acceleration; ±∞ limits stay ±∞ and are then clamped.
    const double drift = q[Model::idxQ(j)] + T * vj;
    const Interval velocity = velocityInterval(joint, vj, parameters);
    const double lo = std::clamp(k * (joint.lower - drift), velocity.lo, velocity.hi);
    const double hi = std::clamp(k * (joint.upper - drift), velocity.lo, velocity.hi);
    lb[j] = std::clamp(lo, -a, a);
    ub[j] = std::clamp(hi, -a, a);
  }
}

}  // namespace stride::wholebody
