/// \file
/// The walking parameters of a hierarchy file, read in one place: the `step_schedule` and
/// `point_mass_preview` components build their StepSchedule and PointMassPreview from these functions, and
/// so does a tool that studies the same model outside the controller (stride-jstar). Names and checks are
/// those of docs/walking-plugins.md.
#pragma once

#include "stride/walking/preview.hpp"
#include "stride/walking/step_schedule.hpp"

#include <Eigen/Core>

#include <string>

namespace stride::walking {

/// Named parameter values of one component (the plugin's setup context, or a loaded controller).
class ParameterSource {
 public:
  virtual ~ParameterSource() = default;
  virtual double real(const char* name) const = 0;
  virtual int integer(const char* name) const = 0;
  virtual std::string text(const char* name) const = 0;
  virtual Eigen::VectorXd vector(const char* name) const = 0;
  /// Rejects a value: throws, the message saying where (component, file:line) and which parameter.
  [[noreturn]] virtual void fail(const std::string& message) const = 0;
};

/// `step_schedule`: step_duration (T_s), double_support (T_d), start_delay (D₀), first_swing [s].
StepTiming stepTimingFrom(const ParameterSource& s);
/// `step_schedule`: samples (N), sampling_period (T) [s], sampling_policy.
PreviewSampling previewSamplingFrom(const ParameterSource& s);
/// `point_mass_preview`: gravity, CoP half sizes (eq. 11), footstep bounds (eq. 12) [m], sole_center,
/// max_steps; rejects non-positive sizes, inverted bounds and max_steps outside [2, 8].
PreviewParameters previewParametersFrom(const ParameterSource& s);
/// `point_mass_preview`: touchdown_freeze [s] (> 0), the time before touchdown at which Δp̂₁ is frozen.
double touchdownFreezeFrom(const ParameterSource& s);
/// `point_mass_preview`: step_timing (fixed | adaptive), min_step_remaining (> touchdown_freeze) and
/// timing_resolution (> 0) [s]: the step-timing adaptation of the extended model.
StepTimingAdaptation stepTimingAdaptationFrom(const ParameterSource& s);
/// `point_mass_preview`: com_height [m] (≥ 0; 0 = the CoM height measured at the first cycle).
double comHeightFrom(const ParameterSource& s);

}  // namespace stride::walking
