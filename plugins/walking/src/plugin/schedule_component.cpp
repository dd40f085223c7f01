#include "schedule_component.hpp"

#include <algorithm>
#include <stdexcept>

namespace stride::walking::plugin {

using namespace stride::core;

void ScheduleComponent::declare(ParameterSchema& s) {
  s.component("robot").value("robot").doc("the robot (its frames are checked against the sole frames)");
  s.real("step_duration").value(0.8).unit("s").doc("T_s: duration of one step, single + double support");
  s.real("double_support").value(0.1).unit("s").doc("T_d: transitional double support after each touchdown");
  s.real("start_delay").value(0.2).unit("s").doc("D0: initial double support (standing start) before the first lift-off");
  s.string("first_swing").value("left").doc("foot that lifts first: left or right");
  s.real("start_time").value(0.0).unit("s").doc("controller time at which the schedule starts (t_s = time - start_time)");
  s.integer("samples").value(16).doc("N: number of preview samples");
  s.real("sampling_period").value(0.1).unit("s").doc("T: nominal preview sampling interval");
  s.string("sampling_policy").value("shrink_first_interval")
      .doc("shrink_first_interval (grid anchored to the step timing) or shift_whole_horizon (t_k = t + kT)");
  s.frame("left_sole").value("l_sole").doc("frame of the left sole surface (z normal, origin = footstep position)");
  s.frame("right_sole").value("r_sole").doc("frame of the right sole surface");
  s.vector("left_sole_rectangle").value(Eigen::VectorXd((Eigen::VectorXd(4) << -0.100, 0.130, -0.056, 0.075).finished()))
      .fixedSize(4).unit("m").doc("left sole rectangle x_min x_max y_min y_max in its frame (HRP-2 description)");
  s.vector("right_sole_rectangle").value(Eigen::VectorXd((Eigen::VectorXd(4) << -0.100, 0.130, -0.075, 0.056).finished()))
      .fixedSize(4).unit("m").doc("right sole rectangle x_min x_max y_min y_max in its frame (HRP-2 description)");
}

StepTiming ScheduleComponent::timingFrom(SetupContext& ctx) {
  StepTiming t;
  t.step_duration = *ctx.param<double>("step_duration");
  t.double_support = *ctx.param<double>("double_support");
  t.initial_double_support = *ctx.param<double>("start_delay");
  const std::string& f = *ctx.param<std::string>("first_swing");
  if (f == "left") t.first_swing = Foot::Left;
  else if (f == "right") t.first_swing = Foot::Right;
  else ctx.fail("first_swing must be 'left' or 'right', got '" + f + "'");
  return t;
}

PreviewSampling ScheduleComponent::samplingFrom(SetupContext& ctx) {
  PreviewSampling s;
  s.samples = *ctx.param<int>("samples");
  s.period = *ctx.param<double>("sampling_period");
  const std::string& p = *ctx.param<std::string>("sampling_policy");
  if (p == "shrink_first_interval") s.policy = SamplingPolicy::ShrinkFirstInterval;
  else if (p == "shift_whole_horizon") s.policy = SamplingPolicy::ShiftWholeHorizon;
  else ctx.fail("sampling_policy must be 'shrink_first_interval' or 'shift_whole_horizon', got '" + p + "'");
  return s;
}

namespace {
StepSchedule makeSchedule(SetupContext& ctx, const StepTiming& t, const PreviewSampling& s) {
  try {
    return StepSchedule(t, s);
  } catch (const std::invalid_argument& e) {
    ctx.fail(e.what());
  }
  throw std::logic_error("unreachable");
}

plugins::ContactSurface makeSurface(SetupContext& ctx, const char* name, const char* frame_param,
                                    const char* rect_param) {
  plugins::ContactSurface c;
  c.name = name;
  c.frame = *ctx.param<std::string>(frame_param);
  const Eigen::VectorXd& r = *ctx.param<Eigen::VectorXd>(rect_param);
  c.x_min = r(0);
  c.x_max = r(1);
  c.y_min = r(2);
  c.y_max = r(3);
  if (!(c.x_min < 0.0 && c.x_max > 0.0 && c.y_min < 0.0 && c.y_max > 0.0))
    ctx.fail(std::string(rect_param) + " must contain the frame origin (x_min < 0 < x_max, y_min < 0 < y_max)");
  return c;
}
}  // namespace

ScheduleComponent::ScheduleComponent(SetupContext& ctx)
    : schedule_(makeSchedule(ctx, timingFrom(ctx), samplingFrom(ctx))), start_time_(ctx.param<double>("start_time")) {
  auto& robot = ctx.component<RobotInterface>("robot");
  (void)robot;
  surfaces_[kLeftSurface] = makeSurface(ctx, "left_sole", "left_sole", "left_sole_rectangle");
  surfaces_[kRightSurface] = makeSurface(ctx, "right_sole", "right_sole", "right_sole_rectangle");
  schedule_.reserve(horizon_);
  schedule_.horizon(0.0, horizon_);
}

void ScheduleComponent::update(const CycleInput& in) {
  time_ = std::max(0.0, in.time - *start_time_);
  schedule_.horizon(time_, horizon_);
}

void ScheduleComponent::onParameterChanged(std::string_view name) {
  if (name != "start_time")
    throw std::invalid_argument("parameter '" + std::string(name) +
                                "' of step_schedule is fixed at load time (only start_time may change)");
}

bool ScheduleComponent::inSupport(int i) const {
  const GaitState& g = horizon_.now;
  if (g.phase != Phase::Single) return true;
  return i == surfaceOf(g.support_foot);
}

int ScheduleComponent::swingSurface() const {
  const GaitState& g = horizon_.now;
  return g.phase == Phase::Single ? surfaceOf(g.swing_foot) : -1;
}

double ScheduleComponent::swingTimeLeft() const {
  const GaitState& g = horizon_.now;
  return g.phase == Phase::Single ? g.phase_remaining : 0.0;
}

}  // namespace stride::walking::plugin
