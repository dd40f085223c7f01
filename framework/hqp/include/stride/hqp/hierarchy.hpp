/// \file
/// The data of a hierarchical least-squares problem with inequalities (an "HQP" or "hierarchy").
///
/// A hierarchy over n variables x is an ordered list of levels, highest priority first:
///
///   level 0 (optional): simple bounds      lb_i ≤ x_{j_i} ≤ ub_i          (no rows stored)
///   level k ≥ 1:        general rows       lb ≤ A x ≤ ub       (element-wise)
///
/// Equalities have lb = ub. Every level is satisfied in the least-squares sense: the solver minimises
/// ‖W_k v_k‖² over the violations v_k of level k (W_k = diag(weight), the bounds apply to the unweighted
/// rows) without changing the optimum of any higher level.
///
/// Storage is sized once to a capacity (maximum rows, maximum variables) and then filled each control
/// cycle without allocation: the number of rows in use and the number of variables in use may change
/// from cycle to cycle up to the capacity. Each row carries its status in the active set, which is both
/// the guess given to the solver (hot start) and the final active set it returns.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace stride::hqp {

/// Status of one row (or one simple bound) in the active set. The numeric values are LexLS's.
enum class RowStatus : std::int8_t {
  Inactive = 0,  ///< neither bound is active
  Lower = 1,     ///< the lower bound is active
  Upper = 2,     ///< the upper bound is active
  Equality = 3,  ///< lb == ub: always active
};

/// Simple bounds lb_i ≤ x_{index_i} ≤ ub_i on single variables. Only the first level may hold them.
struct SimpleBounds {
  std::vector<int> index;          ///< variable index of each bound (0-based), capacity-sized
  Eigen::VectorXd lb, ub;          ///< capacity-sized
  std::vector<RowStatus> status;   ///< active-set guess in, final active set out
  int count = 0;                   ///< bounds in use

  /// Sizes the storage for at most `capacity` bounds (allocates; call before the control loop).
  void reserve(int capacity) {
    index.assign(capacity, 0);
    lb.setZero(capacity);
    ub.setZero(capacity);
    status.assign(capacity, RowStatus::Inactive);
  }
  int capacity() const { return static_cast<int>(index.size()); }
};

/// General rows lb ≤ weight ⊙ (A x) ≤ ub of one level.
struct GeneralLevel {
  Eigen::MatrixXd A;               ///< capacity rows × capacity variables; the block rows × n is used
  Eigen::VectorXd lb, ub;          ///< capacity-sized; bounds on the *unweighted* rows A x
  Eigen::VectorXd weight;          ///< capacity-sized row weights (1 by default); scale the violation
  std::vector<RowStatus> status;   ///< active-set guess in, final active set out
  int rows = 0;                    ///< rows in use
  std::string name;                ///< for messages and dumps

  /// Sizes the storage for at most `capacity_rows` rows over at most `capacity_vars` variables.
  void reserve(int capacity_rows, int capacity_vars) {
    A.setZero(capacity_rows, capacity_vars);
    lb.setZero(capacity_rows);
    ub.setZero(capacity_rows);
    weight.setOnes(capacity_rows);
    status.assign(capacity_rows, RowStatus::Inactive);
  }
  int capacity() const { return static_cast<int>(A.rows()); }
};

/// A hierarchy: optional simple bounds on top, then general levels in decreasing priority.
struct Hierarchy {
  int n = 0;                          ///< variables in use (≤ capacity of every level)
  bool has_bounds = false;            ///< whether level 0 is the simple-bound level `bounds`
  SimpleBounds bounds;                ///< level 0 when has_bounds
  std::vector<GeneralLevel> levels;   ///< the general levels, highest priority first

  /// Number of levels counting the simple-bound level.
  int levelCount() const { return static_cast<int>(levels.size()) + (has_bounds ? 1 : 0); }
};

/// Sets the statuses a cold Solver::solve() starts from: Equality where lb = ub, Inactive elsewhere
/// (simple bounds and general rows in use).
void setColdStartStatuses(Hierarchy& h);

}  // namespace stride::hqp
