#include "stride/wholebody/joint_limits.hpp"

#include <algorithm>
#include <cmath>

#include "checks.hpp"

namespace stride::wholebody {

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
  detail::requireParameter(std::isfinite(T) && T > 0.0, fn, "horizon", T, "a finite value > 0");
  detail::requireParameter(a > 0.0, fn, "max_acceleration", a, "a value > 0 (kInfinity for no clipping)");
  const double k = 2.0 / (T * T);
  for (JointIndex j = 0; j < model.nj; ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    // Predicted position without acceleration; ±∞ limits stay ±∞ and are then clamped to ±a_max.
    const double drift = q[Model::idxQ(j)] + T * v[Model::idxV(j)];
    const double lo = k * (joint.lower - drift);
    const double hi = k * (joint.upper - drift);
    lb[j] = std::clamp(lo, -a, a);
    ub[j] = std::clamp(hi, -a, a);
  }
}

}  // namespace stride::wholebody
