// Fuzz target: the per-cycle log file (stride/log/reader.hpp), whole and chunk by chunk. Contract: a LogError
// naming the file, or a schema and rows that hold together — rows × columns values, every text code a label
// of its column — and the same rows whether the file is read at once or chunk by chunk.
#include "fuzz_support.hpp"

#include <stride/log/reader.hpp>

#include <bit>
#include <cstdint>

namespace {

using stride::fuzz::require;

void checkTable(const stride::log::LogSchema& schema, const stride::log::LogRows& rows, const std::string& path) {
  require(rows.values.size() == rows.rows * schema.columns.size(), "rows × columns values", path);
  for (std::size_t c = 0; c < schema.columns.size(); ++c) {
    if (schema.columns[c].format != stride::core::ColumnFormat::Text) continue;
    for (std::size_t r = 0; r < rows.rows; ++r) {
      const double code = rows.value(r, c);
      require(code >= 0 && code < static_cast<double>(schema.columns[c].labels.size()), "a text code without its label",
              schema.columns[c].name);
    }
  }
}

/// The rows read chunk by chunk, concatenated column by column, equal the whole read's bit for bit.
void checkChunkByChunk(const std::string& path, const stride::log::LogFile& whole) {
  stride::log::LogReader reader(path);
  std::size_t row = 0;
  for (stride::log::LogRows chunk; reader.readChunk(chunk); row += chunk.rows)
    for (std::size_t c = 0; c < whole.schema.columns.size(); ++c)
      for (std::size_t r = 0; r < chunk.rows; ++r)
        require(std::bit_cast<std::uint64_t>(chunk.value(r, c)) == std::bit_cast<std::uint64_t>(whole.rows.value(row + r, c)),
                "a chunk read on its own differs from the whole read", path);
  require(row == whole.rows.rows && reader.chunks() == whole.chunks, "chunk by chunk reads other rows", path);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = stride::fuzz::writeScratch("log.stlog", stride::fuzz::text(data, size));
  try {
    const stride::log::LogFile log = stride::log::readLog(path);
    checkTable(log.schema, log.rows, path);
    checkChunkByChunk(path, log);
  } catch (const stride::log::LogError& e) {
    require(stride::fuzz::startsWith(e.what(), path), "the error does not name the file", e.what());
  } catch (const std::exception& e) {
    require(false, "an exception that is not a LogError", e.what());
  }
  return 0;
}
