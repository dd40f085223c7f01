/// \file
/// SignalColumns: what a Logger writes, as the entries of a ColumnRegistry — `time`, then one quantity per
/// declared signal (`<owner>.<name>`, header cells `<owner>.<name>[i]` or `[<label>]` when the signal names its
/// elements, `<owner>.<name>` for a size of 1)
/// holding this cycle's recorded values, NaN where a signal was not recorded. core::CsvLogger writes them
/// as CSV, log::SignalLogger (stride/log/signal_logger.hpp) as a Stride log.
#pragma once

#include <stride/core/log_columns.hpp>
#include <stride/core/signals.hpp>

#include <Eigen/Core>

#include <vector>

namespace stride::core {

class SignalColumns {
 public:
  SignalColumns();
  /// Declares the signal's columns (before the first cycle; a signal of size 0 has none). Throws
  /// std::invalid_argument for a name declared twice.
  void declare(int id, const NamedVector& signal);
  /// Starts a cycle at `time` [s]: every value NaN until recorded.
  void beginCycle(double time);
  /// This cycle's value of signal `id` (its first elements when longer than declared). No allocation.
  void record(int id, const Eigen::Ref<const Eigen::VectorXd>& value);
  /// The columns, for a writer to fix and sample.
  ColumnRegistry& registry() { return columns_; }

 private:
  ColumnRegistry columns_;
  double time_ = 0;                     // this cycle's time [s]
  std::vector<Eigen::VectorXd> value_;  // per signal id: this cycle's value, NaN = not recorded (size 0: no column)
};

}  // namespace stride::core
