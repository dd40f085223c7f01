/// \file
/// Primal active-set solver for hierarchical least squares with inequalities (lexicographic, LexLS-style).
///
/// Problem (levels k = 0 .. p-1, highest priority first, see hierarchy.hpp):
///
///   lex min_{x, v_0..v_{p-1}}  ( ‖v_0‖², ‖v_1‖², ..., ‖v_{p-1}‖² )
///   subject to                 lb_k ≤ A_k x − v_k ≤ ub_k          (k ≥ 1, general rows)
///                              lb_0 ≤ x_{j} − v_0 ≤ ub_0          (simple bounds, when present)
///
/// with the violation weighted in the objective: ‖v_k‖² stands for ‖W_k v_k‖², W_k = diag(weight) (the
/// bounds apply to the unweighted rows, as in hierarchy.hpp). Internally the rows are scaled, Ã = W A,
/// b̃ = W b, which is the same problem as W lb ≤ W A x − W v ≤ W ub.
///
/// i.e. each level is satisfied in the least-squares sense and its violation is minimised without changing
/// the optimum of any higher level. The solver keeps a working set (the row statuses of the Hierarchy):
/// active rows are treated as equalities a_iᵀ x − v_i = b_i (b_i = lb_i or ub_i), inactive rows have v_i = 0
/// and must satisfy lb_i ≤ a_iᵀ x ≤ ub_i. Active simple bounds fix their variable; those columns are
/// eliminated (no rows are formed for simple bounds).
///
/// Method: primal active set over the whole hierarchy at once (as LexLS). Each iteration solves the
/// equality problem of the working set level by level: variables of active simple bounds are fixed and
/// their columns eliminated; each general level's active rows are reduced by Gaussian elimination of the
/// higher levels' pivot variables, then factorised by a column-pivoted Householder QR (rank revealing);
/// the last level by a pivoted Cholesky factorisation of its normal equations, its rows that do not touch
/// higher pivots (identity-like rows) accumulated sparsely, the others reduced through the pivot map
/// x_P = p − Ŝ x_N of the levels above (one axpy per pivot entry of a row); when a few pivots used by many
/// of its rows ("hubs") are the only coupling between independent blocks of it, the last level is solved
/// block by block with the hubs' pivot-map equations as constraints (SolverSettings::last_level_blocks).
/// Variables on which no level pivots keep their
/// current value (so a rank-deficient working set moves x only where it determines it).
/// The step towards that solution is cut by the first blocking inactive row or bound, which is added to
/// the working set; at a full step the lexicographic multipliers are computed level by level and the
/// first level with a wrong-sign multiplier drops its largest one. Only the levels at and below a change
/// are refactorised; activating a bound on a variable that is not a pivot of the levels above keeps them,
/// and on a variable of the last level deletes it from the last level's Cholesky factor by Givens
/// rotations when the rank stays (SolveInfo::updates), instead of refactorising it.
/// Anti-cycling (docs/hqp-solver.md, "Anti-cycling"): at each full step the level objectives of the
/// working-set optimum are compared with the best so far; without a lexicographic improvement beyond their
/// roundoff, every row dropped since that came back is held — not dropped again — until the next
/// improvement. Each row is then dropped at most once between improvements, which strictly decrease the
/// objective: the loop terminates. A solve can thus end Solved with a held row whose first significant
/// multiplier has the wrong sign: SolveInfo::held_wrong_sign counts them (0 on every shipped scenario).
///
/// Sign convention of the multipliers (scaled rows ã = w a, b̃ = w b): in level ℓ's problem (levels above
/// frozen at their optimum) stationarity reads Σ_{k ≤ ℓ} Ã_kᵀ λ_k^{(ℓ)} = 0, with λ of level ℓ's own active
/// rows equal to their residual ã x − b̃ and λ of simple bounds on unit rows e_j. Optimality (lexicographic)
/// requires, for every active inequality row, that its first significant multiplier (problems ℓ = own
/// level, own level + 1, ...) is ≥ 0 on an Upper-active row and ≤ 0 on a Lower-active row; Equality rows
/// may have either sign. Significant: a wrong sign beyond max(multiplier_tolerance, 1e-10 · the largest
/// |λ| of that problem), a correct sign beyond max(multiplier_tolerance, 1e-8 · that largest |λ|)
/// (roundoff of a degenerate working set stays below both); the problem of a level satisfied to roundoff
/// has none (its multipliers are linear in its residuals). A row that would rather move inside its bounds thus shows a
/// wrong sign. Inactive rows have λ = 0; LB and UB of a row are never active together (one status).
#pragma once

#include <stride/hqp/hierarchy.hpp>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace stride::hqp {

/// Outcome of Solver::solve().
enum class SolveStatus {
  Solved,          ///< optimal working set found (every level optimal, multiplier signs correct)
  IterationLimit,  ///< settings.max_iterations reached; x is primal feasible for the current working set
  TimeLimit,       ///< settings.time_budget_s exceeded; x is primal feasible for the current working set
  InvalidInput,    ///< bad data; SolveInfo::message names the level and row; x and statuses untouched
};

/// Name of a status ("Solved", "IterationLimit", "TimeLimit", "InvalidInput").
const char* toString(SolveStatus status);

/// Parameters of the solver. Defaults suit problems scaled to O(1) rows (tolerances are absolute).
struct SolverSettings {
  /// Maximum number of active-set changes (activations + deactivations) per solve().
  int max_iterations = 200;
  /// Budget per solve() in seconds of `budget_clock`; 0 = no limit. Checked once per iteration.
  double time_budget_s = 0.0;
  /// The clock of time_budget_s: Wall (steady clock, what a real-time loop lives by) or ThreadCpu (the CPU
  /// time of the calling thread: the solver's own work, whatever else shares the cores — for measuring
  /// the budget's effect on a machine that is not quiet). SolveInfo::time_s is wall-clock either way.
  enum class BudgetClock { Wall, ThreadCpu };
  BudgetClock budget_clock = BudgetClock::Wall;
  /// Rank-revealing threshold of the levels' QR (LexLS's tol_linear_dependence). Each level is factorised
  /// with column pivoting on the variables still free after the higher levels; the pivot chosen next is
  /// the variable with the largest squared remaining column norm (its column in this level's rows,
  /// projected off the higher levels and off the pivots already chosen). Factorisation of the level stops
  /// (its rank is fixed) when that largest squared norm is ≤ rank_tolerance, absolutely, as in LexLS: with
  /// the default 1e-14 a row whose remaining norm is below 1e-7 is linearly dependent on the rows above and
  /// is satisfied in the least-squares sense only, whatever the scale of the other rows of its level (a
  /// threshold relative to the level's largest column truncated the walking controller's first level and
  /// made the active set cycle; at 1e-12, a remaining norm of 1e-6, it hid a descent of the same level
  /// after a push: docs/hqp-solver.md, "Rank decisions"). The roundoff of a remaining squared norm is
  /// ~(1e-16 ‖a_j‖)², far below it for any column of norm below 1e8.
  double rank_tolerance = 1e-14;
  /// Rank threshold of the last level's pivoted Cholesky of its normal equations, relative: it stops when
  /// the largest Schur-complement diagonal (the same squared norm as above) is
  /// ≤ normal_equations_rank_tolerance · max(1, the largest diagonal), whose roundoff is ~1e-16 of it.
  double normal_equations_rank_tolerance = 1e-12;
  /// Feasibility tolerance of the ratio test: an inactive row is blocking when it would exceed one of its
  /// bounds by more than this (absolute, in units of the weighted row).
  double feasibility_tolerance = 1e-12;
  /// Tolerance on the multiplier sign test: a multiplier of the wrong sign is only acted upon when its
  /// magnitude exceeds this (LexLS: tol_wrong_sign_lambda = 1e-8).
  double multiplier_tolerance = 1e-10;
  /// Per general level (index 0 = first general level, i.e. hierarchy level 1 when simple bounds are
  /// present) Tikhonov damping μ_k ≥ 0. Empty or 0 = none. Implemented for the LAST level only: it then
  /// minimises ‖W v‖² + μ² ‖x_N‖², where x_N are the variables it determines (those not used as pivots by
  /// the higher levels and not fixed by active bounds), i.e. damped least squares in the nullspace of the
  /// higher levels; every such direction then has a pivot, so the last level is never rank deficient.
  /// Nonzero entries for the other levels are accepted and currently ignored. With damping, the
  /// multipliers of the last level are its residuals (the damping term is not part of them), so its
  /// stationarity holds only up to μ² x_N.
  std::vector<double> regularization;
  /// Solve the last level by blocks when that pays (docs/hqp-solver.md, "The last level by blocks"): the
  /// pivots of the higher levels used by many of its rows ("hubs") are kept as variables tied by their
  /// pivot-map equations, its normal equations then split into independent blocks, each factorised by
  /// an unpivoted Cholesky; a 10⁴ margin over the rank threshold on every pivot is required, otherwise
  /// (and when the blocks do not save work) the dense pivoted Cholesky is used. Same solution; false
  /// forces the dense path.
  bool last_level_blocks = true;
  /// Warm starts follow the path from the previous solve's data (docs/hqp-solver.md, "Parametric warm
  /// start"): the multipliers of the previous solve's optimum move linearly along the first step, and a
  /// row of the guess whose multiplier turns wrong leaves where it does, before the rows the step would
  /// cross later block it. Applies when the previous solve() of this solver ended Solved on a hierarchy of
  /// the same shape (variables, levels, rows per level), whose rows the guess continues. Same optimum;
  /// false: the plain primal start.
  bool parametric_start = true;
};

/// Report of one solve().
struct SolveInfo {
  SolveStatus status = SolveStatus::Solved;
  int iterations = 0;      ///< active-set changes made (activations + deactivations)
  int factorizations = 0;  ///< factorisations of the working set (also when only the levels below a change
                           ///< are refactorised)
  int updates = 0;         ///< changes absorbed by updating the factorisation instead (a bound fixing a
                           ///< variable of the last level: Givens deletion from its Cholesky factor)
  int block_solves = 0;    ///< factorisations whose last level was solved by blocks
                           ///< (SolverSettings::last_level_blocks)
  int held_wrong_sign = 0; ///< Solved only: active rows the anti-cycling rule kept although their first
                           ///< significant multiplier has the wrong sign and whose problem the first-order
                           ///< test could not certify (0: the point is optimal; see docs/hqp-solver.md,
                           ///< "Degenerate optima")
  int descents = 0;        ///< steps along a first-order descent past held rows (counted in iterations)
  double time_s = 0.0;     ///< wall-clock time of solve()
  std::string message;     ///< set only for InvalidInput: names the level and the row (the other statuses
                           ///< leave it empty: Solver::lastMessage() tells why a limit was reached)
};

struct SolverWorkspace;

/// Active-set HQP solver. Usage: construct once, reserve(h) with the hierarchy at its capacity, then call
/// solve() every cycle; solve() does not allocate after reserve() (as long as the problem stays within the
/// reserved sizes: n ≤ capacity, rows ≤ capacity per level, same number of levels).
class Solver {
 public:
  explicit Solver(SolverSettings settings = {});
  ~Solver();
  Solver(Solver&&) noexcept;
  Solver& operator=(Solver&&) noexcept;
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  /// Sizes the workspaces for the capacity of `shape` (variables = max column capacity of its levels,
  /// rows = capacity of each level). Allocates; call before the control loop.
  void reserve(const Hierarchy& shape);

  /// Solves h. x (size h.n): the x guess in (used when warm) and the solution out.
  /// warm = true: start from the row statuses stored in h (and from x); false: cold start (statuses and
  /// x ignored). On return the statuses in h are the final active set (unless InvalidInput).
  /// Never throws; does not allocate once reserve() covered h.
  SolveInfo solve(Hierarchy& h, Eigen::Ref<Eigen::VectorXd> x, bool warm);

  /// After solve(): v_k of level k = 0 .. h.levelCount()-1 (k = 0 is the simple-bound level when present),
  /// one entry per row in use: v = W A x − clamp(W A x, lb, ub) (0 for rows within their bounds).
  Eigen::Ref<const Eigen::VectorXd> violation(int level) const;
  /// ‖v_k‖² of level k.
  double violationNormSq(int level) const;
  /// Lexicographic multipliers of level k's rows in level k's own problem (one entry per row in use; 0 on
  /// inactive rows; for a general level, the residuals w(a x − b) of its active rows). See the sign
  /// convention in the file comment. The simple bounds are always satisfiable, so multipliers(0) of the
  /// simple-bound level is 0: their multipliers in the problems below are in lexicographicMultipliers(0).
  Eigen::Ref<const Eigen::VectorXd> multipliers(int level) const;

  /// Lexicographic multipliers of level k's rows (rows in use × h.levelCount()): column ℓ ≥ k holds the
  /// multipliers of level k's rows in level ℓ's problem (columns ℓ < k are 0). Column k = multipliers(k).
  /// Stationarity of problem ℓ: Σ_{k ≤ ℓ} Ã_kᵀ λ_k^{(ℓ)} = 0 with Ã_k = W_k A_k (rows of simple bounds
  /// are unit rows e_jᵀ); inactive rows have λ = 0. Meaningful when the status is Solved.
  Eigen::Ref<const Eigen::MatrixXd> lexicographicMultipliers(int level) const;

  /// Why the last solve() did not end Solved, without allocation: the InvalidInput message (level and row),
  /// or at IterationLimit / TimeLimit the row the loop dropped most often and the rows held ("" when Solved).
  const char* lastMessage() const;

  /// The settings (may be changed between solves; regularization must have ≤ reserved general levels).
  SolverSettings& settings();
  const SolverSettings& settings() const;

 private:
  SolverSettings settings_;
  std::unique_ptr<SolverWorkspace> ws_;
};

}  // namespace stride::hqp
