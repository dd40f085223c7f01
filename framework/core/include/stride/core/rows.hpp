/// \file
/// The storage a term fills each cycle. Both writers point into memory sized at load time: filling
/// allocates nothing.
///
/// General rows (equalities and two-sided inequalities) of a term:
///
///   lb ≤ A x ≤ ub,   A ∈ R^{m×n}, m = the term's rows this cycle, n = all variables,
///
/// written block by block: `rows.A(qdd)` is the m × size(qdd) part of A that multiplies the block qdd.
/// Writing a value of another size into `rows.A(...)`, `lb()`, `ub()` or `weight()` throws RowSizeError in
/// every build type; the cycle then falls back and its message names the term, its file:line and both sizes.
/// A is zero on entry; blocks a term does not touch stay zero. An equality has lb = ub (use `setEqual`).
/// lb may be −∞ and ub +∞ (std::numeric_limits<double>::infinity()) for one-sided rows.
///
/// Simple bounds lb ≤ x_j ≤ ub on single variables are written with `Bounds::set`. On the first level of
/// the hierarchy they go to the solver as simple bounds; placed on any other level they become rows e_jᵀ x.
#pragma once

#include <stride/core/variables.hpp>

#include <Eigen/Core>

#include <stdexcept>

namespace stride::core {

/// Thrown when a term writes a value of another size than the block or segment it writes into; the core
/// stops the cycle's assembly and reports it with the term's name and location (CycleResult::message).
class RowSizeError : public std::length_error {
 public:
  using std::length_error::length_error;
};

namespace detail {
[[noreturn]] void throwRowSizeError(const char* what, Eigen::Index rows, Eigen::Index cols, Eigen::Index value_rows,
                                    Eigen::Index value_cols);
}  // namespace detail

/// An Eigen block of a term's storage whose assignment from a value of another size throws RowSizeError
/// in every build type, instead of writing a truncated or overrun block. Every Eigen operation works on it,
/// and it passes as an `Eigen::Ref` (the callee then owns the sizes).
template <class EigenBlock>
class CheckedBlock : public EigenBlock {
 public:
  using Base = EigenBlock;
  using Base::Base;
  explicit CheckedBlock(const Base& b) : Base(b) {}
  CheckedBlock(const CheckedBlock&) = default;

  template <class Derived>
  CheckedBlock& operator=(const Eigen::DenseBase<Derived>& value) {
    check(value.rows(), value.cols());
    Base::operator=(value.derived());
    return *this;
  }
  CheckedBlock& operator=(const CheckedBlock& value) { return *this = static_cast<const Base&>(value); }
  template <class Derived>
  CheckedBlock& operator+=(const Eigen::DenseBase<Derived>& value) {
    check(value.rows(), value.cols());
    Base::operator+=(value.derived());
    return *this;
  }
  template <class Derived>
  CheckedBlock& operator-=(const Eigen::DenseBase<Derived>& value) {
    check(value.rows(), value.cols());
    Base::operator-=(value.derived());
    return *this;
  }

 private:
  void check(Eigen::Index r, Eigen::Index c) const {
    if (r != this->rows() || c != this->cols())
      detail::throwRowSizeError(Base::IsVectorAtCompileTime ? "rows.lb()/ub()/weight()" : "rows.A(...)", this->rows(),
                                this->cols(), r, c);
  }
};

/// The coefficients of A a term writes (rows this cycle × the block's columns).
using RowBlock = CheckedBlock<Eigen::Block<Eigen::MatrixXd>>;
/// A term's lb, ub or weight this cycle (rows this cycle).
using RowSegment = CheckedBlock<Eigen::VectorBlock<Eigen::VectorXd>>;

/// General rows of one term this cycle.
class Rows {
 public:
  using Block = RowBlock;
  using Segment = RowSegment;

  Rows(Eigen::MatrixXd& A, Eigen::VectorXd& lb, Eigen::VectorXd& ub, Eigen::VectorXd& weight, int first_row,
       int rows)
      : A_(&A), lb_(&lb), ub_(&ub), w_(&weight), first_(first_row), rows_(rows) {}

  /// Rows this cycle (what the term's rowCount() returned).
  int size() const { return rows_; }
  /// The rows × v.size() coefficients of block v.
  RowBlock A(const VariableRef& v) { return RowBlock(*A_, first_, v.offset(), rows_, v.size()); }
  /// The rows × count coefficients of elements [first, first+count) of block v (std::out_of_range if the
  /// elements are not in the block).
  RowBlock A(const VariableRef& v, int first, int count) {
    if (first < 0 || count < 0 || first + count > v.size()) throwOutOfBlock(v, first, count);
    return RowBlock(*A_, first_, v.offset() + first, rows_, count);
  }
  /// Lower and upper bounds (size()).
  RowSegment lb() { return RowSegment(*lb_, first_, rows_); }
  RowSegment ub() { return RowSegment(*ub_, first_, rows_); }
  /// Per-row weights (size(), 1 on entry, must be > 0); the core multiplies them by the term and level weights.
  RowSegment weight() { return RowSegment(*w_, first_, rows_); }
  /// lb = ub = b (equality rows).
  template <class Derived>
  void setEqual(const Eigen::MatrixBase<Derived>& b) {
    lb() = b;
    ub() = b;
  }

 private:
  [[noreturn]] static void throwOutOfBlock(const VariableRef& v, int first, int count);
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
