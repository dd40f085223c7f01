// Swing-foot cubic (eq. 16, 20): gains against the cubic solved from its four boundary conditions and
// finite differences of that polynomial; rows as affine functions of Δp̂₁; the touchdown policy.
#include "stride/walking/swing_foot.hpp"

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include <random>

namespace sw = stride::walking;

namespace {

// s(τ) = a τ³ + b τ² + c τ + d from s(0) = s0, ṡ(0) = v0, s(l) = sl, ṡ(l) = 0 (generic 4×4 solve).
Eigen::Vector4d cubicThrough(double s0, double v0, double sl, double l) {
  Eigen::Matrix4d M;
  M << 0, 0, 0, 1,
       0, 0, 1, 0,
       l * l * l, l * l, l, 1,
       3 * l * l, 2 * l, 1, 0;
  return M.fullPivLu().solve(Eigen::Vector4d(s0, v0, sl, 0.0));
}
double eval(const Eigen::Vector4d& p, double t) { return ((p(0) * t + p(1)) * t + p(2)) * t + p(3); }

}  // namespace

TEST(SwingFoot, GainsMatchCubicAndFiniteDifferences) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0), len(0.05, 0.7);
  for (int i = 0; i < 50; ++i) {
    const double s0 = u(rng), v0 = u(rng), sl = u(rng), l = len(rng);
    const Eigen::Vector4d p = cubicThrough(s0, v0, sl, l);
    const sw::CubicGains ga = sw::cubicAccelerationGains(l), gj = sw::cubicJerkGains(l);
    const double acc = ga.target * sl + ga.position * s0 + ga.velocity * v0;
    const double jerk = gj.target * sl + gj.position * s0 + gj.velocity * v0;
    EXPECT_NEAR(acc, 2.0 * p(1), 1e-9 * std::max(1.0, std::abs(acc)));
    EXPECT_NEAR(jerk, 6.0 * p(0), 1e-9 * std::max(1.0, std::abs(jerk)));
    // Finite differences of the polynomial itself.
    const double d = 1e-3;
    const double acc_fd = (eval(p, d) - 2.0 * eval(p, 0.0) + eval(p, -d)) / (d * d);
    EXPECT_NEAR(acc, acc_fd, 1e-5 * std::max(1.0, std::abs(acc)));
    const double t = 0.3 * l;
    const double jerk_fd = (eval(p, t + 2 * d) - 2 * eval(p, t + d) + 2 * eval(p, t - d) - eval(p, t - 2 * d)) /
                           (2 * d * d * d);
    EXPECT_NEAR(jerk, jerk_fd, 1e-4 * std::max(1.0, std::abs(jerk)));
    // The cubic reaches the target at rest.
    EXPECT_NEAR(eval(p, l), sl, 1e-12);
  }
  EXPECT_THROW(sw::cubicAccelerationGains(0.0), std::invalid_argument);
}

namespace {
struct SwingSetup {
  sw::StepSchedule schedule;
  sw::PreviewHorizon horizon;
  sw::PointMassPreview preview{16};
  sw::PreviewInput input;
  sw::SwingFootRows rows;
  explicit SwingSetup(double t) {
    schedule.reserve(horizon);
    schedule.horizon(t, horizon);
    input.support_position = Eigen::Vector2d(0.3, -0.1);
    preview.update(horizon, input);
    sw::reserveSwingFootRows(rows, 2 + 32 + 8);
  }
};
}  // namespace

TEST(SwingFoot, RowsAreAffineInNextFootstep) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const sw::SwingFootParameters par;  // h = 0.07, l_min = 0.05
  for (double t : {0.3, 0.5, 0.62, 0.8}) {
    SwingSetup s(t);
    const sw::GaitState g = s.schedule.state(t);
    const Eigen::Vector3d p0(u(rng), u(rng), 0.03), v0(u(rng), u(rng), 0.1 * u(rng));
    sw::swingFootRows(g, s.preview, p0, v0, 0.0, par, false, Eigen::Vector2d::Zero(), s.rows);
    ASSERT_TRUE(s.rows.active);
    Eigen::VectorXd v = Eigen::VectorXd::Random(s.preview.variables());
    const Eigen::Vector2d target = s.input.support_position + v.segment<2>(s.preview.stepColumn(1));
    const Eigen::VectorXd acc = s.rows.acceleration.evaluate(v), jerk = s.rows.jerk.evaluate(v);
    const double l = g.step_remaining;
    for (int a = 0; a < 2; ++a) {
      const Eigen::Vector4d p = cubicThrough(p0(a), v0(a), target(a), l);
      EXPECT_NEAR(acc(a), 2.0 * p(1), 1e-9 * std::max(1.0, std::abs(acc(a)))) << t;
      EXPECT_NEAR(jerk(a), 6.0 * p(0), 1e-9 * std::max(1.0, std::abs(jerk(a)))) << t;
    }
    // Vertical: apex h at mid single support, ground at touchdown.
    const double half = 0.35, elapsed = t - 0.2;
    const bool rising = elapsed < half;
    const Eigen::Vector4d pz = cubicThrough(p0(2), v0(2), rising ? 0.07 : 0.0, rising ? half - elapsed : l);
    EXPECT_NEAR(acc(2), 2.0 * pz(1), 1e-9 * std::max(1.0, std::abs(acc(2)))) << t;
    EXPECT_DOUBLE_EQ(s.rows.target_z, rising ? 0.07 : 0.0);
  }
  // No swing foot in double support.
  SwingSetup ds(0.95);
  sw::swingFootRows(ds.schedule.state(0.95), ds.preview, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0,
                    par, false, Eigen::Vector2d::Zero(), ds.rows);
  EXPECT_FALSE(ds.rows.active);
  EXPECT_EQ(ds.rows.acceleration.rows, 0);
}

TEST(SwingFoot, TouchdownPolicyFreezesAndClamps) {
  const sw::SwingFootParameters par;
  // 20 ms before touchdown: l is clamped to 0.05 s, the target is the frozen constant.
  SwingSetup s(0.88);
  const sw::GaitState g = s.schedule.state(0.88);
  ASSERT_NEAR(g.step_remaining, 0.02, 1e-12);
  const Eigen::Vector3d p0(0.29, 0.09, 0.004), v0(0.2, -0.1, -0.2);
  const Eigen::Vector2d frozen(0.3, 0.1);
  sw::swingFootRows(g, s.preview, p0, v0, 0.0, par, true, frozen, s.rows);
  EXPECT_TRUE(s.rows.frozen);
  EXPECT_DOUBLE_EQ(s.rows.remaining_xy, 0.05);
  EXPECT_DOUBLE_EQ(s.rows.remaining_z, 0.05);
  EXPECT_EQ(s.rows.acceleration.matrix().norm(), 0.0);  // does not depend on the variables any more
  EXPECT_EQ(s.rows.jerk.matrix().norm(), 0.0);
  const Eigen::VectorXd acc = s.rows.acceleration.evaluate(Eigen::VectorXd::Zero(s.preview.variables()));
  for (int a = 0; a < 2; ++a) {
    const Eigen::Vector4d p = cubicThrough(p0(a), v0(a), frozen(a), 0.05);
    EXPECT_NEAR(acc(a), 2.0 * p(1), 1e-9 * std::abs(acc(a)));
  }
  // Bounded gains: |s̈₀| ≤ 6|Δ|/l_min² + 4|ṡ₀|/l_min whatever the remaining time.
  for (double t : {0.86, 0.89, 0.8999}) {
    sw::swingFootRows(s.schedule.state(t), s.preview, p0, v0, 0.0, par, true, frozen, s.rows);
    const Eigen::VectorXd a = s.rows.acceleration.evaluate(Eigen::VectorXd::Zero(s.preview.variables()));
    EXPECT_LE(std::abs(a(0)), 6 * 0.01 / 0.0025 + 4 * 0.2 / 0.05 + 1e-9) << t;
  }

  // The freeze state machine.
  sw::TouchdownFreeze freeze(0.05);
  sw::StepSchedule sched;
  EXPECT_FALSE(freeze.update(sched.state(0.80), Eigen::Vector2d(0.1, 0.2)));
  EXPECT_FALSE(freeze.update(sched.state(0.84), Eigen::Vector2d(0.1, 0.2)));  // 60 ms left: not yet
  EXPECT_TRUE(freeze.update(sched.state(0.855), Eigen::Vector2d(0.11, 0.21)));
  EXPECT_TRUE(freeze.update(sched.state(0.86), Eigen::Vector2d(0.5, 0.5)));    // later solutions ignored
  EXPECT_EQ(freeze.value(), Eigen::Vector2d(0.11, 0.21));
  EXPECT_FALSE(freeze.update(sched.state(0.90), Eigen::Vector2d(0.0, 0.0)));   // double support: released
  EXPECT_TRUE(freeze.update(sched.state(1.66), Eigen::Vector2d(0.2, -0.2)));   // next step freezes anew
  EXPECT_EQ(freeze.value(), Eigen::Vector2d(0.2, -0.2));
}

TEST(SwingFoot, FrozenCubicIsPlayedFeedForward) {
  SwingSetup s(0.853);  // 47 ms before touchdown: frozen
  const sw::SwingFootParameters par;
  sw::FrozenCubic plan;
  const Eigen::Vector3d p0(0.28, 0.1, 0.01), v0(0.3, -0.05, -0.2);
  const Eigen::Vector2d target(0.3, 0.095);
  const double l = s.schedule.state(0.853).step_remaining;
  sw::swingFootRows(s.schedule.state(0.853), s.preview, p0, v0, 0.0, par, true, target, s.rows, &plan);
  ASSERT_TRUE(plan.valid);
  EXPECT_NEAR(plan.duration, l, 1e-12);
  const Eigen::Vector3d goal(target.x(), target.y(), 0.0);
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector4d p = cubicThrough(p0(a), v0(a), goal(a), l);
    // Later cycles ignore the state passed in and play the cubic planned at the freeze.
    for (double t : {0.853, 0.87, 0.895}) {
      const double tau = t - 0.853;
      sw::swingFootRows(s.schedule.state(t), s.preview, Eigen::Vector3d::Constant(9.0), Eigen::Vector3d::Zero(),
                        0.0, par, true, target, s.rows, &plan);
      const Eigen::VectorXd acc = s.rows.acceleration.evaluate(Eigen::VectorXd::Zero(s.preview.variables()));
      EXPECT_NEAR(acc(a), 6.0 * p(0) * tau + 2.0 * p(1), 1e-8 * std::max(1.0, std::abs(acc(a)))) << a << " " << t;
      if (a < 2) {
        const Eigen::VectorXd jerk = s.rows.jerk.evaluate(Eigen::VectorXd::Zero(s.preview.variables()));
        EXPECT_NEAR(jerk(a), 6.0 * p(0), 1e-8 * std::max(1.0, std::abs(jerk(a))));
      }
    }
  }
  EXPECT_EQ(s.rows.acceleration.matrix().norm(), 0.0);
  // Unfrozen calls drop the plan; the next freeze plans anew.
  sw::swingFootRows(s.schedule.state(0.6), s.preview, p0, v0, 0.0, par, false, target, s.rows, &plan);
  EXPECT_FALSE(plan.valid);
}
