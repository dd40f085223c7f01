/// \file
/// Reading a Stride log (format.hpp): the schema, then the rows chunk by chunk — of a finished file, of a
/// run that was killed (every complete chunk), or of a file still being written (poll readChunk again).
#pragma once

#include <stride/core/log_columns.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace stride::log {

/// A file that is not a Stride log, or a record that is corrupt. The message names the file and the byte
/// offset of the record.
class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One column as the schema gives it.
struct LogColumn {
  std::string name;      ///< header cell, e.g. `q_RLEG_JOINT3`
  std::string quantity;  ///< the quantity it is an element of, e.g. `q`
  std::string unit;      ///< e.g. `rad`; empty: none
  core::ColumnFormat format = core::ColumnFormat::General;
  bool wall_clock = false;          ///< measured computing time: differs from run to run
  int significant_bits = 53;        ///< of each value as written (53: the double itself; fewer: rounded)
  std::vector<std::string> labels;  ///< a text column's values, by code (grows as chunks are read)
};

struct LogSchema {
  std::uint32_t version = 0;
  std::vector<std::pair<std::string, std::string>> metadata;
  std::vector<LogColumn> columns;
  /// Index of the column called `name`, or −1.
  int find(const std::string& name) const;
  /// The value of metadata `key`, or empty.
  std::string meta(const std::string& key) const;
};

/// Rows × columns, column-major: value(r, c) = values[c · rows + r]. A text column holds its label's code.
struct LogRows {
  std::size_t rows = 0;
  std::vector<double> values;
  double value(std::size_t row, std::size_t column) const { return values[column * rows + row]; }
};

class LogReader {
 public:
  /// Opens `path` and reads its schema. Throws LogError naming the file when it is not a Stride log of a
  /// version this reader knows, or its schema is malformed (with the schema line).
  explicit LogReader(const std::filesystem::path& path);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  const LogSchema& schema() const { return schema_; }
  const std::filesystem::path& path() const { return path_; }

  /// The next complete chunk's rows into `out` (replacing what it held); false when the
  /// file has no complete chunk after the last one read (its end, or a chunk not fully written yet: call
  /// again later to follow a growing file). Throws LogError for a corrupt chunk (bad tag, a length or row
  /// count out of range, a zstd frame that does not decode or fails its checksum).
  bool readChunk(LogRows& out);
  /// Every remaining complete chunk appended to `out` (empty, or of the schema's width); returns the number
  /// of rows appended.
  std::size_t readAll(LogRows& out);

  /// Bytes read so far (the end of the last complete record).
  std::uint64_t offset() const { return offset_; }
  /// Bytes after offset() now in the file: the incomplete tail of a killed run (or one being written).
  std::uint64_t trailingBytes() const;
  /// Complete chunks read so far.
  std::size_t chunks() const { return chunks_; }

 private:
  [[noreturn]] void fail(const std::string& what) const;
  bool readRecord(char tag[4], std::vector<std::uint8_t>& payload);
  void parseSchema(const std::string& text);

  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;
  std::size_t chunks_ = 0;
  LogSchema schema_;
  std::vector<std::uint8_t> payload_;
  // A chunk's decompressed bytes: not zero-filled, so a frame that claims more than it holds costs no
  // memory (only what zstd writes is touched).
  std::unique_ptr<std::uint8_t[]> raw_;
  std::size_t raw_capacity_ = 0;
  std::vector<double> block_;
};

/// The whole file at once (the schema with every text label, and every complete chunk's rows).
struct LogFile {
  LogSchema schema;
  LogRows rows;
  std::size_t chunks = 0;
  std::uint64_t trailing_bytes = 0;  ///< an incomplete last chunk (a killed run), not read
  /// The column called `name`, one value per row. Throws std::out_of_range naming it when the log has none.
  std::vector<double> column(const std::string& name) const;
};
LogFile readLog(const std::filesystem::path& path);

}  // namespace stride::log
