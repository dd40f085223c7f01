#pragma once
// The run's per-cycle log: <out>/log.stlog (framework/log, docs/logs.md), and with RunOptions::csv_log also
// log.csv and log_columns.csv, both rows from the same sample of the column registry.
#include <stride/core/log_columns.hpp>
#include <stride/log/writer.hpp>
#include <stride/sim/host.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

namespace stride::sim::detail {

/// Seconds of cycles per chunk of log.stlog: what a killed run can lose, and how far a reader following the
/// file lags behind.
constexpr double kLogChunkSeconds = 0.5;

class RunLog {
 public:
  /// Fixes the registry's shape and writes the headers. Throws std::runtime_error naming a file it cannot write.
  RunLog(core::ColumnRegistry& columns, const std::filesystem::path& out, const Scenario& sc, EngineKind engine,
         double period, double duration, const RunOptions& options);
  /// This cycle's row, in each file.
  void writeRow();
  /// Writes what is buffered and closes the files.
  void close();

 private:
  core::ColumnRegistry& columns_;
  std::optional<log::LogWriter> log_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> csv_{nullptr, &std::fclose};
};

}  // namespace stride::sim::detail
