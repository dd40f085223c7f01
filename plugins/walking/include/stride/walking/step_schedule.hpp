/// \file
/// Fixed-timing step sequence (alternating feet) and the sampling of the point-mass preview horizon.
///
/// Timeline (all durations in seconds, t = 0 at the start of the schedule):
///
///   [0, D₀)                        initial double support, support "footstep 0" = the frame midway
///                                  between the two feet (both on the ground)
///   [D₀, D₀ + T_s − T_d)           single support on footstep 1 (the foot opposite the first swing foot)
///   [L_j, L_j + T_d)               double support after the touchdown of footstep j ≥ 2, L_j = D₀ + (j−1)T_s − T_d
///   [L_j + T_d, L_{j+1})           single support on footstep j
///
/// T_s = step duration (0.8), T_d = double support (0.1). Footstep j ≥ 1 is the j-th support foot; the
/// support switches to footstep j at its touchdown L_j (a transitional double support belongs to the foot
/// that just landed, as in Herdt et al. 2010, where the single-support CoP bounds are imposed at both ends
/// of the double support).
///
/// Preview sampling (thesis ch. 4, "Duration and sampling of the preview horizon"): N samples t_1..t_N,
/// intervals T_k = t_k − t_{k−1}, t_0 = t (now). Phase boundaries lie on the grid D₀ + mT when T_s, T_d
/// and D₀ are multiples of T.
///  - SamplingPolicy::ShrinkFirstInterval (the default; thesis heuristic (a)): the sampling grid is
///    anchored to the step timing: t_1 = the first grid point after t, t_k = t_1 + (k−1)T. T_1 ∈ (0, T]
///    shrinks with time, every other interval is one grid interval with a single phase, so a double
///    support is exactly one interval and the CoP moves from the old to the new foot exactly during it.
///    At a grid crossing the samples shift by one (HorizonShift::dropped_samples = 1). K = 1 during a
///    double support, 2 during a single support (N = 16).
///  - SamplingPolicy::ShiftWholeHorizon (thesis heuristic (b)): t_k = t + kT, all T_k = T; the whole
///    horizon moves with the control period. A sample instant inside a transition gets a support frame
///    that slides linearly in time from the old sole to the new one (PreviewSample::blend), as the
///    authors' code does (test_01.dat): transitions are each transitional double support and the last
///    T_d of the initial double support (mid-frame → first support foot). The problem data then change
///    continuously with t: no sample switches support abruptly. K = 2 in walking at N = 16.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace stride::walking {

/// Which foot.
enum class Foot { Left, Right };

/// The other foot.
constexpr Foot opposite(Foot f) { return f == Foot::Left ? Foot::Right : Foot::Left; }

/// Phase of the gait at one instant.
enum class Phase {
  InitialDouble,  ///< standing start: both feet on the ground, support frame = midway between the feet
  Double,         ///< transitional double support right after a touchdown
  Single,         ///< single support, one foot swings
};

/// How the preview horizon follows time (see the file comment).
enum class SamplingPolicy { ShiftWholeHorizon, ShrinkFirstInterval };

/// Step timing parameters.
struct StepTiming {
  double step_duration = 0.8;            ///< T_s [s], single + double support of one step
  double double_support = 0.1;           ///< T_d [s]
  double initial_double_support = 0.2;   ///< D₀ [s], standing start before the first lift-off
  Foot first_swing = Foot::Left;         ///< the foot that lifts first (footstep 1 is the other one)
};

/// Step-timing adaptation (an extension of the paper, which keeps the timing fixed): during single
/// support, before the touchdown freeze, the remaining time of the current step may be shortened when
/// the walking model cannot recover with the nominal timing. The controller then advances the schedule's
/// clock by the chosen amount — the current touchdown comes earlier, every later phase keeps its nominal
/// duration (RecoveryProblem::recover, docs/balance.md "Step-timing adaptation"). Not in a double
/// support: there the CoP moves to the new support foot, and a lift-off brought forward cuts that short.
struct StepTimingAdaptation {
  bool enabled = false;        ///< false: the paper's fixed timing
  double min_remaining = 0.3;  ///< shortest time to touchdown the adaptation may leave [s] (> the freeze)
  /// Spacing of the candidate advances [s]. Under ShrinkFirstInterval a multiple of the sampling period,
  /// so that every candidate keeps the first interval of the nominal horizon: a horizon whose first
  /// interval is cut differently is a different discretisation, and its residual is not comparable.
  double resolution = 0.1;
};

/// Preview sampling parameters.
struct PreviewSampling {
  int samples = 16;                      ///< N
  double period = 0.1;                   ///< T [s], nominal sampling interval
  SamplingPolicy policy = SamplingPolicy::ShrinkFirstInterval;
};

/// The gait state at one instant.
struct GaitState {
  Phase phase = Phase::InitialDouble;
  int support_step = 0;           ///< absolute index of the support footstep (0 = initial mid-frame)
  Foot support_foot = Foot::Right;///< foot of support_step (for step 0: the first support foot)
  Foot swing_foot = Foot::Left;   ///< the swinging foot in Single; the next foot to lift otherwise
  double phase_elapsed = 0.0;     ///< time since the phase began [s]
  double phase_remaining = 0.0;   ///< time left in the phase [s]
  double step_remaining = 0.0;    ///< time left until the next touchdown (end of the coming or current single support) [s]
  double single_support_duration = 0.0;  ///< T_s − T_d [s]
};

/// One preview sample k = 1..N.
struct PreviewSample {
  double time = 0.0;        ///< t_k [s] (absolute)
  double interval = 0.0;    ///< T_k = t_k − t_{k−1} [s]
  Phase phase = Phase::Single;  ///< phase at t_k
  int support_step = 0;     ///< absolute footstep index supporting at t_k (the old one during a transition)
  int step_var = -1;        ///< -1 if support_step is the current support, else j−1 for variable Δp̂_j
  /// ShiftWholeHorizon only: w ∈ [0, 1) for a sample inside a transition (phase Double): its support
  /// frame slides from footstep support_step to support_step + 1, p = p_σ + w (p_{σ+1} − p_σ),
  /// w = time into the transition / T_d. 0 otherwise.
  double blend = 0.0;
};

/// Relation of this cycle's horizon to the previous one, for hot starting the solver.
struct HorizonShift {
  bool valid = false;        ///< false on the first cycle
  int dropped_steps = 0;     ///< support_step(now) − support_step(previous): footstep variable j now = j + dropped_steps before
  int dropped_samples = 0;   ///< sample k now ≈ sample k + dropped_samples before (0 or 1 per grid crossing)
  bool structure_changed = false;  ///< a kept sample changed its support or phase, or K changed beyond the shift
};

/// The N samples and the K footsteps of one preview horizon.
struct PreviewHorizon {
  GaitState now;                         ///< the gait state at t
  std::vector<PreviewSample> samples;    ///< N entries (capacity-sized once)
  int steps = 0;                         ///< K: future footsteps inside the horizon
  std::vector<int> step_index;           ///< absolute footstep index of variable j = 1..K (capacity 8)
  std::vector<Foot> step_foot;           ///< foot of variable j
  std::vector<bool> step_on_ground;      ///< variable j is a foot already on the ground (fixed lb = ub)
};

/// Fixed step sequence. Stateless apart from its parameters: every query is a pure function of time.
class StepSchedule {
 public:
  /// Throws std::invalid_argument naming the parameter when a duration is not positive, T_d ≥ T_s,
  /// N < 1 or the timing is not a multiple of T under ShrinkFirstInterval.
  StepSchedule(StepTiming timing = {}, PreviewSampling sampling = {});

  const StepTiming& timing() const { return timing_; }
  const PreviewSampling& sampling() const { return sampling_; }

  /// Foot of absolute footstep j ≥ 1 (footstep 0 is the mid-frame; returns the first support foot).
  Foot footOf(int step) const;
  /// Touchdown time of footstep j ≥ 2 (start of its double support); footstep 1: start of its single support.
  double supportStart(int step) const;
  /// Lift-off time of the swing foot during the support of footstep j ≥ 1 (start of its single support).
  double liftOff(int step) const;

  /// Gait state at time t ≥ 0 (phases are half-open [start, end)).
  GaitState state(double t) const;

  /// Fills `h` with the horizon at time t. `h` must have been sized by reserve() (no allocation).
  void horizon(double t, PreviewHorizon& h) const;
  /// Fills `h` with a horizon of standing (no lift-off ahead; steps on demand): every sample in the
  /// initial double support on footstep 0 (the mid frame), on the grid t_k = t + kT, K = 0; the gait
  /// state is InitialDouble with phase_elapsed = step_remaining = phase_remaining = 0 (nothing is
  /// scheduled). The feet named are those of the walk that would start (first_swing). No allocation.
  void standingHorizon(double t, PreviewHorizon& h) const;
  /// Sizes `h` (allocates): N samples and up to 8 footsteps.
  void reserve(PreviewHorizon& h) const;

  /// How `now` relates to `previous` (computed at the previous control instant).
  static HorizonShift shift(const PreviewHorizon& previous, const PreviewHorizon& now);

 private:
  StepTiming timing_;
  PreviewSampling sampling_;
};

}  // namespace stride::walking
