// Component `step_schedule`: the fixed-timing support sequence (stride::walking::StepSchedule) of the
// controller, published to the whole-body family as stride::plugins::SupportState and to the walking
// preview as the sampled horizon of the current cycle.
#pragma once

#include <stride/core/plugin.hpp>
#include <stride/core/robot.hpp>
#include <stride/plugins/support_state.hpp>
#include <stride/walking/step_schedule.hpp>

#include <array>

namespace stride::walking::plugin {

/// Surfaces: index 0 = left sole, 1 = right sole (SupportState::surface).
inline constexpr int kLeftSurface = 0;
inline constexpr int kRightSurface = 1;
/// Surface index of a foot.
constexpr int surfaceOf(Foot f) { return f == Foot::Left ? kLeftSurface : kRightSurface; }

/// The step schedule of one controller. Each cycle: gait state and preview horizon at the cycle's time
/// t_s = max(0, time − start_time) + advance, where advance is the sum of the clock advances that the
/// step-timing adaptation made (0 at fixed timing).
///
/// gait = on_demand (steps on demand): the controller starts standing (StepSchedule::standingHorizon: both
/// feet on the ground, no lift-off ahead). demandStep() starts a walk whose first lift-off comes
/// `step_lead` later, with the swing foot asked for: t_s = time − origin + advance with the origin set so
/// that t_s = D₀ − step_lead at the demand. stand() ends it (after a touchdown, both feet on the ground).
/// Who demands and when is the walking preview's policy (point_mass_preview, `stand_margin`). Support: both soles in the initial and transitional double supports,
/// the support foot alone in single support.
class ScheduleComponent final : public core::Component, public plugins::SupportState {
 public:
  struct Parameters {
    core::ComponentKey<core::RobotInterface> robot;
    core::ParamKey<double> step_duration, double_support, start_delay;
    core::ParamKey<std::string> first_swing;
    core::ParamKey<double> start_time;
    core::ParamKey<std::string> gait;
    core::ParamKey<double> step_lead;
    core::ParamKey<int> samples;
    core::ParamKey<double> sampling_period;
    core::ParamKey<std::string> sampling_policy, left_sole, right_sole;
    core::ParamKey<Eigen::VectorXd> left_sole_rectangle, right_sole_rectangle;
  };
  static Parameters declare(core::ParameterSchema& s);
  ScheduleComponent(core::SetupContext& ctx, const Parameters& p);

  void update(const core::CycleInput& in) override;

  // SupportState
  int surfaceCount() const override { return 2; }
  const plugins::ContactSurface& surface(int i) const override { return surfaces_[static_cast<std::size_t>(i)]; }
  bool inSupport(int i) const override;
  int swingSurface() const override;
  double swingTimeLeft() const override;

  /// The schedule of the current walk (timing and sampling; its first_swing is the current walk's).
  const StepSchedule& schedule() const { return schedules_[first_swing_]; }
  /// gait = on_demand.
  bool onDemand() const { return on_demand_; }
  /// Standing (on demand, no walk going on).
  bool standing() const { return standing_; }
  /// On demand and standing: starts a walk at controller time `time` (this cycle's), `swing` lifting
  /// step_lead later; recomputes this cycle's horizon. No allocation.
  void demandStep(double time, Foot swing);
  /// On demand and walking, both feet on the ground: stands from this cycle on. No allocation.
  void stand();
  /// The horizon of this cycle (valid after update()).
  const PreviewHorizon& horizon() const { return horizon_; }
  /// The gait state of this cycle.
  const GaitState& gait() const { return horizon_.now; }
  /// Schedule time of this cycle [s].
  double scheduleTime() const { return time_; }
  /// Moves the schedule's clock `dt` ≥ 0 seconds ahead from this cycle on (the current touchdown comes
  /// earlier, later phases keep their durations) and recomputes this cycle's horizon. No allocation.
  void advance(double dt);
  /// Sum of all the advances so far [s].
  double advanced() const { return total_advance_; }

 private:
  static StepTiming timingFrom(core::SetupContext& ctx, const Parameters& p, Foot first_swing);
  static PreviewSampling samplingFrom(core::SetupContext& ctx, const Parameters& p);
  void checkStepLead(core::SetupContext& ctx, const Parameters& p) const;

  void computeHorizon();

  std::array<StepSchedule, 2> schedules_;  // by first swing foot: [0] left first, [1] right first
  int first_swing_ = 0;
  PreviewHorizon horizon_;
  std::array<plugins::ContactSurface, 2> surfaces_;
  core::Param<double> start_time_;
  double time_ = 0.0;
  double advance_ = 0.0;        // of the current walk's clock
  double total_advance_ = 0.0;
  bool on_demand_ = false;
  bool standing_ = false;
  double step_lead_ = 0.1;
  double origin_ = 0.0;      // on demand: controller time at which the current walk's t_s would be 0
  double now_ = 0.0;         // controller time of this cycle
};

}  // namespace stride::walking::plugin
