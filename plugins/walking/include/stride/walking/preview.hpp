/// \file
/// The walking preview as linear maps of the preview variables (paper sec. III and V-E, reference note §3-4).
///
/// Preview variables v ∈ R^{n}, n = 2 + 2N + 2K, in this order (as in the LexLS snapshot test_01.dat,
/// variables 51-88 there):
///   v[0..1]                 c̈₀^{xy}: current CoM acceleration (shared with the whole body, eq. 15)
///   v[2+2(k−1) .. +1]       ẑ_k, k = 1..N: CoP at sample k in the frame of the footstep supporting at t_k,
///                           ẑ_k = R_{σ_k}ᵀ (z_k − p_{σ_k}); inside a transition under
///                           SamplingPolicy::ShiftWholeHorizon the frame origin slides,
///                           p = p_σ + w (p_{σ+1} − p_σ), w = PreviewSample::blend
///   v[2+2N+2(j−1) .. +1]    Δp̂_j, j = 1..K: position of the j-th future footstep relative to the previous
///                           one (j−1; j = 0 is the current support), in the previous one's frame:
///                           p_j = p_{j−1} + R_{j−1} Δp̂_j
/// Every map is affine, value = A v + b, with A stored in capacity-sized storage (cols() columns in use).
#pragma once

#include "stride/walking/step_schedule.hpp"

#include <Eigen/Core>

#include <limits>
#include <vector>

namespace stride::walking {

/// Rows of an affine function of the preview variables: value = A.topLeftCorner(rows, cols) v + b.head(rows).
struct AffineRows {
  Eigen::MatrixXd A;   ///< capacity rows × capacity columns
  Eigen::VectorXd b;   ///< capacity rows
  int rows = 0;        ///< rows in use
  int cols = 0;        ///< columns in use (= n)

  void reserve(int capacity_rows, int capacity_cols) {
    A.setZero(capacity_rows, capacity_cols);
    b.setZero(capacity_rows);
  }
  /// The matrix in use (rows × cols), no copy.
  auto matrix() const { return A.topLeftCorner(rows, cols); }
  auto matrix() { return A.topLeftCorner(rows, cols); }
  /// The constant in use (rows), no copy.
  auto offset() const { return b.head(rows); }
  auto offset() { return b.head(rows); }
  /// A v + b (allocates; for tests and diagnostics).
  Eigen::VectorXd evaluate(const Eigen::Ref<const Eigen::VectorXd>& v) const {
    return matrix() * v.head(cols) + offset();
  }
};

/// CoP bounds (eq. 11), in the support-foot frame [m]. Defaults: HRP-2 (test_01.dat).
struct CopBounds {
  double single_half_length = 0.0686;  ///< single support: |ẑˣ| ≤ this
  double single_half_width = 0.029;    ///< single support: |ẑʸ| ≤ this
  double double_half_length = 0.0686;  ///< initial double support (mid-frame): |ẑˣ| ≤ this
  double double_half_width = 0.124;    ///< initial double support: |ẑʸ| ≤ this (= 0.095 + 0.029)
};

/// Footstep bounds (eq. 12) on Δp̂_j in the previous foot's frame [m]. Mirrored for the right foot.
struct FootstepBounds {
  double x_min = -0.2;
  double x_max = 0.2;
  double lateral_min = 0.19;   ///< left foot: Δp̂ʸ ∈ [lateral_min, lateral_max]; right: [−max, −min]
  double lateral_max = 0.30;
};

/// Fixed parameters of the preview.
struct PreviewParameters {
  double gravity = 9.81;                  ///< |g| [m/s²]
  CopBounds cop;
  FootstepBounds footsteps;
  Eigen::Vector2d sole_center = Eigen::Vector2d::Zero();  ///< CoP-centering target in a LEFT foot frame [m]; y mirrored for the right foot
  int max_steps = 4;                      ///< capacity for K
};

/// Measured state and the frames that are known this cycle.
struct PreviewInput {
  Eigen::Vector2d com_position = Eigen::Vector2d::Zero();   ///< c₀^{xy} [m], world
  Eigen::Vector2d com_velocity = Eigen::Vector2d::Zero();   ///< ċ₀^{xy} [m/s], world
  double com_height = 0.81;                                  ///< c_z [m] (constant over the preview)
  Eigen::Vector2d support_position = Eigen::Vector2d::Zero();  ///< p₀: current support frame (mid-frame in InitialDouble)
  double support_yaw = 0.0;                                  ///< yaw of p₀'s frame [rad]
  /// Yaw of future footsteps j = 1..K [rad]; empty = all equal to support_yaw (the paper's fixed heading).
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1> step_yaw;
  /// Δp̂ of a footstep already on the ground (footstep 1 during InitialDouble): its position in p₀'s frame.
  Eigen::Vector2d first_step_on_ground = Eigen::Vector2d(0.0, -0.095);
  /// Previous support frame (world), used for the current-CoP box during a transitional double support.
  Eigen::Vector2d previous_support_position = Eigen::Vector2d::Zero();
  double previous_support_yaw = 0.0;
  /// Touchdown policy: when set, Δp̂₁ is fixed to `frozen_next_step` (lb = ub), see swing_foot.hpp.
  bool freeze_next_step = false;
  Eigen::Vector2d frozen_next_step = Eigen::Vector2d::Zero();
  /// An external horizontal force on the CoM, per unit mass, a = f/m [m/s²] (world; e.g. a push still
  /// acting, external_force.hpp), predicted over the horizon as a(t) = a₀ e^{−t/τ}, τ = external_decay [s]
  /// (∞: held). The variable c̈₀ stays the acceleration the contacts give; the model moves with
  /// c̈ = ω²(c − z) + a, i.e. as if its CoP were z − a/ω² (the CoP rows keep the real z). Zero: the paper.
  Eigen::Vector2d external_acceleration = Eigen::Vector2d::Zero();
  double external_decay = std::numeric_limits<double>::infinity();
};

/// The preview of one cycle: builds every map from (horizon, input). Storage is sized in the constructor;
/// update() does not allocate.
class PointMassPreview {
 public:
  /// `samples` = N. Throws std::invalid_argument for N < 1 or max_steps < 1.
  PointMassPreview(int samples, PreviewParameters parameters = {});

  /// Rebuilds all maps. Throws std::invalid_argument when the horizon has another N or more than
  /// max_steps footsteps, or c_z ≤ 0.
  void update(const PreviewHorizon& horizon, const PreviewInput& input);

  // ---- layout -------------------------------------------------------------------------------
  int samples() const { return N_; }                 ///< N
  int steps() const { return K_; }                   ///< K
  int variables() const { return 2 + 2 * N_ + 2 * K_; }  ///< n
  static constexpr int accelerationColumn() { return 0; }  ///< first column of c̈₀ (x, then y)
  static constexpr int copColumn(int k) { return 2 + 2 * (k - 1); }  ///< first column of ẑ_k, k = 1..N
  int stepColumn(int j) const { return 2 + 2 * N_ + 2 * (j - 1); }  ///< first column of Δp̂_j, j = 1..K
  double omega() const { return omega_; }            ///< √(g/c_z)
  double stepYaw(int j) const { return yaw_(j); }    ///< yaw of footstep j = 0..K [rad]

  // ---- maps (value = A v + b) ---------------------------------------------------------------
  /// World CoP z_k (2N rows, (x, y) per sample): z_k = p_{σ_k} + w_k (p_{σ_k+1} − p_{σ_k}) + R_{σ_k} ẑ_k.
  const AffineRows& copWorld() const { return cop_world_; }
  /// World position of footstep j = 0..K (2 rows): j = 0 is the current support (constant).
  AffineRows footstepWorld(int j) const;  // allocates (copies); use the two below in a control cycle
  /// A of footstepWorld(j) (2 × n), no copy.
  auto footstepMatrix(int j) const { return step_A_.block<2, Eigen::Dynamic>(2 * j, 0, 2, variables()); }
  /// b of footstepWorld(j) (2), no copy.
  auto footstepOffset(int j) const { return step_b_.segment<2>(2 * j); }
  /// CoM state at samples 1..N (6N rows): row 6(k−1) + 3a + d, a ∈ {x, y}, d ∈ {c, ċ, c̈}; c̈ includes the
  /// external acceleration of the input.
  const AffineRows& comStates() const { return com_states_; }
  /// Terminal capturability (eq. 14), 2 rows: ċ_N + c̈_N/ω (= 0).
  const AffineRows& capturability() const { return capturability_; }
  /// CoP centering (eq. 21 in foot frames), 2N rows: ẑ_k − o_k, o_k = sole centre of the support foot.
  const AffineRows& copCentering() const { return cop_centering_; }
  /// CoP velocity (eq. 22), 2N rows: (z_k − z_{k−1})/T_k in the world frame, z₀ = c₀ − c̈₀/ω².
  const AffineRows& copVelocity() const { return cop_velocity_; }
  /// Current CoP in the current support frame (2 rows): ẑ₀ = R₀ᵀ(c₀ − c̈₀/ω² − p₀), affine in c̈₀.
  /// A whole-body controller bounds the real CoP through its contact wrenches (eq. 7) and does not need
  /// these rows; a preview used alone must bound ẑ₀ by currentCopLower/Upper, otherwise c̈₀ (and the CoP
  /// during the first interval) is unbounded.
  const AffineRows& currentCop() const { return current_cop_; }
  /// Box for currentCop(): single support → foot rectangle; initial double support → the double-support
  /// box; transitional double support → the bounding box, in the current frame, of both foot rectangles.
  const Eigen::Vector2d& currentCopLower() const { return current_lb_; }
  const Eigen::Vector2d& currentCopUpper() const { return current_ub_; }
  /// Simple bounds lb ≤ v ≤ ub (n entries); c̈₀ is unbounded (±inf). Equal entries are fixed variables.
  auto lowerBounds() const { return lb_.head(variables()); }
  auto upperBounds() const { return ub_.head(variables()); }
  /// Which phase bounds sample k (1..N) uses.
  Phase samplePhase(int k) const { return phase_[k - 1]; }

 private:
  void externalShift(const PreviewInput& in, double w2);  // external_shift_ from a nonzero input force

  int N_;
  int K_ = 0;
  PreviewParameters p_;
  double omega_ = 0.0;
  Eigen::VectorXd T_;
  Eigen::MatrixXd external_shift_;  // N×2: a(t_k)/ω² per sample and axis, the model's CoP offset
  Eigen::MatrixXd S_, U_;          // 3N×3, 3N×N
  Eigen::MatrixXd step_A_;         // 2(Kmax+1) × nmax: footstep world positions
  Eigen::VectorXd step_b_;
  Eigen::VectorXd yaw_;            // Kmax+1
  AffineRows current_cop_;
  Eigen::Vector2d current_lb_ = Eigen::Vector2d::Zero(), current_ub_ = Eigen::Vector2d::Zero();
  AffineRows cop_world_, com_states_, capturability_, cop_centering_, cop_velocity_;
  Eigen::MatrixXd tmp_;            // 3N × nmax
  Eigen::VectorXd tmp_b_;          // 3N
  Eigen::VectorXd lb_, ub_;
  std::vector<Phase> phase_;
};

/// Hot-start guess for this cycle's variables from the previous cycle's solution, by world geometry:
/// footsteps are matched by absolute index (their world positions re-expressed in the new chain of
/// frames), CoP samples by time (the previous world CoP trajectory, piecewise linear from z₀ through
/// z_1..z_N, evaluated at the new sample instants and held after its end, then expressed in the new
/// support frames), c̈₀ copied. New footsteps repeat the displacement of the footstep two before (same
/// foot) or take the middle of their bounds. The guess is clipped into the new simple bounds.
/// Handles every HorizonShift (grid crossings, touchdowns, K changes). `guess` has now.variables()
/// entries; `previous_solution` previous.variables(). No allocation.
void previewGuess(const PointMassPreview& previous, const PreviewHorizon& previous_horizon,
                  const Eigen::Ref<const Eigen::VectorXd>& previous_solution, double previous_time,
                  const PointMassPreview& now, const PreviewHorizon& now_horizon,
                  Eigen::Ref<Eigen::VectorXd> guess);

}  // namespace stride::walking
