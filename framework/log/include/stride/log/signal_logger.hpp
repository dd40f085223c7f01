/// \file
/// SignalLogger: a core::Logger that writes every signal of every cycle to a Stride log (format.hpp) — the
/// columns of core::CsvLogger (`time`, then `<object>.<signal>[i]`), binary and compressed, crash-safe.
/// \code
///   stride::log::SignalLogger logger("run.stlog");
///   controller.setLogger(&logger);   // the logger outlives the controller's use of it
/// \endcode
#pragma once

#include <stride/core/signal_columns.hpp>
#include <stride/log/writer.hpp>

#include <filesystem>
#include <optional>

namespace stride::log {

class SignalLogger final : public core::Logger {
 public:
  /// The file is created at the first cycle, once every signal is declared; `options` as LogWriter's.
  explicit SignalLogger(std::filesystem::path path, LogWriterOptions options = {});

  void declare(int id, const core::NamedVector& signal) override { columns_.declare(id, signal); }
  /// Creates the file at the first cycle (std::runtime_error naming it if it cannot be written).
  void beginCycle(double time) override;
  void record(int id, const Eigen::Ref<const Eigen::VectorXd>& value) override { columns_.record(id, value); }
  void endCycle() override;

  /// Writes the rows still buffered (also done when the logger is destroyed).
  void flush();

 private:
  std::filesystem::path path_;
  LogWriterOptions options_;
  core::SignalColumns columns_;
  std::optional<LogWriter> writer_;
};

}  // namespace stride::log
