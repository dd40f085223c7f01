// Component `point_mass_preview`: the condensed point-mass preview of the paper (eq. 10-14) as variable
// blocks of the controller, updated from the robot's CoM state and the step schedule each cycle.
#pragma once

#include "schedule_component.hpp"

#include <stride/core/plugin.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/walking/external_force.hpp>
#include <stride/walking/preview.hpp>
#include <stride/walking/recoverable_impulse.hpp>
#include <stride/walking/step_heading.hpp>
#include <stride/walking/swing_foot.hpp>

#include <array>
#include <memory>

namespace stride::walking::plugin {

/// Variable blocks (preview layout v = [c̈₀ (2); ẑ (2N); Δp̂ (2K)] of PointMassPreview, split in three):
///   com_acc (2)       c̈₀^{xy}, world [m/s²] — shared with the whole body's CoM coupling (eq. 15)
///   cop (2N)          ẑ_k in the frame of the footstep supporting at sample k [m]
///   footsteps (2K)    Δp̂_j relative to the previous footstep, in its frame [m]; K changes with the phase
/// Footstep positions: the current support is where the support sole frame was measured at its touchdown
/// (the standing start: the middle of both soles); the yaw is the sole frame's yaw.
/// Step-timing adaptation (step_timing = adaptive): in single support, before the rows are built, the
/// walking model's feasibility from the measured CoM state is tested (RecoveryProblem::recover); when the
/// nominal timing has no recovery and a shorter one does, the schedule's clock is advanced so the current
/// touchdown comes that much earlier (never below min_step_remaining before it).
/// Steps on demand (the schedule's gait = on_demand): standing, a step is demanded when the measured
/// capture point leaves the standing CoP box (cop_double_half_*, mid frame) — the point-mass model can
/// then no longer recover without a step (docs/balance.md, closed form) — and the foot on the capture
/// point's side swings; walking, in the double support after any touchdown, the robot stands
/// again when the feet are side by side (stagger ≤ stand_stagger) and the capture point is stand_margin
/// inside that box.
/// External force (external_force = estimated): each cycle the generalized acceleration the last command
/// did not produce, (v − v⁻)/Δt − q̈⁻, is read at the CoM (J_com^{xy}) and filtered (ExternalForceObserver);
/// the estimate is fed to the preview, decaying over the horizon with external_force_decay
/// (PreviewInput::external_acceleration), and with external_force_timing to the step-timing test; signal
/// `external_acceleration`.
class PreviewComponent final : public core::Component {
 public:
  struct Parameters {
    core::ComponentKey<core::RobotModel> robot;
    core::ComponentKey<ScheduleComponent> schedule;
    core::ParamKey<double> com_height, gravity;
    core::ParamKey<double> cop_half_length, cop_half_width, cop_double_half_length, cop_double_half_width;
    core::ParamKey<double> step_x_min, step_x_max, step_lateral_min, step_lateral_max;
    core::ParamKey<Eigen::VectorXd> sole_center;
    core::ParamKey<int> max_steps;
    core::ParamKey<double> step_height, ground_height, touchdown_freeze;
    core::ParamKey<std::string> heading_frame, step_timing;
    core::ParamKey<double> min_step_remaining, timing_resolution, stand_margin, stand_stagger, max_step_turn;
    core::ParamKey<std::string> external_force;
    core::ParamKey<double> external_force_filter, external_force_threshold, external_force_decay;
    core::ParamKey<bool> external_force_timing;
  };
  static Parameters declare(core::ParameterSchema& s);
  PreviewComponent(core::SetupContext& ctx, const Parameters& p);

  void update(const core::CycleInput& in) override;
  void shiftGuess(const core::VariableRef& block, const Eigen::Ref<const Eigen::VectorXd>& previous,
                  Eigen::Ref<Eigen::VectorXd> guess) const override;
  void afterSolve(const core::CycleInput& in, const core::Solution& solution) override;

  const PointMassPreview& preview() const { return preview_[cur_]; }
  const PreviewHorizon& horizon() const { return horizon_[cur_]; }
  const GaitState& gait() const { return horizon_[cur_].now; }
  const ScheduleComponent& schedule() const { return schedule_; }
  core::RobotModel& robot() const { return robot_; }
  const core::VariableRef& comAcc() const { return com_acc_; }
  const core::VariableRef& cop() const { return cop_; }
  const core::VariableRef& footsteps() const { return footsteps_; }
  /// How this cycle's horizon relates to the previous cycle's (samples and footsteps dropped).
  const HorizonShift& shift() const { return shift_; }
  /// Swing-foot rows of this cycle (eq. 16 acceleration, eq. 20 jerk); inactive outside single support.
  const SwingFootRows& swing() const { return swing_; }
  /// Sole frame of surface i (0 left, 1 right).
  FrameIndex soleFrame(int i) const { return sole_frame_[static_cast<std::size_t>(i)]; }
  /// World position and yaw of the current support footstep (j = 0).
  const Eigen::Vector2d& supportPosition() const { return support_position_; }
  double supportYaw() const { return support_yaw_; }
  /// World position of foot f's sole frame, measured this cycle (xy) [m].
  Eigen::Vector2d solePosition(Foot f) const;
  /// The measured CoM state this cycle (world).
  const Eigen::Vector3d& comPosition() const { return com_; }
  const Eigen::Vector3d& comVelocity() const { return com_velocity_; }

 private:
  PreviewComponent(core::SetupContext& ctx, const Parameters& p, const PreviewParameters& pp);
  static PreviewParameters previewParameters(core::SetupContext& ctx, const Parameters& p);
  void checkStanding(core::SetupContext& ctx, const Parameters& p) const;
  void useHeadingFrame(core::SetupContext& ctx, const Parameters& p);
  void makeRecovery(core::SetupContext& ctx, const Parameters& p, const PreviewParameters& pp);
  void declareBlocksAndSignals(core::SetupContext& ctx, const Parameters& p);
  void trackSupport(const GaitState& g);
  void adaptTiming();
  void changeGait(double time);  // steps on demand: demand a step, or stand
  void makeObserver(core::SetupContext& ctx, const Parameters& p);
  void observeExternalForce(const core::CycleInput& in);
  double soleYaw(Foot f) const;

  core::RobotModel& robot_;
  ScheduleComponent& schedule_;
  std::array<FrameIndex, 2> sole_frame_{};
  std::array<PointMassPreview, 2> preview_;
  std::array<PreviewHorizon, 2> horizon_;
  int cur_ = 0;
  bool has_previous_ = false;
  HorizonShift shift_;
  double last_time_ = 0.0;
  PreviewInput input_;
  double com_height_ = 0.0;
  TouchdownFreeze freeze_;
  SwingFootRows swing_;
  FrozenCubic frozen_cubic_;
  core::Param<double> step_height_, ground_height_;
  double min_remaining_;
  double gravity_ = 9.81;
  CopBounds standing_box_;                  // cop_double_half_*: the standing CoP box (mid frame)
  double stand_margin_ = 0.02, stand_stagger_ = 0.05;
  std::unique_ptr<RecoveryProblem> recovery_;  // step-timing adaptation; null at fixed timing
  double cycle_advance_ = 0.0;                  // advance of this cycle's touchdown [s]
  int heading_frame_ = -1;      // extension (step_heading.hpp): frame whose yaw the footsteps turn to; −1 = off
  double max_step_turn_ = 0.3;  // rad per footstep
  core::VariableHandle com_acc_, cop_, footsteps_;
  core::SignalHandle planned_cop_, next_footstep_, capture_point_, support_signal_;
  core::SignalHandle planned_footsteps_;  // (x, y, surface) of footsteps 1..K, world
  std::unique_ptr<ExternalForceObserver> observer_;  // external_force = estimated; null when off
  core::Param<double> external_filter_, external_threshold_, external_decay_;
  core::Param<bool> external_timing_;
  Eigen::VectorXd last_v_, last_qdd_, unexplained_;  // nv: the state and q̈ of the last cycle, the difference
  double mass_ = 0.0;  // the robot's, for the estimated force's impulse
  core::SignalHandle external_signal_;
  core::SignalHandle touchdown_advance_;  // (advance this cycle, sum of the advances) [s]
  // Footstep tracking.
  int support_step_ = -1;
  Eigen::Vector2d support_position_ = Eigen::Vector2d::Zero();
  double support_yaw_ = 0.0;
  Eigen::Vector3d com_ = Eigen::Vector3d::Zero(), com_velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d swing_velocity_ = Eigen::Vector3d::Zero();
  // Last command in preview layout, and the hot-start guess built from it (once per cycle).
  Eigen::VectorXd last_solution_;
  Eigen::Vector2d last_next_step_ = Eigen::Vector2d::Zero();
  mutable Eigen::VectorXd guess_;
  mutable long guess_cycle_ = -1;
  long cycle_ = 0;
};

/// The `preview` parameter of a term on the walking preview (default: the component named "preview").
inline core::ComponentKey<PreviewComponent> declarePreview(core::ParameterSchema& s) {
  return s.component<PreviewComponent>("preview").value("preview").doc("the point_mass_preview component");
}

/// Writes rows [first, first + count) of the preview map `r` (value = A v + b) into rows
/// [dst, dst + count) of a term, times `scale`, block by block (com_acc, cop, footsteps). No allocation.
void writePreviewRows(const PreviewComponent& p, const AffineRows& r, int first, int count, core::Rows& rows,
                      int dst = 0, double scale = 1.0);

}  // namespace stride::walking::plugin
