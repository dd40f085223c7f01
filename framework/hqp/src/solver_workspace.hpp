// Internal workspace of stride::hqp::Solver (not installed).
//
// The working set is factorised level by level into one column-major matrix M ("staircase"):
//   rows   : the active rows of general level k gathered into a row block [row0_k, row0_k + m_k)
//   columns: positions 0 .. nf-1 of the free (not bound-fixed) variables, var = perm[pos]
// Level k's block is first reduced by the pivot equations of the levels above (Gaussian elimination, the
// multipliers G_{k,i} are stored in place on the pivot positions of level i), then factorised by a
// column-pivoted Householder QR on positions [col0_k, nf): Q_k^T M_k Π = [R_k T_k; 0 0], rank r_k.
// The last level is not stored in M: its touched rows are reduced through the pivot map x_P = p − Ŝ x_N
// into Bt, and it is factorised through its normal equations (N, below).
// The pivot positions of level k are [col0_k, col0_k + r_k).
#pragma once

#include <stride/hqp/solver.hpp>

#include <Eigen/Core>

#include <vector>

namespace stride::hqp {

struct LevelFactor {
  int row0 = 0;     ///< first row of the level's block in M
  int m = 0;        ///< active rows gathered
  int touched = 0;  ///< rows [0, touched) of the block had entries on higher pivots (were eliminated)
  int col0 = 0;     ///< first pivot position
  int rank = 0;     ///< r_k
};

/// Decisions of the wrong-sign test (solver_multipliers.cpp): a row decided firmly stays active for every
/// problem below; one decided weakly (a held row on a correct sign within roundoff) stays active, and the
/// problems below still read its sign.
constexpr char kDecidedWeakly = 1;
constexpr char kDecidedFirm = 2;

/// Most pivots the last level by blocks keeps as variables (solver_blocks.cpp).
constexpr int kMaxHubs = 8;

/// Descent past held rows (solver_descent.cpp): the cone of the levels above one problem, its
/// non-negative least squares, the step.
struct DescentWorkspace {
  Eigen::MatrixXd A;                 // nv_cap × (2 (rows_cap + bounds_cap)): the cone's generators as columns
  int cols = 0;                      // generators in use
  Eigen::VectorXd f, r, d, qrhs, qz; // nv_cap: the problem's gradient, the NNLS residual, the step, QR scratch
  Eigen::VectorXd mu, z, wgrad;      // generators: multipliers, passive least-squares solution, Aᵀ r
  std::vector<char> passive;         // generators: in the passive set
  std::vector<int> list;             // the passive generators in R's column order (≤ nv_cap)
  Eigen::MatrixXd qq, qr;            // nv_cap × nv_cap: Q and R of the passive generators' QR
  Eigen::VectorXd qcol, qwork;       // nv_cap: Qᵀ a of an entering generator, the reflectors' workspace
  Eigen::VectorXd t;                 // largest level capacity: A_l d on the problem's rows
  // Rows just inside a bound that cut a step to nothing join the cone at that bound (Inactive: not forced).
  std::vector<RowStatus> forced_b;
  std::vector<std::vector<RowStatus>> forced;
  int limit_level = -2, limit_row = -1;  // what limited the last step (−1: a bound, −2: nothing)
  RowStatus limit_side = RowStatus::Inactive;
  // x and the working set before the last descent (restored when it leads to no better optimum)
  Eigen::VectorXd saved_x;
  std::vector<RowStatus> saved_bounds;
  std::vector<std::vector<RowStatus>> saved_status;
};

/// Parametric warm start (solver_parametric.cpp): the multipliers along the path from the data of the
/// previous solve, where its working set was optimal, to this solve's.
struct PathWorkspace {
  std::vector<Eigen::MatrixXd> lam;       // per hierarchy level (bounds first): multipliers at the path's point
  std::vector<Eigen::MatrixXd> lam_prev;  // ... at the end of the previous solve
  std::vector<std::vector<RowStatus>> status_prev;  // per hierarchy level: final statuses of the previous solve
  std::vector<int> rows_prev;             // rows in use per hierarchy level at the previous solve
  std::vector<std::vector<char>> from_guess;  // per hierarchy level: active in the guess, not dropped since
  Eigen::VectorXd scale;                  // per problem: largest |λ| of the candidates at xs
  int n_prev = -1;
  bool have_prev = false;  // the previous solve ended Solved with multipliers to start from
  bool on = false;         // this solve follows the path (until its first full step)
  bool signs_ready = false;  // findWrongSign's answer at xs below is the full step's
  int drop_level = -2, drop_row = -1;
};

struct SolverWorkspace {
  // capacity
  int nv_cap = 0;
  int bounds_cap = 0;
  std::vector<int> level_cap;  // general levels
  int rows_cap = 0;

  // variables
  std::vector<int> perm;       // position -> variable (free first, then fixed)
  std::vector<int> pos_of;     // variable -> position
  std::vector<int> fixed_by;   // variable -> bound row fixing it, or -1
  std::vector<int> bound_of;   // variable -> bound row on it, or -1
  int nf = 0;                  // number of free variables

  // factorisation
  Eigen::MatrixXd M;           // rows_cap x nv_cap
  Eigen::VectorXd rhs;         // rows_cap
  Eigen::VectorXd tau;         // rows_cap (Householder coefficient of the reflector stored in that row)
  Eigen::VectorXd colnorm, colnorm0;  // nv_cap (squared remaining norms, initial ones)
  Eigen::VectorXd col_pen;            // nv_cap: QR pivot search, −∞ on a variable with a simple bound, else 0
  std::vector<int> rowmap;     // M row -> row index in its level
  std::vector<LevelFactor> lf; // per general level
  int valid_levels = 0;        // levels [0, valid_levels) of the factorisation are up to date

  // last level: pivoted Cholesky of its normal equations on positions [col0, nf)
  Eigen::MatrixXd N;           // nv_cap x nv_cap (lower triangle: L)
  Eigen::VectorXd ng, nd;      // nv_cap: right-hand side Mᵀ rhs, Schur-complement diagonal
  Eigen::MatrixXd gram;        // the normal equations before factorisation (nv_cap x nv_cap) ...
  Eigen::VectorXd gram_g;      // ... and their right-hand side, in position order from col0
  bool gram_valid = false;     // gram/gram_g match the current last level
  bool gram_only = false;      // only the Cholesky factor of the last level is out of date
  int updates = 0;             // factor updates (instead of refactorisations) in the current solve
  int block_solves = 0;        // factorisations whose last level was solved by blocks, current solve
  double chol_threshold = 0.0; // rank threshold of the last level's current Cholesky factor
  std::vector<int> nperm;      // local pivot order: local index -> position offset
  // last level's touched rows reduced through the pivot map of the levels above (solver_factor.cpp)
  Eigen::MatrixXd St;          // nv_cap x nv_cap: St(n, q) = Ŝ(q, n), x_P = sp − Ŝ x_N
  Eigen::VectorXd sp;          // nv_cap
  std::vector<int> pivot_level;  // pivot position -> its level
  std::vector<int> pm_cols, pm_count;  // per level above the last: the N columns where its rows of Ŝ can be nonzero
  std::vector<int> pm_at;      // pivotMap scratch: N column -> its right-hand side in w.C (−1 between uses)
  Eigen::MatrixXd C;           // nv_cap x nv_cap scratch (one level's right-hand sides of Ŝ)
  Eigen::MatrixXd Bt;          // nv_cap x (last level capacity): reduced touched rows as columns
  Eigen::VectorXd gpos;        // nv_cap: gradient on the pivot positions (multipliers of the last problem)
  // last level by blocks (solver_blocks.cpp): hubs kept as variables, block-diagonal Cholesky in w.N
  bool blocks_used = false;    // the last level was solved by blocks: its x_N is w.blk_x
  std::vector<int> piv_rows;   // pivot position -> touched rows of the last level using it
  std::vector<int> piv_cnt;    // ... nonzeros of its row of Ŝ, listed in piv_nz[q * nv_cap ...]
  std::vector<int> piv_nz;
  std::vector<int> hub_of;     // pivot position -> hub index or -1
  std::vector<int> hubs;       // hub index -> pivot position
  std::vector<int> uf, comp_of, loc;  // augmented variable -> union-find parent, component, index in it
  std::vector<int> comp_size, comp_rows, comp_off, comp_col, comp_fill;  // per component
  std::vector<int> var_at;     // block order -> augmented variable
  std::vector<char> blk_fixed; // x_N variable -> left undetermined by the blocks (keeps its value)
  Eigen::VectorXd blk_p;       // the hubs' pivot-map right-hand sides less the fixed variables' terms
  Eigen::MatrixXd blkN;        // Ñ's diagonal blocks (lower triangles), block order
  std::vector<int> row_first;  // last-level row -> first augmented variable it touches (-1: none)
  Eigen::VectorXd blk_b, blk_g, blk_z, blk_x, blk_inv;        // reduced right-hand sides, Ñ's gradient, solution
  // Nonzeros of every row of every general level, built once per solve while validating A:
  // row i of level k holds nz_count[row_base[k] + i] entries at nz_var/nz_val[(row_base[k] + i) * nv_cap ...]
  std::vector<int> row_base;
  std::vector<int> nz_count;
  std::vector<int> nz_var;
  std::vector<double> nz_val;
  std::vector<int> act, rpos;  // gather scratch (max level capacity): active rows, their M row
  std::vector<char> flag;      // ... touched flags
  std::vector<int> cols;       // elimination scratch (nv_cap): nonzero columns of a pivot block
  std::vector<double> bval;    // ... active bound minus fixed-variable terms

  // iterates
  Eigen::VectorXd x, xs, dx, xpos;       // nv_cap
  std::vector<Eigen::VectorXd> s, ds;    // per general level: A x, A dx (rows_cap of level)
  std::vector<Eigen::VectorXd> vh;       // per general level: homotopy violation of inactive rows
  std::vector<double> step_b;            // ratio test: step length per simple bound (2 = not blocking)
  std::vector<RowStatus> side_b;         // ... and the bound it reaches
  std::vector<std::vector<double>> step; // per general level, per row
  std::vector<std::vector<RowStatus>> side;

  // multipliers
  Eigen::VectorXd g;                     // nv_cap gradient
  Eigen::VectorXd ytmp;                  // max(rows_cap, nv_cap): a row scratch, and the last level's pivots
  std::vector<Eigen::MatrixXd> lam_lex;  // per hierarchy level: multipliers of its rows (rows x problem level)
  std::vector<std::vector<char>> decided;// per hierarchy level: 0, kDecidedWeakly or kDecidedFirm
  // Anti-cycling (solver_cycling.cpp): per hierarchy level (0 = bounds when present), row dropped since the
  // last progress, row held (dropped since then and active again at a full step without progress: not
  // dropped again until the next progress), and drops per row in this solve (the cap's reason).
  std::vector<std::vector<char>> dropped, held;
  std::vector<std::vector<int>> drops;
  bool any_dropped = false;
  // Objective of each general level at the best working-set optimum so far, at the current full step, and
  // the roundoff allowed on the current one.
  Eigen::VectorXd best_f, cur_f, cur_eps;
  std::vector<char> level_satisfied;  // per general level at the current full step: residuals at roundoff
  bool have_best = false;
  int held_wrong_sign = 0;  // held rows whose first significant multiplier had the wrong sign (last test)
  int weak_wrong_sign = 0;  // held rows kept on a correct sign within roundoff, wrong in a problem below

  // outputs
  std::vector<Eigen::VectorXd> viol;     // per hierarchy level (bounds first when present)
  std::vector<Eigen::VectorXd> mult;     // per hierarchy level
  std::vector<double> viol_norm2;
  std::vector<int> out_rows;             // rows in use per hierarchy level at the last solve
  int levels_out = 0;
  bool reserved_bounds = false;

  // message buffer (formatted without allocation)
  char message[256] = {0};

  // Wrong-sign test (solver_multipliers.cpp): the active inequality rows and bounds not held, in test order
  // (bounds, then general levels from the top): hierarchy level, row, whether the upper bound is active;
  // sign_end[k] = number of candidates on the bounds and general levels 0..k.
  std::vector<int> sign_level;
  std::vector<int> sign_row;
  std::vector<char> sign_upper;
  std::vector<int> sign_end;
  // Multipliers of every problem at once (solver_multipliers.cpp): column l = problem l's multipliers and
  // pivot-equation multipliers by M row (rows_cap x general levels), so that each level's Householder
  // reflectors are applied to all the problems below it in one sweep.
  Eigen::MatrixXd lam_all, mu_all;

  DescentWorkspace descent;
  PathWorkspace path;
};

}  // namespace stride::hqp
