#include "host_trackers.hpp"

#include <algorithm>
#include <limits>

namespace stride::sim::detail {

HostTrackers::HostTrackers(const Scenario& sc, const core::Controller& c, const core::RobotModel& robot, const Model& model,
                           Data& data, EngineKind engine, double period, long cycles, const std::filesystem::path& out)
    : controller(c), sc(sc), engine_kind(engine), period(period), frames(resolveFrames(sc, model)),
      target(resolveTarget(sc, c)), levels(c.levels()),
      measurer(model, data, frames, target, mirrors.mirror(optionalVector(c, sc.outputs.planned_cop)), engine),
      support(soleRectangles(robot.description(), sc.outputs.feet), frames.feet, period),
      plan(mirrors.mirror(optionalVector(c, sc.outputs.footsteps)), mirrors.mirror(optionalVector(c, sc.outputs.footstep_plan)),
           sc.outputs, out),
      landings(sc.pushes, period), recovery(sc), hand(sc.outputs.settle_time), command(period), stats(cycles),
      violations(levels.size()), drift(cycles), obstacles(sc.obstacles), contact_mismatch(sc, c, mirrors) {}

void HostTrackers::cycle(CycleValues& v, const core::CycleResult& r, const Engine& engine) {
  stats.cycle(r, v.t);
  const Measured& m = v.measured;
  measurer.measure(controller, engine, v.state, v.qdd, v.measured);
  plan.cycle(v.t);
  landings.takePlans(v.k, v.t, plan);
  support.cycle(v.k, measurer.data(), m.contact, m.copForSupport());
  landings.touchdowns(v.t, support.touchdowns());
  drift.cycle(v.state.q.head<2>(), m.com.head<2>());
  recovery.cycle(v.t, m.com, m.comv, support, r.timing.total * 1e3);
  if (target.any()) hand.cycle(v.t, m.target, m.hand_error);
  contact_mismatch.cycle(v.t);
}

bool HostTrackers::fell(const CycleValues& v, bool diverged, const Engine& engine) {
  const FallInputs in{diverged, v.measured.com.z(), v.measured.tilt, engine.nonFootContact()};
  return fall.check(v.t, in, [&engine] { return engine.nonFootContactLink(); });
}

void HostTrackers::summarize(RunSummary& sum) {
  plan.close();
  stats.summarize(sum);
  sum.steps_taken = support.steps();
  sum.cop_inside_support_ratio = support.copInsideRatio();
  sum.final_hand_error = hand.finalError();
  sum.max_hand_error_after_settle = hand.maxErrorAfterSettle();
  sum.non_finite_commands = command.nonFinite();
  sum.max_torque_ratio = command.maxTorqueRatio();
  sum.max_torque_rate = command.maxTorqueRate();
  sum.at_effort_cycles = command.atEffortCycles();
  sum.max_velocity_ratio = velocity.maxRatio();
  sum.max_velocity_joint = velocity.joint();
  sum.max_velocity_time = velocity.time();
  sum.fell = fall.fell();
  sum.fall_reason = fall.reason();
  sum.fall_link = fall.link();
  sum.fall_time = fall.time();
  sum.min_obstacle_distance = obstacles.min();
  sum.min_obstacle_distance_time = obstacles.minTime();
  sum.min_obstacle_distance_link = obstacles.minLink();
  double last_pulse_end = -std::numeric_limits<double>::infinity();
  for (const auto& p : sc.pushes) last_pulse_end = std::max(last_pulse_end, p.time + p.duration);
  const RecoveryReport* r = recovery.report();
  sum.survived = !sum.fell && (!r || (sum.simulated_time >= last_pulse_end + kSurvivalAfterPush - 1e-9 && r->settled));
}

ColumnSources HostTrackers::columnSources(const Scenario& s, const Model& model, const Data& data, const core::Controller& c,
                                          const Engine& engine) {
  return ColumnSources{s, model, data, frames, c, engine, support, obstacles, violations, levels, mirrors};
}

SummaryInputs HostTrackers::summaryInputs(const Scenario& s, const RunOptions& opt, const Engine& engine, double duration,
                                          double wall_s) const {
  // Base and CoM drift: the start against the mean over the last drift_window of the run.
  const double window = s.outputs.drift_window / period;
  return SummaryInputs{s, opt, engine_kind, period, duration, engine, levels, stats, violations, hand, support, landings,
                       recovery, obstacles, contact_mismatch, drift.base(window), drift.com(window), wall_s};
}

}  // namespace stride::sim::detail
