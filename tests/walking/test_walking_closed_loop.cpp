// Closed loop of the 5-level HRP-2 walking hierarchy on an ideal integrator: every 5 ms the controller's q̈
// is integrated exactly for constant acceleration (q⁺ = q ⊕ (v + q̈ dt/2) dt, v⁺ = v + q̈ dt); the stance
// feet stay where the contact constraint (eq. 8) keeps them. The hand objective is removed, so the robot
// should walk in place; with the capturability level deactivated it should be measurably less balanced.
#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/model/configuration.hpp>
#include <stride/plugins/support_state.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

namespace sc = stride::core;

namespace {

constexpr double kDt = 0.005;

struct LoopStats {
  int cycles = 0, not_solved = 0, fallbacks = 0;
  long iterations = 0;                ///< active-set changes over all cycles
  int max_iterations = 0;
  double min_com_height = 1e9;
  double base_drift = 0.0;            ///< largest horizontal distance of the base from its start [m]
  int touchdowns = 0;                 ///< swing phases that ended with the foot lifted > 2 cm at its apex
  int alternation_errors = 0;         ///< consecutive swings of the same foot
  double max_apex = 0.0;
  double max_landing_offset = 0.0;    ///< largest distance of a landed sole from where that foot started [m]
  double max_capture_offset = 0.0;    ///< largest |capture point − support footstep| [m]
  double max_cop_offset = 0.0;        ///< largest |planned CoP (sample 1) − support footstep| [m]
  double fall_time = -1.0;            ///< first time the CoM dropped under 0.7 m (−1: never)
  double max_capturability_residual = 0.0;
};

/// An impulse on the torso (eq. 23-24): H (v⁺ − v⁻) = J_dᵀ r_d + J_cᵀ r_c with J_c v⁺ = 0 for the supports.
struct Push {
  double time = -1.0;
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();  ///< N s, world, at the torso frame origin
  double duration = 0.0;  ///< s; > 0: a force pulse, impulse · dt / duration each cycle of [time, time + duration)
};

/// Called every cycle after the push (if any) with the CoM velocity jump the push gave this cycle [m/s].
using CycleObserver = std::function<void(double t, const Eigen::Vector2d& push_com_jump)>;

void applyPush(const sc::Controller& c, const Push& push, sc::RobotState& s) {
  const auto& robot = c.component<sc::RobotModel>("robot");
  const auto& ss = c.component<stride::plugins::SupportState>("schedule");
  const stride::Model& m = robot.model();
  const stride::Data& d = robot.data();
  int rows = 0;
  for (int i = 0; i < ss.surfaceCount(); ++i) rows += ss.inSupport(i) ? 6 : 0;
  Eigen::MatrixXd Jc(rows, m.nv);
  for (int i = 0, r = 0; i < ss.surfaceCount(); ++i)
    if (ss.inSupport(i)) {
      Jc.middleRows(r, 6) = d.frame_jacobian[m.frameId(ss.surface(i).frame)];
      r += 6;
    }
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(m.nv + rows, m.nv + rows);
  K.topLeftCorner(m.nv, m.nv) = d.H;
  K.topRightCorner(m.nv, rows) = -Jc.transpose();
  K.bottomLeftCorner(rows, m.nv) = Jc;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m.nv + rows);
  rhs.head(m.nv) = d.H * s.v + d.frame_jacobian[m.frameId("torso")].topRows<3>().transpose() * push.impulse;
  s.v = K.fullPivLu().solve(rhs).head(m.nv);
}

LoopStats walk(sc::Controller& c, double duration, const char* dump = nullptr, const Push& push = {},
               const CycleObserver& observe = {}) {
  const auto& robot = c.component<sc::RobotModel>("robot");
  const auto& ss = c.component<stride::plugins::SupportState>("schedule");
  sc::RobotState s = c.initialState();
  const Eigen::Vector2d base0 = s.q.head<2>();
  Eigen::VectorXd q_next(s.q.size());
  std::ofstream dump_file;
  if (dump) {
    dump_file.open(dump);
    c.setProblemDump(&dump_file);
  }
  LoopStats st;
  int last_swing = -1, previous_swing_foot = -1;
  Eigen::Vector2d start[2];
  c.assemble(s, 0.0);
  for (int i = 0; i < 2; ++i)
    start[i] = robot.data().frame_translation[robot.model().frameId(ss.surface(i).frame)].head<2>();
  double apex = 0.0;
  for (int i = 0; i * kDt < duration; ++i) {
    const double t = i * kDt;
    // STRIDE_WALKING_DUMP_AT=<t>: dump only the cycle at that time (for stride-hqp).
    static const char* dump_at = std::getenv("STRIDE_WALKING_DUMP_AT");
    const bool dump_this = dump_at && std::abs(t - std::atof(dump_at)) < 0.5 * kDt;
    if (dump_this) {
      dump_file.open(std::string("walking_cycle_") + dump_at + ".txt");
      c.setProblemDump(&dump_file);
    }
    // STRIDE_WALKING_DUMP_UNSOLVED=<prefix>: every cycle the solver did not solve goes to <prefix><t>.txt.
    static const char* dump_unsolved = std::getenv("STRIDE_WALKING_DUMP_UNSOLVED");
    std::ostringstream cycle_dump;
    if (dump_unsolved && !dump_this && !dump) c.setProblemDump(&cycle_dump);
    const sc::CycleResult& r = c.update(s, t);
    if (dump_this) {
      c.setProblemDump(nullptr);
      dump_file.close();
    }
    if (dump_unsolved && !dump_this && !dump) {
      c.setProblemDump(nullptr);
      if (r.solver_status != stride::hqp::SolveStatus::Solved) {
        char name[64];
        std::snprintf(name, sizeof name, "%.3f.txt", t);
        std::ofstream(std::string(dump_unsolved) + name) << cycle_dump.str();
      }
    }
    ++st.cycles;
    st.iterations += r.iterations;
    st.max_iterations = std::max(st.max_iterations, r.iterations);
    if (r.status != sc::CycleStatus::Solved) {
      if (st.not_solved < 3) std::printf("[ loop     ] t = %.3f s: %s (%s)\n", t, sc::toString(r.status), r.message);
      ++st.not_solved;
    }
    if (r.status == sc::CycleStatus::Fallback) ++st.fallbacks;
    const stride::Data& d = robot.data();
    st.min_com_height = std::min(st.min_com_height, d.com.z());
    if (d.com.z() < 0.7 && st.fall_time < 0.0) st.fall_time = t;
    st.base_drift = std::max(st.base_drift, (s.q.head<2>() - base0).norm());
    const Eigen::Vector2d support = c.signal("preview.support");
    st.max_capture_offset = std::max(st.max_capture_offset, (Eigen::Vector2d(c.signal("preview.capture_point")) - support).norm());
    st.max_cop_offset = std::max(st.max_cop_offset, (Eigen::Vector2d(c.signal("preview.planned_cop")) - support).norm());
    if (c.active("capturability"))
      st.max_capturability_residual = std::max(st.max_capturability_residual, c.signal("capturability.residual").norm());
    const int swing = ss.swingSurface();
    if (swing >= 0) {
      const auto f = robot.model().frameId(ss.surface(swing).frame);
      apex = std::max(apex, d.frame_translation[f].z());
    }
    if (last_swing >= 0 && swing != last_swing) {  // a touchdown
      if (apex > 0.02) ++st.touchdowns;
      const auto f = robot.model().frameId(ss.surface(last_swing).frame);
      st.max_landing_offset = std::max(st.max_landing_offset, (d.frame_translation[f].head<2>() - start[last_swing]).norm());
      if (last_swing == previous_swing_foot) ++st.alternation_errors;
      st.max_apex = std::max(st.max_apex, apex);
      previous_swing_foot = last_swing;
      apex = 0.0;
    }
    last_swing = swing;
    if (st.fall_time >= 0.0 && t > st.fall_time + 0.2) break;
    const Eigen::Vector2d com_velocity = (robot.data().com_jacobian * s.v).head<2>();
    if (push.duration <= 0.0 && push.time >= 0.0 && std::abs(t - push.time) < 0.5 * kDt) applyPush(c, push, s);
    if (push.duration > 0.0 && t > push.time - 0.5 * kDt && t < push.time + push.duration - 0.5 * kDt)
      applyPush(c, Push{t, push.impulse * (kDt / push.duration)}, s);
    if (observe) observe(t, (robot.data().com_jacobian * s.v).head<2>() - com_velocity);
    const Eigen::VectorXd qdd = c.value("qdd");
    stride::integrate(robot.model(), s.q, s.v + 0.5 * kDt * qdd, kDt, q_next);
    s.q = q_next;
    s.v += kDt * qdd;
  }
  if (dump) c.setProblemDump(nullptr);
  return st;
}

void print(const char* name, const LoopStats& s) {
  std::printf(
      "[ loop     ] %s: %d cycles, %d not solved (%d fallbacks), active-set changes mean %.2f max %d, min CoM height %.3f m, base drift %.3f m, "
      "%d touchdowns (%d alternation errors, apex %.3f m, max landing offset %.3f m), max |capture point - support| %.3f m, "
      "max |CoP_1 - support| %.3f m, fall at %.3f s, max capturability residual %.2e\n",
      name, s.cycles, s.not_solved, s.fallbacks, double(s.iterations) / s.cycles, s.max_iterations, s.min_com_height, s.base_drift, s.touchdowns, s.alternation_errors,
      s.max_apex, s.max_landing_offset, s.max_capture_offset, s.max_cop_offset, s.fall_time, s.max_capturability_residual);
}

std::string config() { return std::string(STRIDE_SOURCE_DIR) + "/configs/hrp2_walking.xml"; }

TEST(WalkingClosedLoop, WalksInPlaceWithoutTheHand) {
  sc::Controller c(config());
  c.setActive("hand", false);
  const LoopStats s = walk(c, 3.0, std::getenv("STRIDE_WALKING_DUMP"));
  print("walk in place", s);
  EXPECT_LT(s.fall_time, 0.0);
  EXPECT_GT(s.min_com_height, 0.7);
  EXPECT_LT(s.base_drift, 0.1);          // the base sways over the support foot, it does not travel
  // Stepping in place: each foot lands within half the largest step (0.2 m) of where it started (measured 0.052 m).
  EXPECT_LT(s.max_landing_offset, 0.1);
  EXPECT_LT(s.max_capturability_residual, 1e-8);
  EXPECT_GE(s.touchdowns, 3);  // swings end at 0.9, 1.7, 2.5 s
  EXPECT_EQ(s.alternation_errors, 0);
  EXPECT_EQ(s.fallbacks, 0);
}

TEST(WalkingClosedLoop, ThreeLevelFileWalksInPlace) {
  sc::Controller c(std::string(STRIDE_SOURCE_DIR) + "/configs/hrp2_walking_3level.xml");
  c.setActive("hand", false);
  const LoopStats s = walk(c, 3.0);
  print("3 levels, walk in place", s);
  EXPECT_LT(s.fall_time, 0.0);
  EXPECT_GE(s.touchdowns, 3);
  EXPECT_EQ(s.alternation_errors, 0);
}

TEST(WalkingClosedLoop, HandTargetOutOfReachMakesItWalk) {
  sc::Controller c(config());
  c.setParameterText("hand", "target", "1.2 -0.85 0.85");  // the publications' first target, out of reach
  const LoopStats s = walk(c, 4.0);
  print("hand target (1.2, -0.85)", s);
  const auto& robot = c.component<sc::RobotModel>("robot");
  const Eigen::Vector3d hand = robot.data().frame_translation[robot.model().frameId("r_hand")];
  std::printf("[ loop     ] hand at (%.3f, %.3f, %.3f), base at (%.3f, %.3f)\n", hand.x(), hand.y(), hand.z(),
              c.signal("preview.support")(0), c.signal("preview.support")(1));
  // Measured: 4 alternating touchdowns, the base 0.71 m away, the hand within 5 cm of the target at 4 s.
  EXPECT_LT(s.fall_time, 0.0);
  EXPECT_EQ(s.fallbacks, 0);
  EXPECT_GE(s.touchdowns, 4);
  EXPECT_EQ(s.alternation_errors, 0);
  EXPECT_GT(s.base_drift, 0.4);  // it walked toward the target
  EXPECT_LT((hand - Eigen::Vector3d(1.2, -0.85, 0.85)).norm(), 0.1);
  EXPECT_LT(s.max_capturability_residual, 1e-8);
}

TEST(WalkingClosedLoop, RecoversFromALateralPush) {
  // Test 2 of the publications: +15 N s along +y on the torso at 2.5 s (from the right), here while walking
  // in place (the left foot swings from 2.6 s).
  sc::Controller c(config());
  c.setActive("hand", false);
  Push push;
  push.time = 2.5;
  push.impulse = Eigen::Vector3d(0.0, 15.0, 0.0);
  const LoopStats s = walk(c, 5.0, nullptr, push);
  print("push +15 N s along y at 2.5 s", s);
  // Measured: no fall, 6 alternating touchdowns in 5 s, feet re-placed up to 8.8 cm from their start; eq. 14
  // is infeasible right after the push (residual up to 2.8, on its own level) and 6 cycles hit the cap.
  EXPECT_LT(s.fall_time, 0.0);
  EXPECT_EQ(s.fallbacks, 0);
  EXPECT_GE(s.touchdowns, 5);
  EXPECT_EQ(s.alternation_errors, 0);
  EXPECT_GT(s.min_com_height, 0.7);
}

TEST(WalkingClosedLoop, AnEarlierTouchdownCatchesAPushTheFixedTimingCannot) {
  // +14 N s along +y (toward the swinging left foot) 0.15 s after the left lift-off at 1.8 s. The walking
  // model's limit there is 7.6 N s with the paper's fixed timing and 14.9 N s when the current step may
  // land earlier (stride-jstar, configs/hrp2_walking[_adaptive_timing].xml at the same phase of walking in
  // place): the fixed timing falls, the adaptive one brings the touchdown forward and recovers.
  const Push push{1.95, Eigen::Vector3d(0.0, 14.0, 0.0)};
  sc::Controller fixed(config()), adaptive(std::string(STRIDE_SOURCE_DIR) + "/configs/hrp2_walking_adaptive_timing.xml");
  fixed.setActive("hand", false);
  adaptive.setActive("hand", false);
  const LoopStats a = walk(fixed, 4.5, nullptr, push), b = walk(adaptive, 4.5, nullptr, push);
  print("fixed timing, push +14 N s along y at 1.95 s", a);
  print("adaptive timing, the same push", b);
  EXPECT_GE(a.fall_time, 0.0);
  EXPECT_LT(b.fall_time, 0.0);
  EXPECT_EQ(b.fallbacks, 0);
  EXPECT_EQ(b.alternation_errors, 0);
  EXPECT_GE(b.touchdowns, 4);
  const double advanced = adaptive.signal("preview.touchdown_advance")(1);
  std::printf("[ loop     ] touchdowns advanced by %.3f s in all\n", advanced);
  EXPECT_GT(advanced, 0.05);
  EXPECT_LE(advanced, 0.7 - 0.15 - 0.3 + 1e-9);  // at most what min_step_remaining leaves of this swing
}

TEST(WalkingClosedLoop, TheEstimatedForceIsTheCoMVelocityThePushAddedAndNothingElse) {
  // configs/hrp2_walking_push_recovery_force.xml with the observer's threshold at 0: a 0.3 s pulse of
  // 20 N s along +y on the torso at 2.5 s (67 N). The observer must read, per unit mass, the CoM velocity
  // the push added each cycle (the contacts absorb part of it: less than F/m), from 0.1 s into the pulse
  // (the filter settled); and nothing else while the robot walks unpushed, however fast it moves.
  sc::Controller c(std::string(STRIDE_SOURCE_DIR) + "/configs/hrp2_walking_push_recovery_force.xml");
  c.setActive("hand", false);
  c.setParameter("preview", "external_force_threshold", 0.0);
  const Push push{2.5, Eigen::Vector3d(0.0, 20.0, 0.0), 0.3};
  const double settle = 0.1;
  double quiet = 0.0, worst = 0.0, pushed = 0.0;
  Eigen::Vector2d jump = Eigen::Vector2d::Zero(), sum_estimate = Eigen::Vector2d::Zero(),
                  sum_applied = Eigen::Vector2d::Zero();
  int compared = 0;
  const LoopStats s = walk(c, 4.5, nullptr, push, [&](double t, const Eigen::Vector2d& push_jump) {
    const Eigen::Vector2d estimate = c.signal("preview.external_acceleration");  // this cycle's, from v(t)
    if (t < push.time) quiet = std::max(quiet, estimate.norm());
    if (t > push.time + settle && t < push.time + push.duration - 1e-9) {
      const Eigen::Vector2d applied = jump / kDt;  // the previous cycle's push, read in v(t)
      worst = std::max(worst, (estimate - applied).norm() / applied.norm());
      pushed = std::max(pushed, applied.norm());
      sum_estimate += estimate;
      sum_applied += applied;
      ++compared;
    }
    jump = push_jump;
  });
  print("push recovery with the estimated force, 0.3 s pulse of 20 N s along y at 2.5 s", s);
  const double mean_error = (sum_estimate - sum_applied).norm() / sum_applied.norm();
  std::printf("[ loop     ] estimate before the push at most %.3g m/s^2; during the pulse the push adds up to %.3f m/s^2; "
              "over %d cycles the mean estimate is %.2f %% off the push's, the worst cycle %.2f %%\n",
              quiet, pushed, compared, 100.0 * mean_error, 100.0 * worst);
  // Measured: 1.3e-14 before the push (roundoff); 0.08 % on the mean, 1.25 % on the worst cycle (the push's
  // jump is read through J_com at the end of the period, the harness's at its start, and filtered).
  EXPECT_LT(quiet, 1e-9);
  ASSERT_GT(compared, 30);
  EXPECT_GT(pushed, 0.5);
  EXPECT_LT(pushed, 20.0 / 0.3 / 50.0);  // below F/m: HRP-2 weighs more than 50 kg
  EXPECT_LT(mean_error, 0.01);
  EXPECT_LT(worst, 0.03);
  EXPECT_LT(s.fall_time, 0.0);
}

TEST(WalkingClosedLoop, StepsOnDemandStandStillStepWhenPushedAndStandAgain) {
  // configs/hrp2_walking_on_demand.xml: standing, nothing makes it step (1.5 s). Pushed forward at 1.5 s by
  // 16 N s, more than the standing CoP box holds (m ω · 0.0686 m = 13.8 N s), it steps (measured: two
  // touchdowns) and stands again: no further step in the 3 s after them. Sideways by 20 N s the capture
  // point stays inside the standing box (m ω · 0.124 m = 25 N s): no step.
  const std::string file = std::string(STRIDE_SOURCE_DIR) + "/configs/hrp2_walking_on_demand.xml";
  const auto run = [&](const Push& push, double duration, const char* name) {
    sc::Controller c(file);
    c.setActive("hand", false);
    const LoopStats s = walk(c, duration, nullptr, push);
    print(name, s);
    EXPECT_LT(s.fall_time, 0.0) << name;
    EXPECT_EQ(s.alternation_errors, 0) << name;
    EXPECT_EQ(c.component<stride::plugins::SupportState>("schedule").swingSurface(), -1) << name << ": not standing";
    return s;
  };
  const LoopStats still = run(Push{}, 1.5, "on demand, not pushed");
  EXPECT_EQ(still.touchdowns, 0);
  EXPECT_LT(still.base_drift, 0.01);
  const LoopStats forward = run(Push{1.5, Eigen::Vector3d(16.0, 0.0, 0.0)}, 5.0, "on demand, pushed +16 N s along x at 1.5 s");
  EXPECT_GE(forward.touchdowns, 2);
  EXPECT_LE(forward.touchdowns, 3);  // walking on would have landed 5 steps by 5 s
  const LoopStats sideways = run(Push{1.5, Eigen::Vector3d(0.0, 20.0, 0.0)}, 3.0, "on demand, pushed +20 N s along y at 1.5 s");
  EXPECT_EQ(sideways.touchdowns, 0);
}

TEST(WalkingClosedLoop, LessBalancedWithoutCapturability) {
  sc::Controller with(config()), without(config());
  with.setActive("hand", false);
  without.setActive("hand", false);
  without.setActive("capturability", false);
  const LoopStats a = walk(with, 3.0), b = walk(without, 3.0);
  print("with capturability", a);
  print("without capturability", b);
  // Without eq. 14 nothing keeps the capture point over the last support: it runs away and the robot falls
  // (measured: capture point 0.76 m from the support, CoM under 0.7 m at 1.24 s; with it: 0.17 m, no fall).
  EXPECT_LT(a.fall_time, 0.0);
  EXPECT_GE(b.fall_time, 0.0);
  EXPECT_GT(b.max_capture_offset, 3.0 * a.max_capture_offset);
}

}  // namespace
