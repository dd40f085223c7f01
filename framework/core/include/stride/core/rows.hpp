/// \file
/// The storage a term fills each cycle. Both writers point into memory sized at load time: filling
/// allocates nothing.
///
/// General rows (equalities and two-sided inequalities) of a term:
///
///   lb ≤ A x ≤ ub,   A ∈ R^{m×n}, m = the term's rows this cycle, n = all variables,
///
/// written block by block: `rows.A(qdd)` is the m × size(qdd) part of A that multiplies the block qdd.
/// A is zero on entry; blocks a term does not touch stay zero. An equality has lb = ub (use `setEqual`).
/// lb may be −∞ and ub +∞ (std::numeric_limits<double>::infinity()) for one-sided rows.
///
/// Simple bounds lb ≤ x_j ≤ ub on single variables are written with `Bounds::set`. On the first level of
/// the hierarchy they go to the solver as simple bounds; placed on any other level they become rows e_jᵀ x.
#pragma once

#include <stride/core/variables.hpp>

#include <Eigen/Core>

namespace stride::core {

/// General rows of one term this cycle.
class Rows {
 public:
  using Block = Eigen::Block<Eigen::MatrixXd>;
  using Segment = Eigen::VectorBlock<Eigen::VectorXd>;

  Rows(Eigen::MatrixXd& A, Eigen::VectorXd& lb, Eigen::VectorXd& ub, Eigen::VectorXd& weight, int first_row,
       int rows)
      : A_(&A), lb_(&lb), ub_(&ub), w_(&weight), first_(first_row), rows_(rows) {}

  /// Rows this cycle (what the term's rowCount() returned).
  int size() const { return rows_; }
  /// The rows × v.size() coefficients of block v.
  Block A(const VariableRef& v) { return A_->block(first_, v.offset(), rows_, v.size()); }
  /// The rows × count coefficients of elements [first, first+count) of block v.
  Block A(const VariableRef& v, int first, int count) {
    return A_->block(first_, v.offset() + first, rows_, count);
  }
  /// Lower and upper bounds (size()).
  Segment lb() { return lb_->segment(first_, rows_); }
  Segment ub() { return ub_->segment(first_, rows_); }
  /// Per-row weights (size(), 1 on entry, must be > 0); the core multiplies them by the term and level weights.
  Segment weight() { return w_->segment(first_, rows_); }
  /// lb = ub = b (equality rows).
  template <class Derived>
  void setEqual(const Eigen::MatrixBase<Derived>& b) {
    lb() = b;
    ub() = b;
  }

 private:
  Eigen::MatrixXd* A_;
  Eigen::VectorXd *lb_, *ub_, *w_;
  int first_, rows_;
};

/// Simple bounds of one term this cycle.
class Bounds {
 public:
  Bounds(int* column, double* lb, double* ub, int count) : col_(column), lb_(lb), ub_(ub), count_(count) {}
  /// Bounds this cycle (what the term's rowCount() returned).
  int size() const { return count_; }
  /// Bound i: lb ≤ x[v.offset() + element] ≤ ub. Every i in [0, size()) must be set.
  void set(int i, const VariableRef& v, int element, double lb, double ub) {
    col_[i] = v.offset() + element;
    lb_[i] = lb;
    ub_[i] = ub;
  }

 private:
  int* col_;
  double *lb_, *ub_;
  int count_;
};

}  // namespace stride::core
