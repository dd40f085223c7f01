// stride-bench-log [LOG.stlog] [benchmark flags]: writes the rows of a recorded run again, with the run's
// own columns (names, formats, text values), to measure what logging costs a control loop. The default
// recording is 1.5 s of Test 2 on ODE around the first push (reach_push_ode_2.0-3.5s.stlog, every column):
//   BinaryRow          LogWriter::writeRow, the loop's side (sample + copy; the writer's thread compresses)
//   BinaryRowAllWork   the same plus the thread's encoding, compression and writing: process CPU per row
//   CsvRow             ColumnRegistry::writeRow to a CSV file (what log.csv costs)
// Counters: bytes per row of the file. Medians over repetitions: --benchmark_repetitions=5.
#include <stride/log/reader.hpp>
#include <stride/log/replay.hpp>
#include <stride/log/writer.hpp>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numeric>

namespace {

namespace fs = std::filesystem;
using stride::core::ColumnRegistry;

stride::log::LogFile recording;
std::size_t row = 0;  // the row the getters read

/// The recording's columns as a registry reading row `row`.
void declare(ColumnRegistry& reg) {
  std::vector<std::size_t> all(recording.schema.columns.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  stride::log::declareReplay(reg, recording, all, row);
}

void nextRow() { row = (row + 1) % recording.rows.rows; }

int chunkRows() {
  const double period = std::stod(recording.schema.meta("control_period_s").empty() ? "0.005" : recording.schema.meta("control_period_s"));
  return static_cast<int>(std::max(1L, std::lround(0.5 / period)));
}

void BinaryRow(benchmark::State& state) {
  const fs::path path = fs::temp_directory_path() / "stride_bench_log.stlog";
  ColumnRegistry reg;
  declare(reg);
  stride::log::LogWriterOptions o;
  o.chunk_rows = chunkRows();
  stride::log::LogWriter w(path, reg, o);
  for (std::size_t k = 0; k < recording.rows.rows; ++k, nextRow()) w.writeRow();  // text values seen
  for (auto _ : state) {
    w.writeRow();
    nextRow();
  }
  w.close();
  state.counters["bytes_per_row"] = static_cast<double>(fs::file_size(path)) / static_cast<double>(w.rows());
}

void BinaryRowAllWork(benchmark::State& state) {
  const fs::path path = fs::temp_directory_path() / "stride_bench_log_all.stlog";
  std::int64_t rows = 0;
  for (auto _ : state) {
    ColumnRegistry reg;
    declare(reg);
    stride::log::LogWriterOptions o;
    o.chunk_rows = chunkRows();
    stride::log::LogWriter w(path, reg, o);
    for (row = 0; row < recording.rows.rows; ++row) w.writeRow();
    w.close();
    rows += static_cast<std::int64_t>(recording.rows.rows);
  }
  row = 0;
  state.SetItemsProcessed(rows);
  state.counters["us_per_row"] = benchmark::Counter(static_cast<double>(rows) * 1e-6,
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["bytes_per_row"] = static_cast<double>(fs::file_size(path)) / static_cast<double>(recording.rows.rows);
}

void CsvRow(benchmark::State& state) {
  const fs::path path = fs::temp_directory_path() / "stride_bench_log.csv";
  ColumnRegistry reg;
  declare(reg);
  std::FILE* f = std::fopen(path.c_str(), "w");
  reg.writeHeader(f);
  std::int64_t rows = 0;
  for (auto _ : state) {
    reg.writeRow(f);
    nextRow();
    ++rows;
  }
  std::fclose(f);
  state.counters["bytes_per_row"] = static_cast<double>(fs::file_size(path)) / static_cast<double>(rows);
}

}  // namespace

BENCHMARK(BinaryRow);
BENCHMARK(BinaryRowAllWork)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK(CsvRow);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (argc > 2) {
    std::cerr << "usage: stride-bench-log [LOG.stlog] [benchmark flags] (a stride-sim run's log)\n";
    return 2;
  }
  const std::string path = argc == 2 ? argv[1] : STRIDE_BENCH_LOG_RECORDING;
  try {
    recording = stride::log::readLog(path);
  } catch (const std::exception& e) {
    std::cerr << "stride-bench-log: " << e.what() << "\n";
    return 1;
  }
  if (recording.rows.rows == 0) {
    std::cerr << "stride-bench-log: " << path << " has no rows\n";
    return 1;
  }
  std::cout << path << ": " << recording.rows.rows << " rows of " << recording.schema.columns.size() << " columns\n";
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
