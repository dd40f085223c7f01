// J*, the recoverable impulse of the walking preview (stride/walking/recoverable_impulse.hpp), against
// closed forms of the point mass and for the properties its bisection relies on.
//
// Notation: m mass, ω = √(g/c_z), a = CoP half length, b = CoP half width, ξ = c + ċ/ω the capture point,
// δ = ξ₀ − p₀ its offset from the support foot before the push. A push J along d moves ξ by J d/(mω).
#include "stride/walking/point_mass.hpp"
#include "stride/walking/recoverable_impulse.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace sw = stride::walking;

namespace {

constexpr double kResolution = 1e-4;  // N·s: the bisection's; every comparison below is within it

sw::WalkingModel model(double step_duration) {
  sw::WalkingModel m;
  m.timing.step_duration = step_duration;  // T_d 0.1, D₀ 0.2, first swing left: footstep 1 = right foot
  m.mass = 58.0;
  m.com_height = 0.81;
  return m;
}

double omega(const sw::WalkingModel& m) { return sw::pendulumFrequency(m.preview.gravity, m.com_height); }

/// Single support on footstep 1 (the right foot at (0, −0.095)) at schedule time t, CoM at rest at
/// p₀ + δ; optionally inside the touchdown freeze with Δp̂₁ = frozen.
sw::WalkState standing(const sw::WalkingModel& m, double t, const Eigen::Vector2d& delta) {
  sw::WalkState s;
  s.time = t;
  s.gait = sw::StepSchedule(m.timing, m.sampling).state(t);
  s.support = Eigen::Vector2d(0.0, -0.095);
  s.previous_support = Eigen::Vector2d::Zero();
  s.com_position = s.support + delta;
  return s;
}

double jstar(sw::RecoveryProblem& p, const sw::WalkState& s, double deg, double pulse = 0.0) {
  const double r = deg * std::numbers::pi / 180.0;
  const sw::RecoverableImpulse j =
      sw::recoverableImpulse(p, s, Eigen::Vector2d(std::cos(r), std::sin(r)), pulse, kResolution, 100.0);
  EXPECT_TRUE(j.nominal_feasible);
  EXPECT_FALSE(j.capped);
  EXPECT_LE(j.max_residual_feasible, sw::kFeasibilityTolerance);
  return j.jstar;
}

/// J* is the largest feasible J found by bisection: J* ∈ (exact − resolution, exact].
void expectBisected(double found, double exact, const char* what) {
  EXPECT_LE(found, exact + 1e-9) << what;
  EXPECT_GT(found, exact - kResolution - 1e-9) << what;
}

int stepsInHorizon(const sw::WalkingModel& m, double t) {
  sw::StepSchedule schedule(m.timing, m.sampling);
  sw::PreviewHorizon h;
  schedule.reserve(h);
  schedule.horizon(t, h);
  return h.steps;
}

/// (1 − e^{−ωT_d})/(ωT_d) · e^{−ωτ}: how much of a landing offset Δ the initial capture point may carry
/// when the CoP moves linearly from the old foot's edge to the new one's during the double support T_d
/// that starts τ from now (see OneStepCapturePointBound).
double landingGain(double w, double Td, double tau) { return -std::expm1(-w * Td) / (w * Td) * std::exp(-w * tau); }

}  // namespace

TEST(RecoverableImpulse, JstarStandingOnOneFootIsMassOmegaTimesCopMargin) {
  // 4 s steps: at t = 0.5 the right foot supports for 3.6 s more, beyond the 1.6 s horizon (no footstep
  // in it). The CoP stays in the box |x| ≤ a, |y| ≤ b around p₀; the capture point can be held iff it is
  // in the box (CoP at the edge: ξ stays; beyond it ξ diverges and eq. 14 ξ_N = z_N fails), so
  //   J*(d) = m ω · (distance from ξ₀ to the box edge along d) = m ω min((a − δ·x̂ sgn)/|dₓ|, (b − …)/|d_y|).
  const sw::WalkingModel m = model(4.0);
  ASSERT_EQ(stepsInHorizon(m, 0.5), 0);
  sw::RecoveryProblem p(m);
  const Eigen::Vector2d delta(0.01, -0.004);
  const sw::WalkState s = standing(m, 0.5, delta);
  const double mw = m.mass * omega(m), a = m.preview.cop.single_half_length, b = m.preview.cop.single_half_width;
  expectBisected(jstar(p, s, 0), mw * (a - delta.x()), "+x");
  expectBisected(jstar(p, s, 180), mw * (a + delta.x()), "-x");
  expectBisected(jstar(p, s, 90), mw * (b - delta.y()), "+y");
  expectBisected(jstar(p, s, 270), mw * (b + delta.y()), "-y");
  const double c45 = std::sqrt(0.5);  // 45°: the first edge reached along (1, 1)/√2
  expectBisected(jstar(p, s, 45), mw * std::min((a - delta.x()) / c45, (b - delta.y()) / c45), "45 deg");
  // About 13.8 N·s along x and 5.8 N·s along y for HRP-2 at rest over the sole.
  EXPECT_NEAR(mw * a, 13.8, 0.1);
  EXPECT_NEAR(mw * b, 5.84, 0.05);
}

TEST(RecoverableImpulse, JstarOfAPulseStandingOnOneFoot) {
  // A force F = J/P over P, known to the model: ξ_w(t+P) = J/(mω)(e^{ωP} − 1)/(ωP) from the push alone
  // (CoP 0), ξ_w grows by e^{ω(H−P)} afterwards, while the CoP held at the edge a keeps ξ = a e^{...}:
  // ξ_y(H) = a(1 − e^{ωH}) from ξ₀ = 0, and eq. 14 ξ_y(H) + ξ_w(H) = a gives ξ_w(P) = a e^{ωP}, i.e.
  //   J* = m ω a · ωP / (1 − e^{−ωP}).
  const sw::WalkingModel m = model(4.0);
  sw::RecoveryProblem p(m);
  const sw::WalkState s = standing(m, 0.5, Eigen::Vector2d::Zero());
  const double w = omega(m), a = m.preview.cop.single_half_length, b = m.preview.cop.single_half_width;
  for (const double P : {0.1, 0.3}) {
    const double gain = w * P / -std::expm1(-w * P);
    expectBisected(jstar(p, s, 0, P), m.mass * w * a * gain, "pulse +x");
    expectBisected(jstar(p, s, 270, P), m.mass * w * b * gain, "pulse -y");
  }
}

TEST(RecoverableImpulse, OneStepCapturePointBoundWithABoxOfLandingPositions) {
  // 2 s steps: at t = 1.5 the right foot supports until the touchdown at L = 2.1 (τ = 0.6 s), the double
  // support lasts T_d = 0.1, then the left foot supports beyond the horizon (3.1): one footstep, p₁ − p₀
  // in the box x ∈ [x_min, x_max], y ∈ [0.19, 0.30]. With ξ̇ = ω(ξ − z), to push ξ₀ furthest along +x:
  // z = p₀ + a until L, then linear to p₁ + a over T_d (the preview's CoP is piecewise linear and the
  // double support is one interval), then p₁ + a with ξ = p₁ + a (eq. 14). Backwards: over the ramp,
  // with slope r = (p₁ − p₀)/T_d, ξ = z + r/ω + C e^{ωs}, so ξ(L) = p₀ + a + (r/ω)(1 − e^{−ωT_d}); over the
  // single support ξ₀ = p₀ + a + (ξ(L) − p₀ − a) e^{−ωτ}. Hence, with G = (1 − e^{−ωT_d})/(ωT_d) e^{−ωτ},
  //   ξ₀,max − p₀ = a + G·x_max,     ξ₀,min − p₀ = −a + G·x_min,
  //   ξ₀,max − p₀ = b + G·0.30 (y),  ξ₀,min − p₀ = −b + G·0.19 (y: the left foot must land ≥ 0.19 to the left),
  // and J*(d) = m ω · the distance from ξ₀ = p₀ + δ to that bound.
  const sw::WalkingModel m = model(2.0);
  ASSERT_EQ(stepsInHorizon(m, 1.5), 1);
  sw::RecoveryProblem p(m);
  const Eigen::Vector2d delta(0.004, 0.002);
  const sw::WalkState s = standing(m, 1.5, delta);
  const double w = omega(m), mw = m.mass * w, a = m.preview.cop.single_half_length, b = m.preview.cop.single_half_width;
  const double G = landingGain(w, m.timing.double_support, 0.6);
  const sw::FootstepBounds& f = m.preview.footsteps;
  expectBisected(jstar(p, s, 0), mw * (a + G * f.x_max - delta.x()), "+x");
  expectBisected(jstar(p, s, 180), mw * (a - G * f.x_min + delta.x()), "-x");
  expectBisected(jstar(p, s, 90), mw * (b + G * f.lateral_max - delta.y()), "+y");
  expectBisected(jstar(p, s, 270), mw * (b - G * f.lateral_min + delta.y()), "-y");
  // 0.6 s before touchdown the step adds 4.2 N·s along +x to the 13.8 N·s of standing.
  EXPECT_NEAR(mw * G * f.x_max, 4.2, 0.1);
}

TEST(RecoverableImpulse, StepTimingAdaptationLandsAsEarlyAsTheBoundsAllow) {
  // The one-step bound above with the touchdown allowed to come earlier: τ ∈ {0.6, 0.55, …, 0.3} (the
  // nominal 0.6 s, advances of 0.05 s, τ_min = 0.3 s). x and y are independent (rectangular boxes), so a
  // state is recoverable at τ iff both axes are: with G(τ) = (1 − e^{−ωT_d})/(ωT_d) e^{−ωτ},
  //   −a + G x_min ≤ ξ₀ₓ − p₀ₓ ≤ a + G x_max,   −b + G·0.19 ≤ ξ₀_y − p₀_y ≤ b + G·0.30.
  // G grows as τ shrinks. A push toward the swing side (+y) is best caught by the earliest touchdown,
  // G(τ_min). A push toward the stance side (−y) needs the least offset G·0.19: the nominal τ stays the
  // limit. Along ±x an earlier touchdown widens the x bound but needs the capture point nearer the
  // landing side, G(τ)·0.19 ≤ b + δ_y: the limit is at the earliest τ that the lateral state allows.
  sw::WalkingModel m = model(2.0);
  m.adaptation.enabled = true;
  m.adaptation.min_remaining = 0.3;
  m.adaptation.resolution = 0.05;
  sw::RecoveryProblem p(m);
  const Eigen::Vector2d delta(0.004, 0.002);
  const sw::WalkState s = standing(m, 1.5, delta);
  const double w = omega(m), mw = m.mass * w, a = m.preview.cop.single_half_length, b = m.preview.cop.single_half_width;
  const sw::FootstepBounds& f = m.preview.footsteps;
  const auto G = [&](double tau) { return landingGain(w, m.timing.double_support, tau); };
  double along_x = 0.0;  // the largest G among the timings the lateral state allows
  for (int k = 0; k <= 6; ++k)
    if (G(0.6 - 0.05 * k) * f.lateral_min <= b + delta.y()) along_x = std::max(along_x, G(0.6 - 0.05 * k));
  ASSERT_GT(along_x, G(0.6));  // some advance is possible along x, not all of them
  ASSERT_LT(along_x, G(0.3));
  expectBisected(jstar(p, s, 0), mw * (a + along_x * f.x_max - delta.x()), "+x");
  expectBisected(jstar(p, s, 180), mw * (a - along_x * f.x_min + delta.x()), "-x");
  expectBisected(jstar(p, s, 90), mw * (b + G(0.3) * f.lateral_max - delta.y()), "+y");
  expectBisected(jstar(p, s, 270), mw * (b - G(0.6) * f.lateral_min + delta.y()), "-y");
  // Toward the swing side the earliest touchdown adds 11.7 N·s to the fixed timing's 12.2 N·s.
  EXPECT_NEAR(mw * (b + G(0.6) * f.lateral_max), 12.2, 0.1);
  EXPECT_NEAR(mw * (G(0.3) - G(0.6)) * f.lateral_max, 11.7, 0.1);
}

TEST(RecoverableImpulse, RecoverChoosesTheSmallestAdvanceThatIsFeasible) {
  // A push toward the swing side (+y) that needs G(τ) ≥ G(0.42 s): the touchdown must come 0.18 s early
  // at least, so of the advances 0.05, 0.10, … the first feasible one is 0.20 s; with J just below the
  // nominal limit no advance is made; at fixed timing recover() is check(). An advanced state keeps its
  // support step.
  sw::WalkingModel m = model(2.0);
  m.adaptation.enabled = true;
  m.adaptation.resolution = 0.05;
  sw::RecoveryProblem p(m);
  const sw::WalkState s = standing(m, 1.5, Eigen::Vector2d::Zero());
  const double w = omega(m), mw = m.mass * w, b = m.preview.cop.single_half_width, Td = m.timing.double_support;
  const double y_max = m.preview.footsteps.lateral_max;
  const Eigen::Vector2d needs_042(0.0, mw * (b + landingGain(w, Td, 0.42) * y_max) - 1e-3);
  const sw::Recovery r = p.recover(s, needs_042, 0.0);
  EXPECT_TRUE(r.feasible);
  EXPECT_NEAR(r.advance, 0.20, 1e-12);
  EXPECT_EQ(r.checks, 1 + 4);
  EXPECT_FALSE(p.check(sw::advancedState(p.schedule(), s, 0.15), needs_042, 0.0).feasible);
  const sw::WalkState advanced = sw::advancedState(p.schedule(), s, 0.2);
  EXPECT_EQ(advanced.gait.support_step, s.gait.support_step);
  EXPECT_NEAR(advanced.gait.step_remaining, 0.4, 1e-12);
  const Eigen::Vector2d nominal_limit(0.0, mw * (b + landingGain(w, Td, 0.6) * y_max) - 1e-3);
  const sw::Recovery kept = p.recover(s, nominal_limit, 0.0);
  EXPECT_TRUE(kept.feasible);
  EXPECT_EQ(kept.advance, 0.0);
  EXPECT_EQ(kept.checks, 1);
  // Beyond every timing: infeasible after trying them all (the least residual kept if below the nominal).
  const sw::Recovery none = p.recover(s, 2.0 * needs_042, 0.0);
  EXPECT_FALSE(none.feasible);
  EXPECT_EQ(none.checks, 1 + 6);
  EXPECT_GT(none.advance, 0.0);
  sw::WalkingModel fixed = model(2.0);
  sw::RecoveryProblem pf(fixed);
  const sw::Recovery at_fixed = pf.recover(s, needs_042, 0.0);
  EXPECT_FALSE(at_fixed.feasible);
  EXPECT_EQ(at_fixed.advance, 0.0);
  EXPECT_EQ(at_fixed.checks, 1);
  // With less than min_remaining left before touchdown the timing is not touched.
  const sw::WalkState late = standing(m, 1.85, Eigen::Vector2d::Zero());
  ASSERT_LT(late.gait.step_remaining, m.adaptation.min_remaining);
  EXPECT_EQ(p.recover(late, needs_042, 0.0).checks, 1);
}

TEST(RecoverableImpulse, AdaptiveJstarIsTheBestOfItsTimings) {
  // The extended model's J* is the largest fixed-timing J* among the admissible timings: the nominal
  // state and the states advanced by 0.1, 0.2, … s (time to touchdown ≥ 0.3 s), in single support. In a
  // transitional double support no advance is admissible: J* is the fixed timing's. Checked on the
  // nominal walk in place.
  sw::WalkingModel m = model(0.8);
  sw::NominalWalk walk(m);
  sw::RecoveryProblem fixed(m);
  sw::WalkingModel am = m;
  am.adaptation.enabled = true;
  sw::RecoveryProblem adaptive(am);
  for (const double t : {0.35, 0.95, 1.35}) {
    const sw::WalkState s = walk.at(t);
    ASSERT_NE(s.gait.phase, sw::Phase::InitialDouble);
    const bool single = s.gait.phase == sw::Phase::Single;
    EXPECT_EQ(single, t != 0.95);  // 0.95 s: the double support after the first touchdown (0.9 s)
    for (const double deg : {0.0, 90.0, 180.0, 270.0}) {
      double best = 0.0;
      for (int k = 0; k == 0 || (single && k * 0.1 <= s.gait.step_remaining - 0.3 + 1e-9); ++k)
        best = std::max(best, jstar(fixed, sw::advancedState(fixed.schedule(), s, 0.1 * k), deg));
      EXPECT_NEAR(jstar(adaptive, s, deg), best, kResolution) << t << " s, " << deg << " deg";
    }
  }
  const sw::WalkState early = walk.at(0.35);  // 0.15 s into the first swing: the advance is worth most
  EXPECT_GT(jstar(adaptive, early, 90.0), jstar(fixed, early, 90.0) + 3.0);
}

TEST(RecoverableImpulse, AWarmTestGivesTheColdVerdict) {
  // A controller tests one state per cycle and starts each solve from the last one (warm). Over a walk
  // in place, every 5 ms, with pushes on both sides of the limit, the warm verdict and residual are the
  // cold ones.
  const sw::WalkingModel m = model(0.8);
  sw::NominalWalk walk(m);
  sw::RecoveryProblem warm(m), cold(m);
  int feasible = 0, infeasible = 0;
  for (int i = 0; i < 320; ++i) {
    const sw::WalkState s = walk.at(0.005 * i);
    const Eigen::Vector2d push = (i % 3 == 0 ? 0.0 : i % 3 == 1 ? 8.0 : 30.0) * Eigen::Vector2d(std::cos(0.1 * i), std::sin(0.1 * i));
    const sw::Feasibility w = warm.check(s, push, 0.0, true), c = cold.check(s, push, 0.0);
    ASSERT_EQ(w.feasible, c.feasible) << s.time;
    EXPECT_NEAR(w.residual, c.residual, 1e-9 * (1.0 + c.residual)) << s.time;
    (c.feasible ? feasible : infeasible) += 1;
  }
  EXPECT_GT(feasible, 100);
  EXPECT_GT(infeasible, 50);
}

TEST(RecoverableImpulse, StepsOnDemandStandUntilAStepIsBetter) {
  // Steps on demand: the nominal state stands at rest in the middle of the soles. Standing holds the
  // capture point iff it stays in the standing CoP box (±a_d × ±b_d, mid frame), so without a step
  // J*(d) = m ω · (distance from ξ₀ to the box edge along d) — laterally the step does not add to it
  // (the pushed-toward foot must lift, its partner's CoP is the far side). Along x a walk started now
  // adds: J* is the better of standing and the two walks, each checked with the fixed-timing test.
  sw::WalkingModel m = model(0.8);
  m.on_demand = true;
  m.step_lead = 0.1;
  m.com = Eigen::Vector2d(0.004, 0.0);
  m.left_sole = Eigen::Vector2d(0.0, 0.095);
  m.right_sole = Eigen::Vector2d(0.0, -0.095);
  sw::NominalWalk walk(m);
  sw::RecoveryProblem p(m);
  const sw::WalkState s = walk.at(1.234);
  ASSERT_TRUE(s.standing);
  EXPECT_EQ(s.com_velocity, Eigen::Vector2d::Zero());
  const double mw = m.mass * omega(m), ad = m.preview.cop.double_half_length, bd = m.preview.cop.double_half_width;
  expectBisected(jstar(p, s, 90), mw * bd, "+y");
  expectBisected(jstar(p, s, 270), mw * bd, "-y");
  sw::WalkingModel standing_only = m;
  standing_only.on_demand = false;
  sw::RecoveryProblem ps(standing_only);
  expectBisected(jstar(ps, s, 0), mw * (ad - 0.004), "+x, standing only");
  const double forward = jstar(p, s, 0);
  EXPECT_GT(forward, mw * (ad - 0.004) + 1.0);  // a step forward adds more than 1 N·s
  // The same limit from the walks' own states: the left foot lifting 0.1 s from now, at schedule time
  // D₀ − 0.1 with footstep 1 (the right sole) on the ground.
  sw::WalkingModel left_first = model(0.8);
  left_first.timing.first_swing = sw::Foot::Left;
  sw::RecoveryProblem pl(left_first);
  sw::WalkState w = s;
  w.standing = false;
  w.time = m.timing.initial_double_support - m.step_lead;
  w.gait = pl.schedule().state(w.time);
  w.first_step_on_ground = Eigen::Vector2d(0.0, -0.095);
  sw::WalkingModel right_first = left_first;
  right_first.timing.first_swing = sw::Foot::Right;
  sw::RecoveryProblem pr(right_first);
  sw::WalkState wr = w;
  wr.gait = pr.schedule().state(w.time);
  wr.first_step_on_ground = Eigen::Vector2d(0.0, 0.095);
  const double walks = std::max(jstar(pl, w, 0), jstar(pr, wr, 0));
  EXPECT_NEAR(forward, std::max(walks, mw * (ad - 0.004)), kResolution);
}

TEST(RecoverableImpulse, InsideTheTouchdownFreezeTheLandingPointIsFixed) {
  // Same schedule at t = 2.07: 0.03 s before touchdown, inside the 0.05 s freeze. Δp̂₁ is fixed, so the
  // one-step bound of the previous test holds with the box shrunk to the frozen point Δ (τ = 0.03 s):
  // ξ₀ − p₀ ∈ [−a + GΔₓ, a + GΔₓ] × [−b + GΔ_y, b + GΔ_y]. The CoM starts in the middle of that box (this
  // close to touchdown a capture point over the old foot could not reach a foot landing 0.2 m away).
  const sw::WalkingModel m = model(2.0);
  sw::RecoveryProblem p(m);
  const double w = omega(m), mw = m.mass * w, a = m.preview.cop.single_half_length, b = m.preview.cop.single_half_width;
  const double G = landingGain(w, m.timing.double_support, 2.1 - 2.07);
  const Eigen::Vector2d frozen(0.05, 0.2);
  sw::WalkState s = standing(m, 2.07, Eigen::Vector2d(0.0, G * frozen.y()));
  ASSERT_EQ(s.gait.phase, sw::Phase::Single);
  ASSERT_LT(s.gait.step_remaining, m.touchdown_freeze);
  s.frozen = true;
  s.frozen_next_step = frozen;
  expectBisected(jstar(p, s, 0), mw * (a + G * frozen.x()), "+x");
  expectBisected(jstar(p, s, 180), mw * (a - G * frozen.x()), "-x");
  expectBisected(jstar(p, s, 90), mw * b, "+y");
  expectBisected(jstar(p, s, 270), mw * b, "-y");
  // Unfrozen, the same instant may still land anywhere in the box: x_max instead of Δₓ along +x.
  s.frozen = false;
  expectBisected(jstar(p, s, 0), mw * (a + G * m.preview.footsteps.x_max), "+x unfrozen");
}

TEST(RecoverableImpulse, PulseScalesTheImpulseLimitAndTendsToIt) {
  // The pulse enters only eq. 14's target, through ξ_w(t_N) = J/(mω) (1 − e^{−ωP})/(ωP) e^{ω(t_N − t)};
  // the impulse enters as Δċ = J/m. Both paths must agree: J*(P) = J*(0) · ωP/(1 − e^{−ωP}) for every
  // state, and J*(P → 0) = J*(0). Checked on states of the nominal walk in place.
  sw::WalkingModel m = model(0.8);
  sw::NominalWalk walk(m);
  sw::RecoveryProblem p(m);
  const double w = omega(m);
  for (const double t : {0.1, 0.45, 0.98, 1.7}) {
    const sw::WalkState s = walk.at(t);
    for (const double deg : {0.0, 135.0, 270.0}) {
      const double j0 = jstar(p, s, deg);
      EXPECT_NEAR(jstar(p, s, deg, 1e-7), j0, kResolution + 1e-6) << t << " " << deg;
      const double gain = w * 0.3 / -std::expm1(-w * 0.3);
      EXPECT_NEAR(jstar(p, s, deg, 0.3), j0 * gain, kResolution * (1.0 + gain)) << t << " " << deg;
    }
  }
}

TEST(RecoverableImpulse, FeasibleImpulsesFormAnIntervalAndGrowWithTheBounds) {
  // Convexity: the feasible J along a direction are [0, J*]. Larger CoP or footstep boxes only add
  // recoveries: J* does not decrease.
  sw::WalkingModel m = model(0.8);
  sw::NominalWalk walk(m);
  sw::RecoveryProblem p(m);
  const sw::WalkState s = walk.at(0.6);
  const Eigen::Vector2d d(1.0, 0.0);
  const double j = jstar(p, s, 0);
  for (const double f : {0.0, 0.25, 0.5, 0.75, 0.99}) EXPECT_TRUE(p.check(s, f * j * d, 0.0).feasible) << f;
  for (const double f : {1.01, 1.5, 3.0}) EXPECT_FALSE(p.check(s, (f * j + kResolution) * d, 0.0).feasible) << f;
  sw::WalkingModel wider = m;
  wider.preview.cop.single_half_length *= 1.2;
  sw::RecoveryProblem pw(wider);
  EXPECT_GT(jstar(pw, s, 0), j + 0.5);
  sw::WalkingModel longer = m;
  longer.preview.footsteps.x_max = 0.3;
  sw::RecoveryProblem pl(longer);
  EXPECT_GE(jstar(pl, s, 0), j - kResolution);
}

TEST(RecoverableImpulse, NominalWalkStepsInPlaceAndIsAlwaysRecoverable) {
  // The nominal state is the preview's own plan: J = 0 is feasible at every phase, the feet land at the
  // narrowest stance (in place, 0.19 m apart, x unchanged), and one gait cycle later the state repeats.
  const sw::WalkingModel m = model(0.8);
  sw::NominalWalk walk(m);
  sw::RecoveryProblem p(m);
  for (int i = 0; i < 40; ++i) {
    const sw::WalkState s = walk.at(0.1 * i);
    EXPECT_TRUE(p.check(s, Eigen::Vector2d::Zero(), 0.0).feasible) << s.time;
  }
  const sw::WalkState late = walk.at(3.3), later = walk.at(3.3 + 1.6);
  EXPECT_NEAR(std::abs(late.support.y() - late.previous_support.y()), 0.19, 1e-6);
  EXPECT_NEAR(late.support.x(), 0.0, 1e-6);
  EXPECT_LT((late.com_position - later.com_position).norm(), 2e-3);
  EXPECT_LT((late.com_velocity - later.com_velocity).norm(), 5e-3);
  // Between control cycles the state is the exact integration: at a cycle instant it is the cycle's.
  const sw::WalkState on = walk.at(1.0), off = walk.at(1.0 + 0.5 * m.control_period);
  EXPECT_LT((off.com_position - on.com_position).norm(), 0.5 * m.control_period * on.com_velocity.norm() + 1e-6);
}

TEST(RecoverableImpulse, RejectsBadInput) {
  const sw::WalkingModel m = model(4.0);
  sw::RecoveryProblem p(m);
  const sw::WalkState s = standing(m, 0.5, Eigen::Vector2d::Zero());
  EXPECT_THROW(p.check(s, Eigen::Vector2d(1.0, 0.0), -0.1), std::invalid_argument);
  EXPECT_THROW(p.check(s, Eigen::Vector2d(1.0, 0.0), 2.0), std::invalid_argument);  // outlasts the 1.6 s horizon
  EXPECT_THROW(sw::recoverableImpulse(p, s, Eigen::Vector2d::Zero(), 0.0), std::invalid_argument);
  EXPECT_THROW(sw::recoverableImpulse(p, s, Eigen::Vector2d(1.0, 0.0), 0.0, 0.0), std::invalid_argument);
  sw::WalkingModel bad = m;
  bad.mass = 0.0;
  EXPECT_THROW(sw::RecoveryProblem{bad}, std::invalid_argument);
  sw::WalkingModel odd = m;
  odd.timing.step_duration = 0.85;  // not a multiple of the 0.1 s sampling period
  EXPECT_THROW(sw::NominalWalk{odd}, std::invalid_argument);
  sw::NominalWalk walk(m);
  EXPECT_THROW(walk.at(-1.0), std::invalid_argument);
}
