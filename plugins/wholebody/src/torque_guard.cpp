#include "stride/wholebody/torque_guard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "checks.hpp"

namespace stride::wholebody {
namespace {

/// τ moved into [prev − r Δt, prev + r Δt] (unchanged without a finite previous value or step).
void limitChange(double previous, double step, double& tau) {
  if (std::isfinite(previous) && std::isfinite(step)) tau = std::clamp(tau, previous - step, previous + step);
}

}  // namespace

TorqueGuardReport guardTorques(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& previous,
                               const TorqueGuardParameters& parameters, double dt, Eigen::Ref<Eigen::VectorXd> tau) {
  const double max_rate = parameters.max_rate;
  const char* fn = "guardTorques";
  detail::requireVector(fn, "previous", previous, model.nj);
  detail::requireVector(fn, "tau", tau, model.nj);
  detail::requireParameter(max_rate > 0.0, fn, "max_rate", max_rate, "a value > 0 (infinity for no rate limit)");
  detail::requireParameter(dt >= 0.0, fn, "dt", dt, "a value >= 0");
  // Δt = 0 (the first cycle): nothing to compare with, no rate limit.
  const double step = dt > 0.0 ? max_rate * dt : std::numeric_limits<double>::infinity();
  TorqueGuardReport report;
  for (JointIndex j = 0; j < model.nj; ++j) {
    double& t = tau[j];
    if (!std::isfinite(t)) continue;
    const double limit = model.joints[static_cast<std::size_t>(j)].effort_limit;
    if (std::isfinite(limit) && limit > 0.0) {
      const double ratio = std::abs(t) / limit;
      if (ratio > report.max_effort_ratio) {
        report.max_effort_ratio = ratio;
        if (ratio > 1.0) report.worst_joint = j;
      }
    }
    const bool above_effort = parameters.effort_limits && std::isfinite(limit) && std::abs(t) > limit;
    const double effort_only = above_effort ? std::clamp(t, -limit, limit) : t;
    limitChange(previous[j], step, t);
    if (parameters.effort_limits && std::isfinite(limit)) t = std::clamp(t, -limit, limit);
    if (above_effort) ++report.effort_clamped;
    if (t != effort_only) ++report.rate_limited;
  }
  return report;
}

}  // namespace stride::wholebody
