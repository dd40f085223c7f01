/// \file
/// J*, the largest impulse from which the walking preview itself still has a feasible recovery: a
/// yardstick for push recovery that depends only on the model (point mass, step timing, CoP and footstep
/// bounds, terminal capturability), not on the whole body (docs/balance.md, "The yardstick J*").
///
/// 1. Nominal walk (NominalWalk): the preview alone in closed loop from the schedule start, walking in
///    place — every control period the closed-loop hierarchy of preview_alone.hpp is solved and the point
///    mass integrated exactly with the solved c̈₀ and the first interval's CoP velocity. It gives the CoM
///    state, the gait, the supports and the touchdown freeze at any schedule time t (WalkState).
/// 2. Feasibility (RecoveryProblem): from a post-push state at t, the controller's preview rows — CoP
///    bounds (eq. 11), footstep bounds (eq. 12, the frozen next step inside the freeze window), the current
///    CoP box, terminal capturability (eq. 14) — as one level above the simple bounds; feasible iff that
///    level's residual ‖v‖ ≤ kFeasibilityTolerance.
/// 3. J*(t, d, P) by bisection on J ∈ [0, J_max] (recoverableImpulse).
/// 4. With step-timing adaptation (WalkingModel::adaptation), a state is recoverable when the nominal
///    timing or one of the shortened ones is feasible (RecoveryProblem::recover); J* is then the limit of
///    the extended model. The feasible J of each timing form an interval [0, J*_Δ] (convexity), so their
///    union is [0, max_Δ J*_Δ] and the bisection still applies.
/// 5. With steps on demand (WalkingModel::on_demand), the nominal state stands at rest (the standing
///    horizon of StepSchedule::standingHorizon); a state is recoverable when standing is, or when a walk
///    started now with either foot lifting step_lead later is (the controller lifts the foot on the
///    capture point's side; the model takes the better one).
///
/// A push of impulse J [N·s] along the unit world direction d on a mass m [kg]:
///  - P = 0 (impulse): Δċ = J d / m, the CoM position unchanged.
///  - P > 0 (pulse): the model knows the force F = J d / P acting on [t, t + P], c̈ = ω²(c − z) + F/m. The
///    model is linear, so c = y + w with ÿ = ω²(y − z) (the preview's own system, from the pre-push state)
///    and ẅ = ω² w + F/m, w(t) = ẇ(t) = 0 (the push alone, CoP 0). Only the terminal row sees w:
///    ċ_N + c̈_N/ω = (ẏ_N + ÿ_N/ω) + ω ξ_w(t_N), ξ_w = w + ẇ/ω, ξ̇_w = ω ξ_w + F/(mω), so
///      ξ_w(t + P) = F/(mω²) (e^{ωP} − 1),   ξ_w(t_N) = ξ_w(t + P) e^{ω(t_N − t − P)},
///    and eq. 14 becomes ẏ_N + ÿ_N/ω = −ω ξ_w(t_N) (CoP bounds unchanged: the force is external). This is
///    the model's most optimistic reading of a pulse (the force is known when it starts). As P → 0 it
///    tends to the impulse: ξ_w(t_N) → J/(mω) e^{ω(t_N − t)}.
#pragma once

#include "stride/walking/preview.hpp"
#include "stride/walking/preview_alone.hpp"
#include "stride/walking/step_schedule.hpp"

#include <stride/hqp/hierarchy.hpp>
#include <stride/hqp/solver.hpp>

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace stride::walking {

/// Everything the walking model of one controller needs (read from its hierarchy file by stride-jstar).
struct WalkingModel {
  StepTiming timing;
  PreviewSampling sampling;
  PreviewParameters preview;
  double com_height = 0.81;         ///< c_z [m]
  double mass = 58.0;               ///< total mass m [kg]
  double touchdown_freeze = 0.05;   ///< the next footstep is frozen this long before touchdown [s]
  double control_period = 0.005;    ///< period of the nominal closed loop [s] (the shipped scenarios')
  Eigen::Vector2d com = Eigen::Vector2d::Zero();   ///< initial CoM, world [m] (at rest)
  Eigen::Vector2d left_sole = Eigen::Vector2d(0.0, 0.095);    ///< initial left sole origin, world [m]
  Eigen::Vector2d right_sole = Eigen::Vector2d(0.0, -0.095);  ///< initial right sole origin, world [m]
  double yaw = 0.0;                 ///< yaw of the soles [rad] (every footstep keeps it, paper's fixed heading)
  PreviewObjectives objectives;     ///< objectives of the nominal loop (do not enter the feasibility test)
  StepTimingAdaptation adaptation;  ///< off: the paper's fixed timing (the nominal walk never adapts)
  bool on_demand = false;           ///< steps on demand: the robot stands until it must step
  double step_lead = 0.1;           ///< on demand: from the demand to the lift-off [s]
};

/// The model at one schedule time: what the controller's preview would see there.
struct WalkState {
  double time = 0.0;                ///< schedule time t [s]
  GaitState gait;
  Eigen::Vector2d com_position = Eigen::Vector2d::Zero();      ///< c [m], world
  Eigen::Vector2d com_velocity = Eigen::Vector2d::Zero();      ///< ċ [m/s]
  Eigen::Vector2d com_acceleration = Eigen::Vector2d::Zero();  ///< c̈ [m/s²]
  Eigen::Vector2d support = Eigen::Vector2d::Zero();           ///< p₀, world (mid frame in the standing start)
  Eigen::Vector2d previous_support = Eigen::Vector2d::Zero();  ///< the support before p₀, world
  double yaw = 0.0;                 ///< yaw of p₀ and of the support before it [rad] (fixed heading)
  bool standing = false;            ///< steps on demand: standing (no step scheduled; p₀ the mid frame)
  Eigen::Vector2d first_step_on_ground = Eigen::Vector2d(0.0, -0.095);  ///< standing start: footstep 1 in p₀'s frame
  bool frozen = false;              ///< inside the touchdown freeze: Δp̂₁ fixed
  Eigen::Vector2d frozen_next_step = Eigen::Vector2d::Zero();  ///< the frozen Δp̂₁ (p₀'s frame) [m]
  Eigen::Vector2d planned_next_step = Eigen::Vector2d::Zero(); ///< Δp̂₁ of the nominal plan (p₀'s frame) [m]
};

/// The preview alone, walking in place from the schedule start. Cycles are computed on demand and kept.
class NominalWalk {
 public:
  /// Throws std::invalid_argument for a bad model (via StepSchedule / PointMassPreview).
  explicit NominalWalk(const WalkingModel& model);
  ~NominalWalk();
  NominalWalk(const NominalWalk&) = delete;
  NominalWalk& operator=(const NominalWalk&) = delete;

  /// The state at schedule time t ≥ 0: the last control cycle at or before t, integrated exactly to t
  /// with that cycle's CoP velocity; gait, supports and freeze as the controller's preview sees them at t.
  /// Throws std::runtime_error if a cycle of the loop is not solved.
  WalkState at(double t);
  const WalkingModel& model() const { return model_; }

 private:
  struct Loop;  // the closed loop's preview, hierarchy, solver and footstep record
  void step();  // one more control cycle
  WalkState standingState(double t) const;  // steps on demand: the nominal state stands at rest
  WalkingModel model_;
  StepSchedule schedule_;
  std::unique_ptr<Loop> loop_;
  std::vector<WalkState> cycles_;              // cycle i: the state at t_i = i · control_period and its solution
  std::vector<Eigen::Vector2d> cop_velocity_;  // ż held over [t_i, t_i+1)
};

/// Residual ‖v‖ of the recovery level below which the preview is feasible [m for the CoP rows, m/s for
/// eq. 14]. Roundoff of the solve is ~1e-13 (rows O(e^{ωT_N}) ≈ 10²); 1e-8 m/s of terminal capture
/// velocity moves the initial capture point by 1e-8/(ω e^{ωT_N}) ≈ 1e-11 m, i.e. J by ~1e-9 N·s.
inline constexpr double kFeasibilityTolerance = 1e-8;

/// Outcome of one feasibility test.
struct Feasibility {
  bool feasible = false;
  double residual = 0.0;   ///< ‖v‖ of the recovery level
  int iterations = 0;      ///< active-set changes of the solve
};

/// Outcome of RecoveryProblem::recover.
struct Recovery {
  bool feasible = false;
  double advance = 0.0;      ///< how much earlier than nominal the current touchdown comes [s] (0: nominal)
  Feasibility best;          ///< the feasibility test of the chosen timing (the least residual if none is feasible)
  int checks = 0;            ///< feasibility tests run (1 at fixed timing or when the nominal one is feasible)
};

/// The state s with the schedule's clock advanced by `advance` seconds: the same CoM state and supports
/// at schedule time s.time + advance (gait from `schedule`). The caller keeps the support step unchanged.
WalkState advancedState(const StepSchedule& schedule, const WalkState& s, double advance);

/// The preview's feasibility from post-push states at one instant.
class RecoveryProblem {
 public:
  explicit RecoveryProblem(const WalkingModel& model);
  ~RecoveryProblem();
  RecoveryProblem(const RecoveryProblem&) = delete;
  RecoveryProblem& operator=(const RecoveryProblem&) = delete;

  /// Feasibility of the preview at state s after a push of impulse J·d [N·s] (world, horizontal) spread
  /// over `pulse` seconds (0 = an impulse), as defined in the file comment. Throws std::invalid_argument
  /// when the pulse is negative or outlasts the horizon, std::runtime_error when the solver does not end
  /// Solved.
  /// warm: start the solve from the active set and point the last one ended with (a controller testing
  /// one state per cycle); the verdict is the same, the solve shorter.
  Feasibility check(const WalkState& s, const Eigen::Vector2d& impulse, double pulse, bool warm = false);
  /// Feasibility with the model's extensions. A standing state (steps on demand): standing, else a walk
  /// started now with either foot. A walking state, with step-timing adaptation: the nominal timing first; if it is infeasible
  /// and s is in single support outside the freeze, the touchdown advanced by k·resolution (k = 1, 2, …,
  /// time to touchdown ≥ min_remaining): the smallest feasible advance is kept, else the one of least
  /// residual if it is below the nominal one (else none). At fixed timing, check() alone. Throws as check().
  /// warm: the nominal test warm (check()); the advanced candidates are other horizons and start cold.
  Recovery recover(const WalkState& s, const Eigen::Vector2d& impulse, double pulse, bool warm = false);
  /// Sets c_z [m] (a controller that measures it at its first cycle).
  void setComHeight(double com_height);
  /// Sets the foot that lifts first (a walk started on demand with either foot). No allocation.
  void setFirstSwing(Foot first_swing);
  const StepSchedule& schedule() const { return schedule_; }
  /// t_N − t of the horizon at state s [s] (the longest pulse the model can see).
  double horizonLength(const WalkState& s);
  const WalkingModel& model() const { return model_; }

 private:
  void updatePreview(const WalkState& s, const Eigen::Vector2d& com_velocity);
  /// Steps on demand: the state of a walk started from `standing` now, `swing` lifting step_lead later.
  WalkState walkStart(const WalkState& standing, Foot swing) const;
  WalkingModel model_;
  StepSchedule schedule_;
  PreviewHorizon horizon_;
  PointMassPreview preview_;
  PreviewInput input_;
  hqp::Hierarchy h_;
  hqp::Solver solver_;
  Eigen::VectorXd x_;
};

/// Result of the bisection.
struct RecoverableImpulse {
  double jstar = 0.0;          ///< largest J found feasible [N·s] (J* ∈ [jstar, jstar + resolution))
  bool nominal_feasible = true;///< J = 0 is feasible (otherwise jstar = 0)
  bool capped = false;         ///< J = max is still feasible (jstar = max)
  int solves = 0;
  double max_residual_feasible = 0.0;  ///< largest ‖v‖ among the feasible solves
};

/// J*(s, d, P): bisection on J ∈ [0, max] to `resolution` [N·s]; direction d is normalised (world, xy).
/// Feasibility is RecoveryProblem::recover, so the model's step-timing adaptation counts.
RecoverableImpulse recoverableImpulse(RecoveryProblem& problem, const WalkState& s, const Eigen::Vector2d& direction,
                                      double pulse, double resolution = 0.01, double max = 100.0);

/// ξ_w(t_N) of the file comment: the capture point that a push J·d over `pulse` seconds alone (CoP 0)
/// reaches at `horizon` seconds after its start [m]; mass m [kg], ω [1/s].
Eigen::Vector2d pushCapturePoint(const Eigen::Vector2d& impulse, double pulse, double horizon, double mass,
                                 double omega);

}  // namespace stride::walking
