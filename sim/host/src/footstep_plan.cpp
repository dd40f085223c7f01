#include "footstep_plan.hpp"

#include <algorithm>
#include <cmath>

namespace stride::sim::detail {

FootstepPlan::FootstepPlan(const core::NamedVector* footsteps, const core::NamedVector* plan,
                           const ScenarioOutputs& outputs, const std::filesystem::path& out)
    : footsteps_(footsteps), plan_(plan) {
  for (const auto& f : outputs.plan_feet)
    plan_foot_.push_back(static_cast<int>(std::find(outputs.feet.begin(), outputs.feet.end(), f) - outputs.feet.begin()));
  if (footsteps_ || plan_) file_.reset(std::fopen((out / "footsteps_plan.csv").c_str(), "w"));
  now_.reserve(16);
  before_.reserve(16);
}

void FootstepPlan::cycle(double t) {
  before_.swap(now_);
  now_.clear();
  const core::NamedVector* source = plan_ ? plan_ : footsteps_;
  if (!source) return;
  const auto plan = source->data.head(source->size);
  if (file_ && (plan.size() != last_.size() || plan != last_)) {
    std::fprintf(file_.get(), "%.6f", t);
    for (int i = 0; i < plan.size(); ++i) std::fprintf(file_.get(), ",%.9g", plan[i]);
    std::fputc('\n', file_.get());
    last_ = plan;
  }
  if (plan_) {
    for (int i = 0; i + 2 < plan.size(); i += 3) {
      const long f = std::lround(plan[i + 2]);
      const int foot = f >= 0 && f < static_cast<long>(plan_foot_.size()) ? plan_foot_[static_cast<std::size_t>(f)] : -1;
      if (std::isfinite(plan[i]) && std::isfinite(plan[i + 1])) now_.push_back({plan[i], plan[i + 1], static_cast<double>(foot)});
    }
  } else if (plan.size() >= 2) {
    now_.push_back({plan[0], plan[1], -1.0});
  }
}

PushLandings::PushLandings(const std::vector<Push>& pushes, double period)
    : pushes_(pushes), period_(period), plan_at_push_(pushes.size()), taken_(pushes.size(), false),
      landings_(pushes.size()) {}

void PushLandings::takePlans(long k, double t, const FootstepPlan& plan) {
  while (next_ < pushes_.size() && pushes_[next_].time <= t + 1e-9) {
    plan_at_push_[next_] = k > 0 ? plan.before() : plan.now();
    taken_[next_] = true;
    ++next_;
  }
}

void PushLandings::touchdowns(double t, const std::vector<Touchdown>& touchdowns) {
  // The contact flags seen at t are those at the end of the period before, so a touch-down seen at t
  // happened during (t − T, t]. One in the push's own period cannot have been adapted (and the plan at the
  // push already treats that foot as landed): the first landing counted is seen later than one period
  // after the push.
  for (const Touchdown& td : touchdowns)
    for (std::size_t j = 0; j < pushes_.size(); ++j) {
      PushLanding& L = landings_[j];
      if (!taken_[j] || L.seen || pushes_[j].time + period_ >= t - 1e-9) continue;
      L.seen = true;
      L.time = t;
      L.foot = static_cast<int>(td.foot);
      L.landed = td.at;
      for (const auto& step : plan_at_push_[j])
        if (step[2] < 0 || static_cast<std::size_t>(step[2]) == td.foot) {
          L.planned = Eigen::Vector2d(step[0], step[1]);
          break;
        }
      L.shift = (L.landed - L.planned).norm();  // NaN when the plan had no step of this foot
    }
}

}  // namespace stride::sim::detail
