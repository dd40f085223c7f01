#include "run_log.hpp"

#include <cmath>
#include <stdexcept>

namespace stride::sim::detail {
namespace {

using File = std::unique_ptr<std::FILE, int (*)(std::FILE*)>;

File openOrThrow(const std::filesystem::path& path) {
  File f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) throw std::runtime_error("cannot write " + path.string());
  return f;
}

std::string number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", x);
  return b;
}

log::LogWriterOptions logOptions(const Scenario& sc, EngineKind engine, double period, double duration, int bits) {
  log::LogWriterOptions o;
  o.significant_bits = bits;
  o.chunk_rows = static_cast<int>(std::max(1L, std::lround(kLogChunkSeconds / period)));
  o.metadata = {{"writer", "stride-sim"},           {"scenario", sc.name},
                {"scenario_file", sc.file},          {"hierarchy", sc.hierarchy},
                {"engine", toString(engine)},        {"control_period_s", number(period)},
                {"duration_s", number(duration)}};
  return o;
}

}  // namespace

RunLog::RunLog(core::ColumnRegistry& columns, const std::filesystem::path& out, const Scenario& sc, EngineKind engine,
               double period, double duration, const RunOptions& options)
    : columns_(columns) {
  if (options.csv_log) {
    csv_ = openOrThrow(out / "log.csv");
    columns.writeHeader(csv_.get());
    columns.writeUnits(openOrThrow(out / "log_columns.csv").get());
  }
  log_.emplace(out / "log.stlog", columns, logOptions(sc, engine, period, duration, options.log_significant_bits));
}

void RunLog::writeRow() {
  log_->writeRow();
  if (csv_) columns_.writeSampledRow(csv_.get());
}

void RunLog::close() {
  log_->close();
  csv_.reset();
}

}  // namespace stride::sim::detail
