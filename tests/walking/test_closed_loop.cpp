// Closed loop of the preview alone: every 5 ms the preview hierarchy is solved with stride::hqp::Solver and
// the point mass is integrated exactly over 5 ms with the first interval's CoP velocity and the solved c̈₀.
#include "preview_hierarchy.hpp"

#include "stride/hqp/solver.hpp"
#include "stride/walking/point_mass.hpp"
#include "stride/walking/preview.hpp"
#include "stride/walking/step_schedule.hpp"
#include "stride/walking/swing_foot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

namespace sw = stride::walking;
namespace hqp = stride::hqp;

namespace {

constexpr double kDt = 0.005;

struct Step {
  int index;
  sw::Foot foot;
  Eigen::Vector2d position;  // world
};

struct LoopResult {
  std::vector<Step> steps;             // footsteps as they became supports
  std::vector<Eigen::Vector2d> com, com_velocity;
  int cycles = 0, unsolved = 0, max_iterations = 0, total_iterations = 0;
  double worst_capturability = 0.0;    // ‖eq. 14 violation‖ over all cycles
  double worst_terminal_gap = 0.0;     // |ξ_N − z_N| of the solved previews
  double worst_bound_violation = 0.0;  // simple bounds
  double worst_landing_error = 0.0;    // |swing foot − footstep| at touchdown (xy), integrated eq. 16
  double worst_landing_height = 0.0;   // |swing foot height| at touchdown
  double worst_landing_speed = 0.0;    // |swing foot velocity| at touchdown
  double min_apex = 1e9, max_apex = 0.0;  // highest point of each swing
  int swings = 0;
  double worst_target_jump = 0.0;      // largest change of the next footstep between two cycles of a step
};

LoopResult run(double duration, const Eigen::Vector2d& com_velocity0, const Eigen::Vector2d& reference,
               double kick_time = -1.0, const Eigen::Vector2d& kick = Eigen::Vector2d::Zero(),
               double initial_double_support = 0.2,
               sw::SamplingPolicy policy = sw::SamplingPolicy::ShrinkFirstInterval) {
  sw::StepTiming timing;  // 0.8 s steps, 0.1 s DS, first swing = left
  timing.initial_double_support = initial_double_support;
  sw::PreviewSampling sampling;
  sampling.policy = policy;
  sw::StepSchedule schedule(timing, sampling);
  sw::PreviewHorizon horizon, previous;
  schedule.reserve(horizon);
  schedule.reserve(previous);
  sw::PointMassPreview preview(16), preview_prev(16);
  Eigen::VectorXd guess = Eigen::VectorXd::Zero(2 + 32 + 8);
  std::vector<hqp::RowStatus> bound_status(32 + 8);
  sw::PreviewInput in;
  in.com_height = 0.81;
  const double w = sw::pendulumFrequency(9.81, in.com_height);
  hqp::Hierarchy h;
  sw::testing::reservePreviewHierarchy(16, 4, h);
  hqp::Solver solver;
  solver.reserve(h);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 + 32 + 8);
  sw::testing::PreviewObjectives obj;
  obj.com_velocity_reference = reference;
  sw::TouchdownFreeze freeze(0.05);

  std::map<int, Eigen::Vector2d> world;  // absolute footstep → world position (once on the ground)
  world[0] = Eigen::Vector2d::Zero();    // mid-frame of the standing start
  world[1] = Eigen::Vector2d(0.0, -0.095);
  Eigen::Vector3d cx(0.0, com_velocity0.x(), 0.0), cy(0.0, com_velocity0.y(), 0.0);
  Eigen::Vector2d last_next_step = Eigen::Vector2d::Zero();
  LoopResult out;
  out.steps.push_back({1, sw::Foot::Right, world[1]});
  int last_support = 0, last_n = -1;
  sw::SwingFootRows swing;
  sw::FrozenCubic frozen_cubic;
  sw::reserveSwingFootRows(swing, 2 + 32 + 8);
  Eigen::Vector3d s_pos(0.0, 0.095, 0.0), s_vel = Eigen::Vector3d::Zero();  // the first swing foot (left)
  double apex = 0.0;
  bool swinging = false;
  for (int i = 0; i * kDt < duration; ++i) {
    const double t = i * kDt;
    if (kick_time >= 0.0 && std::abs(t - kick_time) < 0.5 * kDt) {
      cx(1) += kick.x();  // an impulse: instantaneous change of the CoM velocity
      cy(1) += kick.y();
    }
    schedule.horizon(t, horizon);
    const sw::GaitState g = horizon.now;  // a copy: horizon is swapped with previous below
    if (g.support_step != last_support) {
      // The footstep that just landed is where the previous solution put it.
      world[g.support_step] = world[last_support] + last_next_step;
      if (swinging) {  // touchdown of the integrated swing foot
        out.worst_landing_error = std::max(out.worst_landing_error, (s_pos.head<2>() - world[g.support_step]).norm());
        out.worst_landing_height = std::max(out.worst_landing_height, std::abs(s_pos.z()));
        out.worst_landing_speed = std::max(out.worst_landing_speed, s_vel.norm());
        out.min_apex = std::min(out.min_apex, apex);
        out.max_apex = std::max(out.max_apex, apex);
        ++out.swings;
        swinging = false;
      }
      if (g.support_step >= 2) out.steps.push_back({g.support_step, g.support_foot, world[g.support_step]});
      last_support = g.support_step;
    }
    in.com_position = Eigen::Vector2d(cx(0), cy(0));
    in.com_velocity = Eigen::Vector2d(cx(1), cy(1));
    in.support_position = world[g.support_step];
    in.previous_support_position = world[std::max(g.support_step - 1, 0)];
    in.freeze_next_step = freeze.update(g, last_next_step);
    in.frozen_next_step = freeze.value();
    preview.update(horizon, in);
    obj.previous_acceleration = Eigen::Vector2d(cx(2), cy(2));
    sw::testing::buildPreviewHierarchy(preview, obj, h);
    const sw::HorizonShift shift = sw::StepSchedule::shift(previous, horizon);
    // Hot start: the x guess re-expressed by geometry; the bound statuses moved with the samples and
    // footsteps they belong to (rows of levels 1-3 keep their meaning: the current CoP, eq. 14, objectives).
    const bool warm = shift.valid && !shift.structure_changed;
    if (warm) {
      sw::previewGuess(preview_prev, previous, x.head(last_n), t - kDt, preview, horizon, guess.head(h.n));
      x.head(h.n) = guess.head(h.n);
      const int N = 16, Kp = (last_n - 2 - 2 * N) / 2, K = preview.steps();
      for (int b = 0; b < h.bounds.count; ++b) bound_status[b] = hqp::RowStatus::Inactive;
      for (int k = 0; k + shift.dropped_samples < N; ++k)
        for (int a = 0; a < 2; ++a) bound_status[2 * k + a] = h.bounds.status[2 * (k + shift.dropped_samples) + a];
      for (int j = 0; j < K && j + shift.dropped_steps < Kp; ++j)
        for (int a = 0; a < 2; ++a)
          bound_status[2 * N + 2 * j + a] = h.bounds.status[2 * N + 2 * (j + shift.dropped_steps) + a];
      for (int b = 0; b < h.bounds.count; ++b) h.bounds.status[b] = bound_status[b];
    }
    const hqp::SolveInfo info = solver.solve(h, x.head(h.n), warm);
    std::swap(preview, preview_prev);  // preview_prev = this cycle's preview from here on
    last_n = h.n;
    std::swap(previous, horizon);
    ++out.cycles;
    out.total_iterations += info.iterations;
    out.max_iterations = std::max(out.max_iterations, info.iterations);
    if (info.status != hqp::SolveStatus::Solved) ++out.unsolved;
    const Eigen::VectorXd v = x.head(h.n);
    out.worst_capturability = std::max(out.worst_capturability, preview_prev.capturability().evaluate(v).norm());
    for (int j = 2; j < h.n; ++j)
      out.worst_bound_violation = std::max({out.worst_bound_violation, preview_prev.lowerBounds()(j) - v(j),
                                            v(j) - preview_prev.upperBounds()(j)});
    const Eigen::VectorXd X = preview_prev.comStates().evaluate(v), Z = preview_prev.copWorld().evaluate(v);
    for (int a = 0; a < 2; ++a)
      out.worst_terminal_gap = std::max(out.worst_terminal_gap,
                                        std::abs(X(6 * 15 + 3 * a) + X(6 * 15 + 3 * a + 1) / w - Z(30 + a)));
    if (preview_prev.steps() >= 1) {
      const Eigen::Vector2d next = v.segment<2>(preview_prev.stepColumn(1));
      if (g.phase == sw::Phase::Single && g.support_step == last_support && i > 0 && g.phase_elapsed > 0.0)
        out.worst_target_jump = std::max(out.worst_target_jump, (next - last_next_step).norm());
      last_next_step = next;
    }
    // Swing foot: follow s̈₀ of eq. 16 (the whole body would track it exactly).
    sw::swingFootRows(g, preview_prev, s_pos, s_vel, 0.0, sw::SwingFootParameters{}, in.freeze_next_step,
                      world[g.support_step] + freeze.value(), swing, &frozen_cubic);
    if (swing.active) {
      if (!swinging) {  // lift-off: the swing foot starts from its footstep, at rest
        s_pos << (g.support_step >= 2 ? world[g.support_step - 1] : Eigen::Vector2d(0.0, 0.095)), 0.0;
        s_vel.setZero();
        apex = 0.0;
        swinging = true;
        sw::swingFootRows(g, preview_prev, s_pos, s_vel, 0.0, sw::SwingFootParameters{}, in.freeze_next_step,
                          world[g.support_step] + freeze.value(), swing, &frozen_cubic);
      }
      const Eigen::Vector3d acc = swing.acceleration.evaluate(v);
      s_pos += kDt * s_vel + 0.5 * kDt * kDt * acc;
      s_vel += kDt * acc;
      apex = std::max(apex, s_pos.z());
    }
    // Apply the first interval: c̈₀ now, then ż = (z₁ − z₀)/T₁ for 5 ms.
    const double T1 = previous.samples[0].interval;
    for (int a = 0; a < 2; ++a) {
      Eigen::Vector3d& s = a == 0 ? cx : cy;
      s(2) = v(a);
      const double z0 = s(0) - s(2) / (w * w);
      const double zdot = (Z(a) - z0) / T1;
      s = sw::intervalStateMatrix(kDt, w) * s + sw::intervalInputVector(kDt, w) * zdot;
    }
    out.com.emplace_back(cx(0), cy(0));
    out.com_velocity.emplace_back(cx(1), cy(1));
  }
  return out;
}

Eigen::Vector2d meanVelocity(const LoopResult& r, double over) {
  const int n = static_cast<int>(over / kDt);
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (int i = static_cast<int>(r.com_velocity.size()) - n; i < static_cast<int>(r.com_velocity.size()); ++i)
    m += r.com_velocity[i];
  return m / n;
}

}  // namespace

TEST(ClosedLoopPreview, InitialLateralVelocityIsCaptured) {
  // Standing start with ċ₀ʸ = 0.3 m/s (capture point 0.086 m to the left) and an initial double support
  // of 0.8 s: the preview stops the mass inside the double-support box, brings it over the first support
  // foot before lift-off, then steps in place. Every preview is capturable.
  const LoopResult r = run(5.0, Eigen::Vector2d(0.0, 0.3), Eigen::Vector2d::Zero(), -1.0, Eigen::Vector2d::Zero(), 0.8);
  EXPECT_EQ(r.unsolved, 0);
  EXPECT_LT(r.worst_capturability, 1e-8);  // eq. 14 feasible at every cycle
  EXPECT_LT(r.worst_terminal_gap, 1e-8);    // capture point = z_N, inside the last support
  EXPECT_LT(r.worst_bound_violation, 1e-9);
  EXPECT_LT(meanVelocity(r, 1.6).norm(), 0.01);
  // With the default 0.2 s standing start the right foot must carry the mass 0.7 s while it moves left at
  // 0.3 m/s: not capturable in two steps. The capturability level reports it (it is violated at t = 0)
  // instead of breaking the bounds above it.
  const LoopResult short_start = run(0.005, Eigen::Vector2d(0.0, 0.3), Eigen::Vector2d::Zero());
  EXPECT_GT(short_start.worst_capturability, 1e-3);
  EXPECT_LT(short_start.worst_bound_violation, 1e-9);
}

TEST(ClosedLoopPreview, LateralPushInSingleSupportIsCapturedWithinThePreviewedSteps) {
  // Walking in place; at t = 2.0 s (single support on the right foot, 0.5 s before the left foot lands)
  // the CoM receives +0.1 m/s along y ("pushed from the right"): the swing (left) foot lands further left
  // and every preview still comes to rest within its two steps. (From 0.2 m/s on, this point mass
  // alone — CoP within the 5.8 cm wide sole, 0.7 s single supports — cannot be captured in two steps:
  // the capturability level is then violated, as the paper allows.)
  const LoopResult ref = run(5.0, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  const LoopResult r = run(5.0, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 2.0, Eigen::Vector2d(0.0, 0.1));
  EXPECT_EQ(r.unsolved, 0);
  EXPECT_LT(r.worst_capturability, 1e-8);
  EXPECT_LT(r.worst_terminal_gap, 1e-8);
  EXPECT_LT(r.worst_bound_violation, 1e-9);
  ASSERT_GE(r.steps.size(), 6u);
  // Footstep 4 (left, lands at 2.5 s) is placed further left than without the push.
  const auto lateral = [](const LoopResult& x, int i) { return x.steps[i].position.y() - x.steps[i - 1].position.y(); };
  EXPECT_NEAR(lateral(ref, 3), 0.19, 1e-6);   // in place: the narrowest stance
  EXPECT_GT(lateral(r, 3), lateral(ref, 3) + 0.01);
  EXPECT_LE(lateral(r, 3), 0.30 + 1e-9);
  // Back to stepping in place, displaced to the left.
  const Eigen::Vector2d mean = meanVelocity(r, 1.6);
  EXPECT_LT(mean.norm(), 0.02) << mean.transpose();
  const Eigen::Vector2d a = r.steps.back().position, b = r.steps[r.steps.size() - 2].position;
  EXPECT_GT(0.5 * (a.y() + b.y()), 0.01);
  std::printf("[ closed loop (a) ] cycles %d, iterations mean %.2f max %d; footstep 4 lateral %.3f (no push %.3f); "
              "stance centre y %.3f; mean c-dot (%.4f, %.4f)\n",
              r.cycles, double(r.total_iterations) / r.cycles, r.max_iterations, lateral(r, 3), lateral(ref, 3),
              0.5 * (a.y() + b.y()), mean.x(), mean.y());
}

TEST(ClosedLoopPreview, ForwardVelocityTargetWalksWithAlternatingBoundedSteps) {
  const LoopResult r = run(8.0, Eigen::Vector2d::Zero(), Eigen::Vector2d(0.3, 0.0));
  EXPECT_EQ(r.unsolved, 0);
  EXPECT_LT(r.worst_capturability, 1e-8);
  EXPECT_LT(r.worst_bound_violation, 1e-9);
  ASSERT_GE(r.steps.size(), 8u);
  for (std::size_t i = 1; i < r.steps.size(); ++i) {
    const Eigen::Vector2d d = r.steps[i].position - r.steps[i - 1].position;  // yaw 0: world = foot frame
    EXPECT_NE(r.steps[i].foot, r.steps[i - 1].foot) << "alternation at step " << i;
    EXPECT_LE(std::abs(d.x()), 0.2 + 1e-9) << i;
    const double lateral = r.steps[i].foot == sw::Foot::Left ? d.y() : -d.y();
    EXPECT_GE(lateral, 0.19 - 1e-9) << i;
    EXPECT_LE(lateral, 0.30 + 1e-9) << i;
  }
  // It walks forward: every step after the first two advances, the mean speed over the last two steps is
  // well above zero and below what the step bounds allow (0.2 m per 0.8 s). It stays below the reference:
  // the terminal constraint makes every preview stop within two steps, and the CoM velocity weight (0.5)
  // is small against CoP centering (150).
  for (std::size_t i = 3; i < r.steps.size(); ++i)
    EXPECT_GT(r.steps[i].position.x() - r.steps[i - 1].position.x(), 0.05) << i;
  const Eigen::Vector2d mean = meanVelocity(r, 1.6);
  EXPECT_GT(mean.x(), 0.08);
  EXPECT_LT(mean.x(), 0.25 + 1e-6);
  EXPECT_LT(std::abs(mean.y()), 0.02);
  const double last = r.steps.back().position.x() - r.steps[r.steps.size() - 2].position.x();
  // The swing foot follows eq. 16 with the touchdown freeze and lands on its footstep, at rest.
  EXPECT_EQ(r.swings, static_cast<int>(r.steps.size()) - 1);
  EXPECT_LT(r.worst_landing_error, 1e-4);
  EXPECT_LT(r.worst_landing_height, 1e-4);
  EXPECT_LT(r.worst_landing_speed, 5e-3);
  EXPECT_NEAR(r.max_apex, 0.07, 1e-3);
  EXPECT_NEAR(r.min_apex, 0.07, 1e-3);
  std::printf("[ swing foot ] %d swings: landing error %.2e m, height %.2e m, speed %.2e m/s, apex [%.4f, %.4f] m\n",
              r.swings, r.worst_landing_error, r.worst_landing_height, r.worst_landing_speed, r.min_apex, r.max_apex);
  std::printf("[ closed loop (b) ] cycles %d, iterations mean %.2f max %d, %zu steps, mean ċ (%.3f, %.3f), last step %.3f\n",
              r.cycles, double(r.total_iterations) / r.cycles, r.max_iterations, r.steps.size(), mean.x(),
              mean.y(), last);
}

TEST(ClosedLoopPreview, SamplingPoliciesCompared) {
  // The same forward walk under both sampling policies. Anchored grid: the planned footstep moves by up
  // to ~2 cm at a grid crossing early in the step and then settles, the swing foot lands at rest.
  // Uniform shift with sliding transition frames (thesis (b)): the problem data change continuously, the
  // footstep moves by a few mm every cycle all along the step, and the swing foot, still chasing it when
  // the target freezes, lands with a residual velocity.
  const LoopResult a = run(4.0, Eigen::Vector2d::Zero(), Eigen::Vector2d(0.3, 0.0), -1.0, Eigen::Vector2d::Zero(),
                           0.2, sw::SamplingPolicy::ShrinkFirstInterval);
  const LoopResult b = run(4.0, Eigen::Vector2d::Zero(), Eigen::Vector2d(0.3, 0.0), -1.0, Eigen::Vector2d::Zero(),
                           0.2, sw::SamplingPolicy::ShiftWholeHorizon);
  EXPECT_EQ(a.unsolved + b.unsolved, 0);
  EXPECT_LT(a.worst_capturability, 1e-8);  // (b) is not always capturable right after the standing start
  EXPECT_LT(a.worst_bound_violation + b.worst_bound_violation, 1e-9);
  EXPECT_LT(a.worst_landing_speed, 5e-3);
  EXPECT_LT(a.worst_landing_speed, b.worst_landing_speed);
  EXPECT_LT(b.worst_target_jump, a.worst_target_jump);
  std::printf("[ policies ] largest footstep change per cycle: anchored %.4f m, uniform shift %.4f m; "
              "touchdown speed %.4f vs %.4f m/s; mean iterations %.2f vs %.2f (max %d vs %d); "
              "worst eq. 14 violation %.1e vs %.1e\n",
              a.worst_target_jump, b.worst_target_jump, a.worst_landing_speed, b.worst_landing_speed,
              double(a.total_iterations) / a.cycles, double(b.total_iterations) / b.cycles, a.max_iterations,
              b.max_iterations, a.worst_capturability, b.worst_capturability);
}
