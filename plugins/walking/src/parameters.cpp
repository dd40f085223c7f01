#include "stride/walking/parameters.hpp"

namespace stride::walking {

StepTiming stepTimingFrom(const ParameterSource& s) {
  StepTiming t;
  t.step_duration = s.real("step_duration");
  t.double_support = s.real("double_support");
  t.initial_double_support = s.real("start_delay");
  const std::string f = s.text("first_swing");
  if (f == "left") t.first_swing = Foot::Left;
  else if (f == "right") t.first_swing = Foot::Right;
  else s.fail("first_swing must be 'left' or 'right', got '" + f + "'");
  return t;
}

PreviewSampling previewSamplingFrom(const ParameterSource& s) {
  PreviewSampling p;
  p.samples = s.integer("samples");
  p.period = s.real("sampling_period");
  const std::string policy = s.text("sampling_policy");
  if (policy == "shrink_first_interval") p.policy = SamplingPolicy::ShrinkFirstInterval;
  else if (policy == "shift_whole_horizon") p.policy = SamplingPolicy::ShiftWholeHorizon;
  else s.fail("sampling_policy must be 'shrink_first_interval' or 'shift_whole_horizon', got '" + policy + "'");
  return p;
}

PreviewParameters previewParametersFrom(const ParameterSource& s) {
  PreviewParameters p;
  p.gravity = s.real("gravity");
  p.cop.single_half_length = s.real("cop_half_length");
  p.cop.single_half_width = s.real("cop_half_width");
  p.cop.double_half_length = s.real("cop_double_half_length");
  p.cop.double_half_width = s.real("cop_double_half_width");
  p.footsteps.x_min = s.real("step_x_min");
  p.footsteps.x_max = s.real("step_x_max");
  p.footsteps.lateral_min = s.real("step_lateral_min");
  p.footsteps.lateral_max = s.real("step_lateral_max");
  p.sole_center = s.vector("sole_center").head<2>();
  p.max_steps = s.integer("max_steps");
  if (p.gravity <= 0.0) s.fail("gravity must be > 0");
  if (p.cop.single_half_length <= 0.0 || p.cop.single_half_width <= 0.0 || p.cop.double_half_length <= 0.0 ||
      p.cop.double_half_width <= 0.0)
    s.fail("CoP half sizes must be > 0");
  if (p.footsteps.x_min > p.footsteps.x_max || p.footsteps.lateral_min > p.footsteps.lateral_max)
    s.fail("footstep bounds: need step_x_min <= step_x_max and step_lateral_min <= step_lateral_max");
  if (p.max_steps < 2 || p.max_steps > 8) s.fail("max_steps must be in [2, 8]");
  return p;
}

double touchdownFreezeFrom(const ParameterSource& s) {
  const double freeze = s.real("touchdown_freeze");
  if (freeze <= 0.0) s.fail("touchdown_freeze must be > 0");
  return freeze;
}

StepTimingAdaptation stepTimingAdaptationFrom(const ParameterSource& s) {
  StepTimingAdaptation a;
  const std::string mode = s.text("step_timing");
  if (mode == "adaptive") a.enabled = true;
  else if (mode != "fixed") s.fail("step_timing must be 'fixed' or 'adaptive', got '" + mode + "'");
  a.min_remaining = s.real("min_step_remaining");
  a.resolution = s.real("timing_resolution");
  const double freeze = touchdownFreezeFrom(s);
  if (!(a.min_remaining > freeze))
    s.fail("min_step_remaining (" + std::to_string(a.min_remaining) + " s) must exceed touchdown_freeze (" +
           std::to_string(freeze) + " s): the timing is chosen before the landing point is frozen");
  if (!(a.resolution > 0.0)) s.fail("timing_resolution must be > 0");
  return a;
}

double comHeightFrom(const ParameterSource& s) {
  const double h = s.real("com_height");
  if (h < 0.0) s.fail("com_height must be >= 0 (0 = measured)");
  return h;
}

}  // namespace stride::walking
