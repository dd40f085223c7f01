// A scenario stepped by the caller: the host loop's cycle without the log, trackers and summary.
#include <stride/sim/session.hpp>

#include "host_setup.hpp"

#include <stride/sim/timeline.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::sim {

Session::Session(Scenario scenario, std::optional<EngineKind> engine)
    : scenario_(std::move(scenario)),
      kind_(engine.value_or(scenario_.engine)),
      period_(detail::controlPeriod(scenario_, RunOptions{})) {
  if (!scenario_.reloads.empty())
    throw ScenarioError(scenario_.file + ":" + std::to_string(scenario_.reloads.front().line) +
                        ": <reload>: a stepped session does not switch hierarchies (a whole run does: runScenario, "
                        "stride.sim.run)");
  reset();
}

Session::~Session() = default;

void Session::reset() {
  engine_.reset();  // the engine holds the controller's model
  // A saved session's controller is a copy read as the file it stands for (and its includes from copies).
  controller_ = scenario_.hierarchy_as.empty()
                    ? std::make_unique<core::Controller>(scenario_.hierarchy)
                    : std::make_unique<core::Controller>(
                          detail::scenarioDocument(scenario_, detail::readHierarchyText(scenario_.hierarchy)));
  robot_ = &controller_->component<core::RobotModel>(scenario_.robot);
  (void)detail::resolveFrames(scenario_, robot_->model());
  tau_output_ = detail::torqueOutput(scenario_, *controller_, kind_);
  state_ = detail::initialState(scenario_, *controller_, *robot_);
  engine_ = detail::makeEngine(scenario_, RunOptions{}, kind_, robot_->model(), state_);
  engine_->state(state_.q, state_.v);
  qdd_.setZero(robot_->model().nv);
  tau_.setZero(robot_->model().nj);
  next_entry_ = 0;
  cycles_ = 0;
  broken_ = false;
}

const core::CycleResult& Session::step() {
  if (broken_) throw std::runtime_error("the simulation stopped at t = " + std::to_string(time()) + " s; call reset()");
  const double t = static_cast<double>(cycles_) * period_;
  for (; next_entry_ < scenario_.timeline.size() && scenario_.timeline[next_entry_].time <= t + 1e-9; ++next_entry_)
    applyTimelineEntry(*controller_, scenario_, scenario_.timeline[next_entry_]);
  const core::CycleResult& r = controller_->update(state_, t);
  qdd_ = controller_->value(scenario_.acceleration);
  if (tau_output_) tau_ = tau_output_->data.head(tau_output_->size);
  if (!qdd_.allFinite() || !tau_.allFinite()) {
    broken_ = true;
    throw std::runtime_error("t = " + std::to_string(t) + " s: the controller's command is not finite (status " +
                             core::toString(r.status) + ": " + r.message + ")");
  }
  try {
    engine_->advance(qdd_, tau_, period_);
  } catch (const std::exception& e) {
    broken_ = true;
    throw std::runtime_error("t = " + std::to_string(t) + " s: the simulation diverged: " + e.what());
  }
  engine_->state(state_.q, state_.v);
  ++cycles_;
  return r;
}

void Session::addPush(const Push& push) {
  if (!robot_->model().hasFrame(push.body))
    throw std::invalid_argument("push body '" + push.body + "' is not a frame of " + robot_->model().name);
  if (push.time < time() - 1e-9)
    throw std::invalid_argument("a push at t = " + std::to_string(push.time) + " s is in the past (the time is " +
                                std::to_string(time()) + " s)");
  if (!(push.duration > 0) || !push.impulse.allFinite())
    throw std::invalid_argument("a push needs a finite impulse and a duration > 0 s");
  engine_->addPush(push);
}

}  // namespace stride::sim
