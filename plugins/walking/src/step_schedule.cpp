#include "stride/walking/step_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace stride::walking {
namespace {

// Instants closer than this to a phase boundary count as past it (absorbs rounding of t + kT).
constexpr double kTimeEps = 1e-9;
constexpr int kMaxSteps = 8;

void requirePositive(double v, const char* name) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("StepSchedule: parameter '") + name +
                                "' must be positive and finite, got " + std::to_string(v));
}

bool isMultiple(double v, double period) {
  const double r = v / period;
  return std::abs(r - std::round(r)) < 1e-9;
}

}  // namespace

StepSchedule::StepSchedule(StepTiming timing, PreviewSampling sampling)
    : timing_(timing), sampling_(sampling) {
  requirePositive(timing_.step_duration, "step_duration");
  requirePositive(timing_.double_support, "double_support");
  requirePositive(timing_.initial_double_support, "initial_double_support");
  requirePositive(sampling_.period, "period");
  if (timing_.double_support >= timing_.step_duration)
    throw std::invalid_argument("StepSchedule: parameter 'double_support' (" +
                                std::to_string(timing_.double_support) +
                                ") must be shorter than 'step_duration' (" +
                                std::to_string(timing_.step_duration) + ")");
  if (sampling_.samples < 1)
    throw std::invalid_argument("StepSchedule: parameter 'samples' must be ≥ 1, got " +
                                std::to_string(sampling_.samples));
  if (sampling_.policy == SamplingPolicy::ShrinkFirstInterval) {
    for (auto [v, name] : {std::pair{timing_.step_duration, "step_duration"},
                           std::pair{timing_.double_support, "double_support"},
                           std::pair{timing_.initial_double_support, "initial_double_support"}})
      if (!isMultiple(v, sampling_.period))
        throw std::invalid_argument(std::string("StepSchedule: parameter '") + name + "' (" +
                                    std::to_string(v) + ") must be a multiple of 'period' (" +
                                    std::to_string(sampling_.period) +
                                    ") under SamplingPolicy::ShrinkFirstInterval");
  }
}

Foot StepSchedule::footOf(int step) const {
  const Foot first_support = opposite(timing_.first_swing);
  if (step <= 1) return first_support;
  return (step % 2 == 1) ? first_support : timing_.first_swing;
}

double StepSchedule::supportStart(int step) const {
  if (step <= 0) return 0.0;
  if (step == 1) return timing_.initial_double_support;
  return timing_.initial_double_support + (step - 1) * timing_.step_duration - timing_.double_support;
}

double StepSchedule::liftOff(int step) const {
  if (step <= 1) return timing_.initial_double_support;
  return supportStart(step) + timing_.double_support;
}

namespace {
struct Owner {
  int step;
  Phase phase;
};
}  // namespace

static Owner ownerAt(const StepTiming& tm, double s) {
  s += kTimeEps;
  if (s < tm.initial_double_support) return {0, Phase::InitialDouble};
  const int j = 1 + static_cast<int>(std::floor((s - tm.initial_double_support + tm.double_support) /
                                                tm.step_duration));
  if (j == 1) return {1, Phase::Single};
  const double touchdown = tm.initial_double_support + (j - 1) * tm.step_duration - tm.double_support;
  return {j, (s - touchdown < tm.double_support) ? Phase::Double : Phase::Single};
}

GaitState StepSchedule::state(double t) const {
  const Owner o = ownerAt(timing_, t);
  GaitState g;
  g.phase = o.phase;
  g.support_step = o.step;
  g.support_foot = footOf(std::max(o.step, 1));
  g.swing_foot = (o.step == 0) ? timing_.first_swing : footOf(o.step + 1);
  g.single_support_duration = timing_.step_duration - timing_.double_support;
  double start = 0.0, end = 0.0;
  switch (o.phase) {
    case Phase::InitialDouble: start = 0.0; end = timing_.initial_double_support; break;
    case Phase::Double: start = supportStart(o.step); end = start + timing_.double_support; break;
    case Phase::Single: start = liftOff(o.step); end = supportStart(o.step + 1); break;
  }
  g.phase_elapsed = std::max(0.0, t - start);
  g.phase_remaining = std::max(0.0, end - t);
  g.step_remaining = std::max(0.0, supportStart(std::max(o.step, 1) + 1) - t);
  return g;
}

void StepSchedule::reserve(PreviewHorizon& h) const {
  h.samples.assign(sampling_.samples, PreviewSample{});
  h.step_index.assign(kMaxSteps, 0);
  h.step_foot.assign(kMaxSteps, Foot::Left);
  h.step_on_ground.assign(kMaxSteps, false);
}

void StepSchedule::horizon(double t, PreviewHorizon& h) const {
  const int n = sampling_.samples;
  const double T = sampling_.period;
  if (static_cast<int>(h.samples.size()) != n || static_cast<int>(h.step_index.size()) < kMaxSteps)
    throw std::invalid_argument("StepSchedule::horizon: PreviewHorizon not sized; call reserve() first");
  h.now = state(t);
  double first = t + T;
  if (sampling_.policy == SamplingPolicy::ShrinkFirstInterval) {
    const double d0 = timing_.initial_double_support;
    first = d0 + T * (std::floor((t - d0 + kTimeEps) / T) + 1.0);
  }
  double prev = t;
  int last_step = h.now.support_step;
  for (int k = 0; k < n; ++k) {
    PreviewSample& s = h.samples[k];
    s.time = first + k * T;
    s.interval = s.time - prev;
    // (b): the support at the sample instant; (a): the support of the grid interval (t_{k-1}, t_k].
    const double probe =
        sampling_.policy == SamplingPolicy::ShiftWholeHorizon ? s.time : 0.5 * (prev + s.time);
    const Owner o = ownerAt(timing_, probe);
    s.phase = o.phase;
    s.support_step = o.step;
    s.blend = 0.0;
    if (sampling_.policy == SamplingPolicy::ShiftWholeHorizon) {
      // Transitions slide the support frame from the old sole to the new one.
      const double slide_start = timing_.initial_double_support - timing_.double_support;
      if (o.phase == Phase::Double) {
        s.support_step = o.step - 1;
        s.blend = std::clamp((s.time - supportStart(o.step)) / timing_.double_support, 0.0, 1.0);
      } else if (o.phase == Phase::InitialDouble && s.time + kTimeEps >= slide_start) {
        s.phase = Phase::Double;
        s.support_step = 0;
        s.blend = std::clamp((s.time - slide_start) / timing_.double_support, 0.0, 1.0);
      }
    }
    s.support_step = std::max(s.support_step, h.now.support_step);
    s.step_var = s.support_step - h.now.support_step - 1;
    // The next footstep enters once the slide has begun (blend > 1e-9: an instant exactly at the
    // touchdown does not need it).
    last_step = std::max(last_step, s.support_step + (s.phase == Phase::Double && s.blend > 1e-9 ? 1 : 0));
    prev = s.time;
  }
  h.steps = last_step - h.now.support_step;
  if (h.steps > kMaxSteps)
    throw std::invalid_argument("StepSchedule::horizon: more than 8 footsteps in the horizon; "
                                "shorten 'samples' or lengthen 'step_duration'");
  for (int j = 0; j < h.steps; ++j) {
    const int a = h.now.support_step + 1 + j;
    h.step_index[j] = a;
    h.step_foot[j] = footOf(a);
    h.step_on_ground[j] = (a == 1);  // the first support foot stands from the start
  }
}

void StepSchedule::standingHorizon(double t, PreviewHorizon& h) const {
  const int n = sampling_.samples;
  const double T = sampling_.period;
  if (static_cast<int>(h.samples.size()) != n || static_cast<int>(h.step_index.size()) < kMaxSteps)
    throw std::invalid_argument("StepSchedule::standingHorizon: PreviewHorizon not sized; call reserve() first");
  GaitState& g = h.now;
  g = GaitState{};
  g.phase = Phase::InitialDouble;
  g.support_step = 0;
  g.support_foot = footOf(1);
  g.swing_foot = timing_.first_swing;
  g.single_support_duration = timing_.step_duration - timing_.double_support;
  for (int k = 0; k < n; ++k) {
    PreviewSample& s = h.samples[k];
    s.time = t + (k + 1) * T;
    s.interval = T;
    s.phase = Phase::InitialDouble;
    s.support_step = 0;
    s.step_var = -1;
    s.blend = 0.0;
  }
  h.steps = 0;
}

HorizonShift StepSchedule::shift(const PreviewHorizon& previous, const PreviewHorizon& now) {
  HorizonShift s;
  if (previous.samples.empty() || previous.samples.size() != now.samples.size()) return s;
  s.valid = true;
  s.dropped_steps = now.now.support_step - previous.now.support_step;
  const double T_prev = previous.samples.size() > 1
                            ? previous.samples[1].time - previous.samples[0].time
                            : previous.samples[0].interval;
  // Sample k now is the same instant as sample k + d before when the grid moved by d samples.
  const double moved = (now.samples[0].time - previous.samples[0].time) / T_prev;
  s.dropped_samples = std::max(0, static_cast<int>(std::floor(moved + 1e-6)));
  if (std::abs(moved - std::round(moved)) > 1e-6) s.dropped_samples = 0;  // continuous shift (b)
  const int n = static_cast<int>(now.samples.size());
  for (int k = 0; k < n; ++k) {
    const int kp = k + s.dropped_samples;
    if (kp >= n) break;  // samples appended at the end have no predecessor
    // Geometry is continuous when support_step + blend is (a slide that completes hands over to the
    // next footstep at blend 0).
    const double a = now.samples[k].support_step + now.samples[k].blend;
    const double b = previous.samples[kp].support_step + previous.samples[kp].blend;
    const bool both_sliding = now.samples[k].phase == Phase::Double || previous.samples[kp].phase == Phase::Double;
    if (std::abs(a - b) > 0.5 || (!both_sliding && now.samples[k].phase != previous.samples[kp].phase)) {
      s.structure_changed = true;
      break;
    }
  }
  if (now.steps < previous.steps - s.dropped_steps) s.structure_changed = true;  // appended steps are new
  return s;
}

}  // namespace stride::walking
