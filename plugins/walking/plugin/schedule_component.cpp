#include "schedule_component.hpp"

#include <stride/core/robot_model.hpp>
#include <stride/walking/parameters.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stride::walking::plugin {

using namespace stride::core;

ScheduleComponent::Parameters ScheduleComponent::declare(ParameterSchema& s) {
  return {
      .robot = s.component<RobotInterface>("robot").value("robot")
                   .doc("the robot (its frames are checked against the sole frames)"),
      .step_duration = s.real("step_duration").value(0.8).positive().unit("s")
                           .doc("T_s: duration of one step, single + double support"),
      .double_support = s.real("double_support").value(0.1).positive().unit("s")
                            .doc("T_d: transitional double support after each touchdown (< step_duration)"),
      .start_delay = s.real("start_delay").value(0.2).positive().unit("s")
                         .doc("D0: initial double support (standing start) before the first lift-off"),
      .first_swing = s.choice("first_swing", footWords()).value("left").doc("foot that lifts first"),
      .start_time = s.real("start_time").value(0.0).unit("s").live()
                        .doc("controller time at which the schedule starts (t_s = time - start_time)"),
      .gait = s.choice("gait", gaitWords()).value("walk")
                  .doc("walk (step from start_time on, forever) or on_demand (stand; step when the walking preview "
                       "asks, stand again when it may)"),
      .step_lead = s.real("step_lead").value(0.1).positive().unit("s")
                       .doc("on_demand: time from a demanded step to its lift-off (0 < step_lead <= start_delay)"),
      .samples = s.integer("samples").value(16).min(1).doc("N: number of preview samples"),
      .sampling_period = s.real("sampling_period").value(0.1).positive().unit("s")
                             .doc("T: nominal preview sampling interval"),
      .sampling_policy = s.choice("sampling_policy", samplingPolicyWords()).value("shrink_first_interval")
                             .doc("shrink_first_interval (grid anchored to the step timing) or shift_whole_horizon "
                                  "(t_k = t + kT)"),
      .left_sole = s.frame("left_sole").value("l_sole")
                       .doc("frame of the left sole surface (z normal, origin = footstep position)"),
      .right_sole = s.frame("right_sole").value("r_sole").doc("frame of the right sole surface"),
      .left_sole_rectangle = s.vector("left_sole_rectangle").value(Eigen::VectorXd()).unit("m")
                                 .doc("left sole rectangle x_min x_max y_min y_max in its frame (empty: the robot "
                                      "description's <contacts>)"),
      .right_sole_rectangle = s.vector("right_sole_rectangle").value(Eigen::VectorXd()).unit("m")
                                  .doc("right sole rectangle x_min x_max y_min y_max in its frame (empty: the robot "
                                       "description's <contacts>)")};
}

StepTiming ScheduleComponent::timingFrom(SetupContext& ctx, const Parameters& p, Foot first_swing) {
  StepTiming t;
  t.step_duration = *ctx.get(p.step_duration);
  t.double_support = *ctx.get(p.double_support);
  t.initial_double_support = *ctx.get(p.start_delay);
  t.first_swing = first_swing;
  return t;
}

PreviewSampling ScheduleComponent::samplingFrom(SetupContext& ctx, const Parameters& p) {
  PreviewSampling s;
  s.samples = *ctx.get(p.samples);
  s.period = *ctx.get(p.sampling_period);
  s.policy = samplingPolicyNamed(*ctx.get(p.sampling_policy));
  return s;
}

namespace {
/// The surface `name` on the frame of parameter `frame`: its rectangle from `rectangle`, or else from the robot
/// description's `<contacts><surface>` on that frame.
plugins::ContactSurface makeSurface(SetupContext& ctx, const core::RobotDescription& description, const char* name,
                                    ParamKey<std::string> frame, ParamKey<Eigen::VectorXd> rectangle) {
  plugins::ContactSurface c;
  c.name = name;
  c.frame = *ctx.get(frame);
  const Eigen::VectorXd& r = *ctx.get(rectangle);
  if (r.size() == 4) {
    c.x_min = r(0);
    c.x_max = r(1);
    c.y_min = r(2);
    c.y_max = r(3);
  } else if (r.size() != 0) {
    ctx.fail(rectangle, "needs 4 values (x_min x_max y_min y_max) or none, got " + std::to_string(r.size()));
  } else if (const core::DescriptionSurface* s = description.surfaceOnFrame(c.frame)) {
    c.x_min = s->x_min;
    c.x_max = s->x_max;
    c.y_min = s->y_min;
    c.y_max = s->y_max;
  } else {
    ctx.fail(rectangle, "is empty and the robot description " +
                            (description.file.empty() ? std::string("is not given") : "'" + description.file + "'") +
                            " has no <contacts><surface frame=\"" + c.frame + "\"> with a <rectangle>: give the rectangle");
  }
  if (!(c.x_min < 0.0 && c.x_max > 0.0 && c.y_min < 0.0 && c.y_max > 0.0))
    ctx.fail(rectangle, "must contain the frame origin (x_min < 0 < x_max, y_min < 0 < y_max)");
  return c;
}
}  // namespace

ScheduleComponent::ScheduleComponent(SetupContext& ctx, const Parameters& p)
    : schedules_{StepSchedule(timingFrom(ctx, p, Foot::Left), samplingFrom(ctx, p)),
                 StepSchedule(timingFrom(ctx, p, Foot::Right), samplingFrom(ctx, p))},
      first_swing_(footNamed(*ctx.get(p.first_swing)) == Foot::Left ? 0 : 1),
      start_time_(ctx.get(p.start_time)),
      on_demand_(onDemandNamed(*ctx.get(p.gait))),
      standing_(on_demand_),
      step_lead_(*ctx.get(p.step_lead)) {
  checkStepLead(ctx, p);
  const auto* model = dynamic_cast<const RobotModel*>(&ctx.get(p.robot));
  static const core::RobotDescription kNone;
  const core::RobotDescription& description = model ? model->description() : kNone;
  surfaces_[kLeftSurface] = makeSurface(ctx, description, "left_sole", p.left_sole, p.left_sole_rectangle);
  surfaces_[kRightSurface] = makeSurface(ctx, description, "right_sole", p.right_sole, p.right_sole_rectangle);
  schedule().reserve(horizon_);
  computeHorizon();
}

void ScheduleComponent::checkStepLead(SetupContext& ctx, const Parameters& p) const {
  const double delay = schedule().timing().initial_double_support, T = schedule().sampling().period;
  if (step_lead_ > delay + 1e-12)
    ctx.fail(p.step_lead, "must be at most start_delay (" + std::to_string(delay) + " s)");
  if (schedule().sampling().policy == SamplingPolicy::ShrinkFirstInterval &&
      std::abs(step_lead_ / T - std::round(step_lead_ / T)) > 1e-9)
    ctx.fail(p.step_lead, "must be a multiple of sampling_period (" + std::to_string(T) +
                              " s) under shrink_first_interval: the walk's grid is anchored to its lift-off");
}

void ScheduleComponent::computeHorizon() {
  if (standing_) schedule().standingHorizon(now_, horizon_);
  else schedule().horizon(time_, horizon_);
}

void ScheduleComponent::update(const CycleInput& in) {
  now_ = in.time;
  if (standing_) time_ = 0.0;
  else time_ = std::max(0.0, in.time - (on_demand_ ? origin_ : *start_time_)) + advance_;
  computeHorizon();
}

void ScheduleComponent::demandStep(double time, Foot swing) {
  if (!standing_) throw std::logic_error("step_schedule: a step was demanded while walking");
  standing_ = false;
  first_swing_ = swing == Foot::Left ? 0 : 1;
  advance_ = 0.0;
  time_ = schedule().timing().initial_double_support - step_lead_;
  origin_ = time - time_;
  now_ = time;
  computeHorizon();
}

void ScheduleComponent::stand() {
  if (!on_demand_ || standing_ || horizon_.now.phase == Phase::Single)
    throw std::logic_error("step_schedule: stand() needs an on-demand walk with both feet on the ground");
  standing_ = true;
  time_ = 0.0;
  advance_ = 0.0;
  computeHorizon();
}

void ScheduleComponent::advance(double dt) {
  if (!(dt >= 0.0)) throw std::invalid_argument("step_schedule: the clock only moves ahead, got " + std::to_string(dt));
  advance_ += dt;
  total_advance_ += dt;
  time_ += dt;
  computeHorizon();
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
