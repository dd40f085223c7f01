// A reloaded hierarchy taken over by the running loop, with its ramp and torque steps.
#include "hierarchy_switch.hpp"

#include <stride/core/robot_model.hpp>
#include <stride/sim/timeline.hpp>

#include <algorithm>
#include <cmath>
#include <set>

namespace stride::sim::detail {

std::string reloadMismatch(const core::Controller& fresh, const Scenario& sc, const Model& model, EngineKind engine,
                           const VectorMirrors& mirrors) {
  const core::RobotModel* robot = nullptr;
  try {
    robot = &fresh.component<core::RobotModel>(sc.robot);
  } catch (const std::exception& e) {
    return "its robot '" + sc.robot + "' (the scenario's <controller robot>): " + e.what();
  }
  const Model& m = robot->model();
  bool same = m.nq == model.nq && m.nv == model.nv && m.joints.size() == model.joints.size();
  for (std::size_t j = 0; same && j < m.joints.size(); ++j) same = m.joints[j].name == model.joints[j].name;
  if (!same) return "its robot is not the running one (" + m.source + ": other joints); a reload keeps the robot";
  bool has_block = false;
  for (const auto& v : fresh.variables()) has_block = has_block || v.name == sc.acceleration;
  if (!has_block) return "it has no variable block '" + sc.acceleration + "' (the scenario's <controller acceleration>)";
  if (engine == EngineKind::Ode) {
    try {
      (void)fresh.namedVector(sc.torque_output, true);
    } catch (const std::exception& e) {
      return "it has no torque output '" + sc.torque_output + "', which the ode engine is driven by: " + e.what();
    }
  }
  if (const auto dot = sc.outputs.target.find('.'); dot != std::string::npos) {
    try {
      (void)fresh.parameter(sc.outputs.target.substr(0, dot), sc.outputs.target.substr(dot + 1));
    } catch (const std::exception& e) {
      return "it has no hand target '" + sc.outputs.target + "' (the scenario's <outputs target>): " + e.what();
    }
  }
  return mirrors.missingIn(fresh);
}

HierarchySwitch::HierarchySwitch(const Scenario& sc, double period, int tau_size)
    : sc_(sc), period_(period), last_tau_(Eigen::VectorXd::Zero(tau_size)), last_gap_(last_tau_), last_dev_(last_tau_),
      gap_(last_tau_), dev_(last_tau_), old_tau_value_(last_tau_) {}

std::string HierarchySwitch::begin(core::Controller& controller, std::unique_ptr<core::Controller> fresh, double ramp,
                                   const std::vector<TimelineEntry>& timeline, VectorMirrors& mirrors, double t) {
  std::set<std::string> skipped;
  for (const TimelineEntry& e : timeline) {
    if (e.time > t + 1e-9) continue;
    try {
      applyParameterChange(*fresh, e.object, e.parameter, e.value);
    } catch (const std::exception&) {
      skipped.insert(e.object + "." + e.parameter);
    }
  }
  controller.swap(*fresh);  // `fresh` now holds the previous hierarchy
  mirrors.rebind(controller);
  cycles_ = std::max(1, static_cast<int>(std::lround(ramp / period_)));
  done_ = 0;
  first_ = true;
  report_ = SwitchReport{};
  report_.time = t;
  report_.ramp_cycles = cycles_;
  report_.before = *std::max_element(recent_steps_.begin(), recent_steps_.end());
  old_ = std::move(fresh);
  try {
    old_tau_ = &old_->namedVector(sc_.torque_output, true);
  } catch (const std::exception&) {
    old_tau_ = nullptr;  // the ideal engine without torques: q̈ alone is blended
  }
  std::string note;
  for (const auto& s : skipped) {
    if (!note.empty()) note += ", ";
    note += s;
  }
  return note.empty() ? note : "not applied again (the new hierarchy has no such parameter): " + note;
}

double HierarchySwitch::maxAbsDiff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  return a.size() == b.size() && a.size() > 0 ? (a - b).cwiseAbs().maxCoeff() : 0.0;
}

void HierarchySwitch::blend(const core::RobotState& state, double t, Eigen::VectorXd& qdd, Eigen::VectorXd& tau) {
  if (old_) {
    old_->update(state, t);
    const auto old_qdd = old_->value(sc_.acceleration);
    if (old_tau_) old_tau_value_ = old_tau_->data.head(std::min<Eigen::Index>(old_tau_->size, tau.size()));
    // Cycle j of n takes j / n of the new command (the n-th is the new one alone).
    const double alpha = static_cast<double>(++done_) / static_cast<double>(cycles_);
    gap_ = tau - old_tau_value_;
    dev_ = alpha * gap_;
    if (first_) {
      last_gap_ = gap_;
      last_dev_.setZero();
      report_.jump = gap_.cwiseAbs().maxCoeff();
    }
    report_.step = std::max(report_.step, maxAbsDiff(dev_, last_dev_));
    if (first_) report_.first = report_.step;
    report_.bound = std::max(report_.bound, gap_.cwiseAbs().maxCoeff() / cycles_ + maxAbsDiff(gap_, last_gap_));
    report_.at_once = std::max({report_.at_once, report_.jump, maxAbsDiff(gap_, last_gap_)});
    last_gap_ = gap_;
    last_dev_ = dev_;
    if (old_qdd.size() == qdd.size()) qdd = (1.0 - alpha) * old_qdd + alpha * qdd;
    if (old_tau_) tau = old_tau_value_ + dev_;
  }
  const double step = have_last_ ? maxAbsDiff(tau, last_tau_) : 0.0;
  if (old_) report_.run_step = std::max(report_.run_step, step);
  recent_steps_[recent_next_] = step;
  recent_next_ = (recent_next_ + 1) % recent_steps_.size();
  last_tau_ = tau;
  have_last_ = true;
  first_ = false;
  if (old_ && done_ >= cycles_) {
    old_.reset();  // the previous hierarchy's end (it frees what it holds)
    report_ready_ = true;
  }
}

bool HierarchySwitch::finished(SwitchReport& report) {
  if (!report_ready_) return false;
  report = report_;
  report_ready_ = false;
  return true;
}

}  // namespace stride::sim::detail
