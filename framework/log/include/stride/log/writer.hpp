/// \file
/// LogWriter: writes the rows of a core::ColumnRegistry to a Stride log file (format.hpp) as a run goes.
///
/// The control loop's side of a row is a copy: `writeRow()` samples the registry into the chunk being filled;
/// a full chunk is handed to the writer's own thread, which encodes, compresses (zstd) and appends it, then
/// flushes the file. The loop waits only if that thread is still busy with the chunk before (it never is at
/// the chunk sizes of a control loop). Once the text columns have taken each of their values once, a row
/// allocates nothing.
#pragma once

#include <stride/core/log_columns.hpp>

#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace stride::log {

struct LogWriterOptions {
  /// Rows per chunk (≥ 1): a killed run loses at most the rows of the chunk being filled; larger chunks
  /// compress better. The host picks about half a second of cycles.
  int chunk_rows = 100;
  /// zstd level (1 fastest … 19 smallest); 3 is zstd's default.
  int compression_level = 3;
  /// Significant bits kept of each value of a `general` column (1 … 53; 53: every bit, the file is
  /// lossless). Fewer bits round each value to nearest, which leaves the low bytes of noisy signals zero:
  /// 24 keeps float precision (relative error ≤ 2⁻²⁴ ≈ 6·10⁻⁸) at about half the size (docs/logs.md).
  /// The other formats are always kept whole (time, counts, text codes, exact values). Recorded per column.
  int significant_bits = 53;
  /// `meta` entries of the schema: what the run was (key and value: no tab, no line break).
  std::vector<std::pair<std::string, std::string>> metadata;
};

class LogWriter {
 public:
  /// Creates (truncates) `path`, writes the schema of `columns` and fixes the registry's shape. `columns`
  /// must outlive the writer. Throws std::runtime_error naming the file if it cannot be written, and
  /// std::invalid_argument for a name, unit or metadata entry holding a tab or a line break.
  LogWriter(const std::filesystem::path& path, core::ColumnRegistry& columns, LogWriterOptions options = {});
  /// Writes the rows not written yet (close()); errors are logged, not thrown.
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  /// Samples every column (core::ColumnRegistry::sample) as the next row. Throws std::runtime_error if an
  /// earlier chunk could not be written (the file holds every chunk before it).
  void writeRow();
  /// Writes the rows of the chunk being filled now, as a shorter chunk, and waits until they are in the file.
  void flush();
  /// flush(), then closes the file. Throws std::runtime_error if a chunk could not be written.
  void close();

  /// Rows written so far (handed over by writeRow).
  std::int64_t rows() const { return rows_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  struct Addition {
    std::uint32_t column, code;
    std::string text;
  };
  /// The rows of one chunk, column-major, with the text values first seen in it.
  struct Chunk {
    std::vector<double> values;
    int rows = 0;
    std::vector<Addition> additions;
  };
  /// The values a text column has taken, in code order.
  struct TextColumn {
    std::size_t quantity, column;
    std::vector<std::string> values;
  };

  void writeHeader(const LogWriterOptions& options);
  double textCode(TextColumn& t, Chunk& chunk);
  void handOver();  // the filled chunk to the thread; waits for the one before
  void waitIdle();
  void run();       // the writer thread
  void writeChunk(const Chunk& chunk);
  void throwIfFailed();

  std::filesystem::path path_;
  core::ColumnRegistry& columns_;
  std::FILE* file_ = nullptr;
  int chunk_rows_, level_;
  std::size_t width_;  // columns
  std::vector<TextColumn> texts_;
  std::vector<std::size_t> rounded_;  // the columns kept to significant_bits_
  int significant_bits_ = 53;
  Chunk chunks_[2];
  int filling_ = 0;     // chunks_[filling_] takes rows; the other is the thread's
  std::int64_t rows_ = 0;

  // The thread's side.
  std::vector<std::uint8_t> raw_, compressed_;
  void* zstd_ = nullptr;  // ZSTD_CCtx*, reused so a chunk allocates nothing
  std::mutex mutex_;
  std::condition_variable changed_;
  bool pending_ = false, stopping_ = false;
  std::string error_;
  std::thread thread_;
};

}  // namespace stride::log
