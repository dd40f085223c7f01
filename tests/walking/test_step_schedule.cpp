// Step schedule: phases over several steps, the support of every preview sample against a brute-force
// timeline, K at N = 16 under both sampling policies, and the hot-start shift description.
#include "stride/walking/step_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace sw = stride::walking;

namespace {

// Independent timeline: explicit list of phases [start, end) built by walking through the steps.
struct Span {
  double start, end;
  int owner;
  sw::Phase phase;
};
std::vector<Span> timeline(double D0, double Ts, double Td, int steps) {
  std::vector<Span> out;
  out.push_back({0.0, D0, 0, sw::Phase::InitialDouble});
  double t = D0;
  out.push_back({t, t + Ts - Td, 1, sw::Phase::Single});
  t += Ts - Td;
  for (int j = 2; j < steps; ++j) {
    out.push_back({t, t + Td, j, sw::Phase::Double});
    out.push_back({t + Td, t + Ts, j, sw::Phase::Single});
    t += Ts;
  }
  return out;
}
const Span& spanAt(const std::vector<Span>& tl, double s) {
  for (const Span& sp : tl)
    if (s >= sp.start - 1e-9 && s < sp.end - 1e-9) return sp;
  return tl.back();
}

}  // namespace

TEST(StepSchedule, PhasesOverSeveralSteps) {
  sw::StepSchedule s;  // D₀ = 0.2, T_s = 0.8, T_d = 0.1, first swing = left
  struct Case {
    double t;
    sw::Phase phase;
    int step;
    sw::Foot support, swing;
    double phase_left, step_left;
  };
  const Case cases[] = {
      {0.00, sw::Phase::InitialDouble, 0, sw::Foot::Right, sw::Foot::Left, 0.2, 0.9},
      {0.15, sw::Phase::InitialDouble, 0, sw::Foot::Right, sw::Foot::Left, 0.05, 0.75},
      {0.20, sw::Phase::Single, 1, sw::Foot::Right, sw::Foot::Left, 0.7, 0.7},
      {0.85, sw::Phase::Single, 1, sw::Foot::Right, sw::Foot::Left, 0.05, 0.05},
      {0.90, sw::Phase::Double, 2, sw::Foot::Left, sw::Foot::Right, 0.1, 0.8},
      {0.97, sw::Phase::Double, 2, sw::Foot::Left, sw::Foot::Right, 0.03, 0.73},
      {1.00, sw::Phase::Single, 2, sw::Foot::Left, sw::Foot::Right, 0.7, 0.7},
      {1.70, sw::Phase::Double, 3, sw::Foot::Right, sw::Foot::Left, 0.1, 0.8},
      {2.45, sw::Phase::Single, 3, sw::Foot::Right, sw::Foot::Left, 0.05, 0.05},
      {2.55, sw::Phase::Double, 4, sw::Foot::Left, sw::Foot::Right, 0.05, 0.75},
  };
  for (const Case& c : cases) {
    const sw::GaitState g = s.state(c.t);
    EXPECT_EQ(g.phase, c.phase) << c.t;
    EXPECT_EQ(g.support_step, c.step) << c.t;
    EXPECT_EQ(g.support_foot, c.support) << c.t;
    EXPECT_EQ(g.swing_foot, c.swing) << c.t;
    EXPECT_NEAR(g.phase_remaining, c.phase_left, 1e-9) << c.t;
    EXPECT_NEAR(g.step_remaining, c.step_left, 1e-9) << c.t;
  }
  sw::StepSchedule right_first(sw::StepTiming{0.8, 0.1, 0.2, sw::Foot::Right});
  EXPECT_EQ(right_first.state(0.5).support_foot, sw::Foot::Left);
  EXPECT_EQ(right_first.state(0.5).swing_foot, sw::Foot::Right);
}

TEST(StepSchedule, SamplesMatchBruteForceTimelineAndK) {
  const auto tl = timeline(0.2, 0.8, 0.1, 40);
  for (auto policy : {sw::SamplingPolicy::ShiftWholeHorizon, sw::SamplingPolicy::ShrinkFirstInterval}) {
    sw::StepSchedule s(sw::StepTiming{}, sw::PreviewSampling{16, 0.1, policy});
    sw::PreviewHorizon h;
    s.reserve(h);
    std::set<int> k_seen;
    for (int i = 0; i < 1600; ++i) {  // 8 s at 5 ms
      const double t = 0.005 * i;
      s.horizon(t, h);
      const int now = spanAt(tl, t).owner;
      EXPECT_EQ(h.now.support_step, now) << t;
      int last = now;
      double prev = t;
      for (int k = 0; k < 16; ++k) {
        const auto& smp = h.samples[k];
        // Interval lengths of the policy.
        if (policy == sw::SamplingPolicy::ShiftWholeHorizon || k > 0)
          EXPECT_NEAR(smp.interval, 0.1, 1e-12) << t;
        else
          EXPECT_TRUE(smp.interval > 1e-12 && smp.interval <= 0.1 + 1e-12) << t;
        EXPECT_NEAR(smp.time - prev, smp.interval, 1e-12);
        const double probe = policy == sw::SamplingPolicy::ShiftWholeHorizon ? smp.time : 0.5 * (prev + smp.time);
        const Span& sp = spanAt(tl, probe);
        int owner = sp.owner;
        sw::Phase phase = sp.phase;
        double blend = 0.0;
        if (policy == sw::SamplingPolicy::ShiftWholeHorizon) {
          // (b): inside a transition the frame slides from the old footstep to the new one.
          if (sp.phase == sw::Phase::Double) {
            owner = sp.owner - 1;
            blend = (smp.time - sp.start) / 0.1;
          } else if (sp.phase == sw::Phase::InitialDouble && smp.time >= 0.1 - 1e-9) {
            phase = sw::Phase::Double;
            blend = (smp.time - 0.1) / 0.1;
          }
        }
        EXPECT_EQ(smp.support_step, owner) << "t " << t << " k " << k + 1;
        EXPECT_EQ(smp.phase, phase) << "t " << t << " k " << k + 1;
        EXPECT_NEAR(smp.blend, blend, 1e-9) << "t " << t << " k " << k + 1;
        EXPECT_EQ(smp.step_var, owner - now - 1);
        last = std::max(last, owner + (phase == sw::Phase::Double && blend > 1e-9 ? 1 : 0));
        prev = smp.time;
      }
      EXPECT_EQ(h.steps, last - now) << t;
      for (int j = 0; j < h.steps; ++j) {
        EXPECT_EQ(h.step_index[j], now + 1 + j);
        EXPECT_EQ(h.step_on_ground[j], now + 1 + j == 1);
      }
      if (t >= 0.2) k_seen.insert(h.steps);
      // Each transitional double support fully inside the horizon holds exactly one sample.
      for (const Span& sp : tl) {
        if (sp.phase != sw::Phase::Double || sp.start < h.samples[0].time - 1e-9 || sp.end > h.samples[15].time + 1e-9)
          continue;
        int count = 0;
        const int expected_owner = policy == sw::SamplingPolicy::ShiftWholeHorizon ? sp.owner - 1 : sp.owner;
        for (const auto& smp : h.samples) count += smp.phase == sw::Phase::Double && smp.support_step == expected_owner;
        EXPECT_EQ(count, 1) << "t " << t << " DS of step " << sp.owner;
      }
    }
    // (a): K = 1 during a double support, 2 in single support. (b): K = 2, except at the instants where
    // the last sample falls exactly on a touchdown (its slide has not begun).
    EXPECT_EQ(k_seen, (std::set<int>{1, 2}));
  }
}

TEST(StepSchedule, ShiftDescriptionForHotStart) {
  for (auto policy : {sw::SamplingPolicy::ShiftWholeHorizon, sw::SamplingPolicy::ShrinkFirstInterval}) {
    sw::StepSchedule s(sw::StepTiming{}, sw::PreviewSampling{16, 0.1, policy});
    sw::PreviewHorizon a, b;
    s.reserve(a);
    s.reserve(b);
    s.horizon(0.0, a);
    EXPECT_FALSE(sw::StepSchedule::shift(sw::PreviewHorizon{}, a).valid);
    int crossings = 0, changes = 0;
    for (int i = 1; i <= 400; ++i) {
      const double t = 0.005 * i;
      s.horizon(t, b);
      const sw::HorizonShift sh = sw::StepSchedule::shift(a, b);
      ASSERT_TRUE(sh.valid);
      EXPECT_EQ(sh.dropped_steps, b.now.support_step - a.now.support_step);
      const bool crossed = std::floor((t - 0.005) / 0.1 + 1e-9) != std::floor(t / 0.1 + 1e-9);
      crossings += crossed;
      changes += sh.structure_changed;
      if (policy == sw::SamplingPolicy::ShrinkFirstInterval) {
        EXPECT_EQ(sh.dropped_samples, crossed ? 1 : 0) << t;
        EXPECT_FALSE(sh.structure_changed) << t;  // after the shift, every kept sample keeps its support
      } else {
        EXPECT_EQ(sh.dropped_samples, 0) << t;
      }
      std::swap(a, b);
    }
    EXPECT_EQ(crossings, 20);
    if (policy == sw::SamplingPolicy::ShiftWholeHorizon) {
      EXPECT_EQ(changes, 0);  // sliding transition frames: the geometry of every sample is continuous in t
    }
  }
}

TEST(StepSchedule, StandingHorizonHasNoStepAhead) {
  // Standing (steps on demand): N samples T apart from now, all in the initial double support on the
  // mid frame, no footstep variable; the walking horizon at the same instant would have its lift-off.
  sw::StepTiming timing;
  timing.first_swing = sw::Foot::Right;
  const sw::StepSchedule schedule(timing, {});
  sw::PreviewHorizon h;
  schedule.reserve(h);
  schedule.standingHorizon(12.34, h);
  EXPECT_EQ(h.now.phase, sw::Phase::InitialDouble);
  EXPECT_EQ(h.now.support_step, 0);
  EXPECT_EQ(h.now.swing_foot, sw::Foot::Right);
  EXPECT_EQ(h.now.support_foot, sw::Foot::Left);
  EXPECT_EQ(h.now.step_remaining, 0.0);
  EXPECT_EQ(h.steps, 0);
  for (int k = 0; k < 16; ++k) {
    const sw::PreviewSample& s = h.samples[static_cast<std::size_t>(k)];
    EXPECT_NEAR(s.time, 12.34 + 0.1 * (k + 1), 1e-12);
    EXPECT_NEAR(s.interval, 0.1, 1e-12);
    EXPECT_EQ(s.phase, sw::Phase::InitialDouble);
    EXPECT_EQ(s.support_step, 0);
    EXPECT_EQ(s.step_var, -1);
  }
  schedule.horizon(0.0, h);
  EXPECT_GT(h.steps, 0);
}

TEST(StepSchedule, RejectsBadParameters) {
  EXPECT_THROW(sw::StepSchedule(sw::StepTiming{0.0, 0.1, 0.2, sw::Foot::Left}), std::invalid_argument);
  EXPECT_THROW(sw::StepSchedule(sw::StepTiming{0.8, 0.8, 0.2, sw::Foot::Left}), std::invalid_argument);
  EXPECT_THROW(sw::StepSchedule(sw::StepTiming{}, sw::PreviewSampling{0, 0.1}), std::invalid_argument);
  EXPECT_THROW(sw::StepSchedule(sw::StepTiming{0.75, 0.1, 0.2, sw::Foot::Left},
                                sw::PreviewSampling{16, 0.1, sw::SamplingPolicy::ShrinkFirstInterval}),
               std::invalid_argument);
  sw::StepSchedule s;
  sw::PreviewHorizon h;  // not reserved
  EXPECT_THROW(s.horizon(0.1, h), std::invalid_argument);
}
