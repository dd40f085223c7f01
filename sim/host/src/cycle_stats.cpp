#include "cycle_stats.hpp"

#include <stride/hqp/solver.hpp>
#include <stride/model/model.hpp>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace stride::sim::detail {

bool CommandCheck::cycle(const Model& model, const Eigen::VectorXd& qdd, const Eigen::VectorXd& tau, double t) {
  const bool finite = qdd.allFinite() && tau.allFinite();
  if (!finite) ++non_finite_;
  const auto [ratio, joint] = largestRatio(model, tau);
  max_ratio_ = std::max(max_ratio_, ratio);
  if (ratio >= 1.0 - kAtEffort) {
    ++at_effort_;
    warnAtEffort(model, t, ratio, joint);
  }
  if (!tau.allFinite()) return finite;
  if (previous_tau_.size() == tau.size() && period_ > 0)
    max_rate_ = std::max(max_rate_, (tau - previous_tau_).cwiseAbs().maxCoeff() / period_);
  previous_tau_ = tau;
  return finite;
}

std::pair<double, int> CommandCheck::largestRatio(const Model& model, const Eigen::VectorXd& tau) const {
  std::pair<double, int> largest{0.0, -1};
  for (JointIndex j = 0; j < model.nj; ++j)
    if (const double limit = model.joints[static_cast<std::size_t>(j)].effort_limit; limit > 0 && std::isfinite(limit))
      if (const double ratio = std::abs(tau[j]) / limit; ratio > largest.first) largest = {ratio, j};
  return largest;
}

void CommandCheck::warnAtEffort(const Model& model, double t, double ratio, int joint) {
  ++at_effort_since_warning_;
  if (ratio > ratio_since_warning_) ratio_since_warning_ = ratio, joint_since_warning_ = joint;
  if (t < last_warning_ + kWarningInterval - 1e-9) return;
  const double since = std::max(last_warning_, 0.0);  // the first warning covers the run from its start
  spdlog::warn("t = {:.3f} s: torque command at the URDF effort in {} cycles since t = {:.3f} s (largest |tau|/effort "
               "{:.3f}, {})",
               t, at_effort_since_warning_, since, ratio_since_warning_,
               model.joints[static_cast<std::size_t>(joint_since_warning_)].name);
  last_warning_ = t;
  at_effort_since_warning_ = 0;
  ratio_since_warning_ = 0;
  joint_since_warning_ = -1;
}

void JointVelocityCheck::cycle(const Model& model, const Eigen::VectorXd& v, double t) {
  for (JointIndex j = 0; j < model.nj; ++j) {
    const double limit = model.joints[static_cast<std::size_t>(j)].velocity_limit;
    if (!(limit > 0) || !std::isfinite(limit)) continue;
    if (const double ratio = std::abs(v[Model::idxV(j)]) / limit; ratio > max_ratio_) {
      max_ratio_ = ratio;
      joint_ = &model.joints[static_cast<std::size_t>(j)].name;
      time_ = t;
    }
  }
}

void LevelViolations::cycle(const core::Controller& c) {
  const int solver_levels = c.hierarchy().levelCount();
  for (std::size_t l = 0; l < now_.size(); ++l) {
    now_[l] = static_cast<int>(l) < solver_levels ? c.solver().violationNormSq(static_cast<int>(l)) : 0.0;
    if (now_[l] > kTolerance) ++violated_[l];
  }
}

CycleStats::CycleStats(long cycles) {
  for (auto* v : {&cycle_ms_, &solve_ms_, &model_ms_, &assembly_ms_, &post_ms_}) v->reserve(static_cast<std::size_t>(cycles));
}

void CycleStats::cycle(const core::CycleResult& r, double t) {
  if (r.over_budget) {
    ++over_budget_;
    spdlog::warn("t = {:.3f} s: the cycle took {:.3f} ms, over its cycle budget; command {}", t, r.timing.total * 1e3,
                 core::toString(r.status));
  }
  ++status_[static_cast<int>(r.status)];
  ++solver_[static_cast<int>(r.solver_status)];
  if (r.held_wrong_sign > 0) ++held_;
  // Every cycle the solver did not finish is reported with its reason (a cap is a guard, not an exit).
  if (r.solver_status != hqp::SolveStatus::Solved)
    spdlog::warn("t = {:.3f} s: {} after {} iterations, command {}: {}", t, hqp::toString(r.solver_status), r.iterations,
                 core::toString(r.status), r.message);
  else if (r.status == core::CycleStatus::Fallback)  // a term, a component or the assembly failed
    spdlog::warn("t = {:.3f} s: cycle {} fell back: {}", t, r.index, r.message);
  if (r.status == core::CycleStatus::Fallback && fallbacks_.size() < kReportedFallbacks)
    fallbacks_.push_back({r.index, t, r.message});
  if (r.timing.total * 1e3 > slowest_ms_) {
    slowest_ms_ = r.timing.total * 1e3;
    slowest_ = r.index;
    slowest_time_ = r.time;
    slowest_iterations_ = r.iterations;
    slowest_status_ = hqp::toString(r.solver_status);
  }
  if (r.iterations > most_iterations_) {
    most_iterations_ = r.iterations;
    most_iterations_cycle_ = r.index;
    most_iterations_time_ = r.time;
  }
  cycle_ms_.push_back(r.timing.total * 1e3);
  solve_ms_.push_back(r.timing.solve * 1e3);
  model_ms_.push_back(r.timing.model * 1e3);
  assembly_ms_.push_back(r.timing.assembly * 1e3);
  post_ms_.push_back(r.timing.post * 1e3);
  iterations_total_ += r.iterations;
}

void CycleStats::summarize(RunSummary& sum) const {
  sum.over_budget_cycles = over_budget_;
  sum.slowest_cycle = slowest_;
  sum.slowest_cycle_time = slowest_time_;
  sum.slowest_cycle_iterations = slowest_iterations_;
  sum.slowest_cycle_solver_status = slowest_status_;
  sum.cycle_ms = stats(cycle_ms_);
  sum.solve_ms = stats(solve_ms_);
  sum.model_ms = stats(model_ms_);
  sum.assembly_ms = stats(assembly_ms_);
  sum.post_ms = stats(post_ms_);
  sum.iterations_max = std::max(most_iterations_, 0);
  sum.iterations_max_cycle = most_iterations_cycle_;
  sum.iterations_max_time = most_iterations_time_;
  sum.iterations_mean =
      cycle_ms_.empty() ? 0 : static_cast<double>(iterations_total_) / static_cast<double>(cycle_ms_.size());
}

void Progress::cycle(long k, const core::CycleResult& r, const CycleStats& stats) {
  solve_ += r.timing.solve * 1e3;
  solve_max_ = std::max(solve_max_, r.timing.solve * 1e3);
  iter_max_ = std::max(iter_max_, r.iterations);
  ++cycles_;
  const double t = static_cast<double>(k) * period_, t_next = static_cast<double>(k + 1) * period_;
  if (std::floor(t_next + 1e-9) <= std::floor(t + 1e-9)) return;
  const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
  const long* s = stats.status();
  spdlog::info("t = {:5.1f} s  real-time factor {:.2f}  solve mean {:.3f} ms max {:.3f} ms  iterations max {}  "
               "solved/degraded/fallback {}/{}/{}",
               t_next, cycles_ * period_ / std::max(wall, 1e-9), solve_ / std::max<long>(cycles_, 1), solve_max_, iter_max_,
               s[0], s[1], s[2]);
  start_ = Clock::now();
  solve_ = solve_max_ = 0;
  iter_max_ = 0;
  cycles_ = 0;
}

Stats stats(std::vector<double> x) {
  Stats s;
  if (x.empty()) return s;
  std::sort(x.begin(), x.end());
  s.mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  auto pct = [&](double p) {
    return x[std::min(x.size() - 1, static_cast<std::size_t>(std::floor(p * static_cast<double>(x.size() - 1) + 0.5)))];
  };
  s.p50 = pct(0.5);
  s.p99 = pct(0.99);
  s.max = x.back();
  return s;
}

}  // namespace stride::sim::detail
