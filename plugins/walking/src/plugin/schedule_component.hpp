// Component `step_schedule`: the fixed-timing support sequence (stride::walking::StepSchedule) of the
// controller, published to the whole-body family as stride::plugins::SupportState and to the walking
// preview as the sampled horizon of the current cycle.
#pragma once

#include <stride/core/plugin.hpp>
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
/// step-timing adaptation made (0 at fixed timing). Support: both soles in the initial and transitional double supports,
/// the support foot alone in single support.
class ScheduleComponent final : public core::Component, public plugins::SupportState {
 public:
  static void declare(core::ParameterSchema& s);
  explicit ScheduleComponent(core::SetupContext& ctx);

  void update(const core::CycleInput& in) override;
  void onParameterChanged(std::string_view name) override;

  // SupportState
  int surfaceCount() const override { return 2; }
  const plugins::ContactSurface& surface(int i) const override { return surfaces_[static_cast<std::size_t>(i)]; }
  bool inSupport(int i) const override;
  int swingSurface() const override;
  double swingTimeLeft() const override;

  /// The schedule (timing and sampling).
  const StepSchedule& schedule() const { return schedule_; }
  /// The horizon of this cycle (valid after update()).
  const PreviewHorizon& horizon() const { return horizon_; }
  /// The gait state of this cycle.
  const GaitState& gait() const { return horizon_.now; }
  /// Schedule time of this cycle [s].
  double scheduleTime() const { return time_; }
  /// Moves the schedule's clock `dt` ≥ 0 seconds ahead from this cycle on (the current touchdown comes
  /// earlier, later phases keep their durations) and recomputes this cycle's horizon. No allocation.
  void advance(double dt);
  /// Sum of the advances so far [s].
  double advanced() const { return advance_; }

 private:
  static StepTiming timingFrom(core::SetupContext& ctx);
  static PreviewSampling samplingFrom(core::SetupContext& ctx);

  StepSchedule schedule_;
  PreviewHorizon horizon_;
  std::array<plugins::ContactSurface, 2> surfaces_;
  core::Param<double> start_time_;
  double time_ = 0.0;
  double advance_ = 0.0;
};

}  // namespace stride::walking::plugin
