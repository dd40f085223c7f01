/// \file
/// A Logger that writes every signal of every cycle to one CSV file, for plotting (numpy, pandas, a
/// spreadsheet). One row per cycle: `time`, then one column per element of each signal,
/// `<object>.<signal>[i]` for i below the signal's maximum size (`<object>.<signal>` for a size of 1); an
/// element beyond this cycle's size is left empty. Every term's `residual` is among the signals. The columns
/// are core::SignalColumns (stride/core/signal_columns.hpp); log::SignalLogger writes the same as a Stride log.
#pragma once

#include <stride/core/signal_columns.hpp>
#include <stride/core/signals.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace stride::core {

class CsvLogger final : public Logger {
 public:
  /// Opens (truncates) `path`; throws stride::core::Error if it cannot.
  explicit CsvLogger(const std::string& path);
  ~CsvLogger() override;
  CsvLogger(const CsvLogger&) = delete;
  CsvLogger& operator=(const CsvLogger&) = delete;

  /// Declares the signal's columns (before the first cycle; std::invalid_argument for a name declared twice).
  void declare(int id, const NamedVector& signal) override;
  void beginCycle(double time) override;
  void record(int id, const Eigen::Ref<const Eigen::VectorXd>& value) override;
  void endCycle() override;

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  SignalColumns columns_;
};

}  // namespace stride::core
