#include <stride/log/format.hpp>
#include <stride/log/reader.hpp>

#include "codec.hpp"

#include <sys/stat.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <sstream>

namespace stride::log {
namespace {

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t tab = line.find('\t', start);
    fields.push_back(line.substr(start, tab - start));
    if (tab == std::string::npos) return fields;
    start = tab + 1;
  }
}

}  // namespace

int LogSchema::find(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i].name == name) return static_cast<int>(i);
  return -1;
}

std::string LogSchema::meta(const std::string& key) const {
  for (const auto& [k, v] : metadata)
    if (k == key) return v;
  return {};
}

LogReader::LogReader(const std::filesystem::path& path) : path_(path) {
  file_ = std::fopen(path_.c_str(), "rb");
  if (!file_) throw LogError("cannot read the log " + path_.string() + ": " + std::strerror(errno));
  try {
    char tag[4];
    if (!readRecord(tag, payload_)) fail("not a Stride log (no complete header record)");
    const std::uint64_t end = offset_;
    offset_ = 0;  // the header's errors are at its byte 0
    if (payload_.size() < 4) fail("the header record is shorter than its version");
    schema_.version = detail::readU32(payload_.data());
    if (schema_.version != kFormatVersion)
      fail("log format version " + std::to_string(schema_.version) + "; this reader knows version " +
           std::to_string(kFormatVersion));
    parseSchema(std::string(payload_.begin() + 4, payload_.end()));
    offset_ = end;
  } catch (...) {
    std::fclose(file_);
    file_ = nullptr;
    throw;
  }
}

LogReader::~LogReader() {
  if (file_) std::fclose(file_);
}

void LogReader::fail(const std::string& what) const {
  throw LogError(path_.string() + ": byte " + std::to_string(offset_) + ": " + what);
}

void LogReader::parseSchema(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto f = splitTabs(line);
    const std::string where = "schema line " + std::to_string(n) + ": ";
    if (f[0] == "meta" && f.size() == 3) {
      schema_.metadata.emplace_back(f[1], f[2]);
    } else if (f[0] == "column" && f.size() == 7) {
      const auto format = core::columnFormatFromString(f[4]);
      if (!format) fail(where + "column '" + f[1] + "': unknown format '" + f[4] + "' (general, fixed, integer, exact, text)");
      if (f[5] != "0" && f[5] != "1") fail(where + "column '" + f[1] + "': wall_clock is '" + f[5] + "', expected 0 or 1");
      if (f[1].empty()) fail(where + "a column without a name");
      if (schema_.find(f[1]) >= 0) fail(where + "column '" + f[1] + "' appears twice");
      int bits = 0;
      const auto [end, ec] = std::from_chars(f[6].data(), f[6].data() + f[6].size(), bits);
      if (ec != std::errc() || end != f[6].data() + f[6].size() || bits < 1 || bits > 53)
        fail(where + "column '" + f[1] + "': significant bits '" + f[6] + "', expected 1 to 53");
      schema_.columns.push_back({f[1], f[2], f[3], *format, f[5] == "1", bits, {}});
    } else {
      fail(where + "expected 'meta<TAB>key<TAB>value' or 'column<TAB>name<TAB>quantity<TAB>unit<TAB>format<TAB>wall_clock<TAB>bits', got '" +
           line.substr(0, 80) + "'");
    }
  }
  if (schema_.columns.empty()) fail("the schema declares no column");
}

bool LogReader::readRecord(char tag[4], std::vector<std::uint8_t>& payload) {
  std::uint8_t head[kRecordHeaderSize];
  std::clearerr(file_);  // a file being written may have grown since the last end of file
  if (std::fseek(file_, static_cast<long>(offset_), SEEK_SET) != 0) return false;
  if (std::fread(head, 1, kRecordHeaderSize, file_) != kRecordHeaderSize) return false;
  const std::uint32_t length = detail::readU32(head + 4);
  std::memcpy(tag, head, 4);
  if (offset_ == 0 && std::memcmp(tag, kHeaderTag.data(), 4) != 0) fail("not a Stride log (it does not begin with 'SLOG')");
  if (length > kMaxRecordLength) fail("a record of " + std::to_string(length) + " bytes (at most " + std::to_string(kMaxRecordLength) + ")");
  struct stat file;  // a record longer than what the file holds now is not complete yet: nothing to allocate
  if (::fstat(::fileno(file_), &file) != 0 || static_cast<std::uint64_t>(file.st_size) < offset_ + kRecordHeaderSize + length)
    return false;
  payload.resize(length);
  if (std::fread(payload.data(), 1, length, file_) != length) return false;
  offset_ += kRecordHeaderSize + length;
  return true;
}

bool LogReader::readChunk(LogRows& out) {
  const std::uint64_t start = offset_;
  char tag[4];
  if (!readRecord(tag, payload_)) return false;
  const std::size_t width = schema_.columns.size();
  auto corrupt = [&](const std::string& what) {
    offset_ = start;
    fail(what);
  };
  if (std::memcmp(tag, kChunkTag.data(), 4) != 0) corrupt("expected a chunk record 'CHNK', got '" + std::string(tag, 4) + "'");
  if (payload_.size() < 4) corrupt("a chunk record shorter than its row count");
  const std::size_t rows = detail::readU32(payload_.data());
  const unsigned long long content = ZSTD_getFrameContentSize(payload_.data() + 4, payload_.size() - 4);
  if (content == ZSTD_CONTENTSIZE_ERROR || content == ZSTD_CONTENTSIZE_UNKNOWN || content > kMaxRecordLength)
    corrupt("the chunk's zstd frame has no valid content size");
  if (rows == 0 || content < 4 + rows * width * 8) corrupt("a chunk of " + std::to_string(rows) + " rows holds only " + std::to_string(content) + " bytes");
  if (content > 4 + rows * width * 8 + kMaxChunkTextBytes)
    corrupt("a chunk of " + std::to_string(rows) + " rows claims " + std::to_string(content) + " bytes (at most " +
            std::to_string(kMaxChunkTextBytes) + " of them new text values)");
  if (raw_capacity_ < content) {
    raw_.reset(new std::uint8_t[content]);
    raw_capacity_ = content;
  }
  const std::size_t got = ZSTD_decompress(raw_.get(), content, payload_.data() + 4, payload_.size() - 4);
  if (ZSTD_isError(got) || got != content) corrupt(std::string("the chunk does not decompress: ") + (ZSTD_isError(got) ? ZSTD_getErrorName(got) : "short"));

  // The text values first taken in this chunk, then the block.
  const std::uint8_t* p = raw_.get();
  const std::uint8_t* end = raw_.get() + content - rows * width * 8;
  const std::uint32_t additions = detail::readU32(p);
  p += 4;
  std::vector<std::pair<std::size_t, std::string>> labels;
  std::vector<std::size_t> known(width);  // per column: the labels known once this chunk's are added
  for (std::size_t c = 0; c < width; ++c) known[c] = schema_.columns[c].labels.size();
  for (std::uint32_t i = 0; i < additions; ++i) {
    if (end - p < 12) corrupt("the chunk's text values run past its header");
    const std::uint32_t column = detail::readU32(p), code = detail::readU32(p + 4), length = detail::readU32(p + 8);
    p += 12;
    if (static_cast<std::size_t>(end - p) < length) corrupt("the chunk's text values run past its header");
    if (column >= width || schema_.columns[column].format != core::ColumnFormat::Text)
      corrupt("a text value for column " + std::to_string(column) + ", which is not a text column");
    if (code != known[column])
      corrupt("text value code " + std::to_string(code) + " of column '" + schema_.columns[column].name + "' out of order");
    ++known[column];
    labels.emplace_back(column, std::string(reinterpret_cast<const char*>(p), length));
    p += length;
  }
  if (p != end) corrupt("the chunk holds " + std::to_string(end - p) + " bytes more than its rows");
  block_.resize(rows * width);
  detail::decodeBlock(std::span<const std::uint8_t>(end, rows * width * 8), rows, width, block_);
  for (std::size_t c = 0; c < width; ++c) {
    if (schema_.columns[c].format != core::ColumnFormat::Text) continue;
    for (std::size_t r = 0; r < rows; ++r) {
      const double code = block_[c * rows + r];
      if (!(code >= 0 && code < static_cast<double>(known[c])) || code != static_cast<double>(static_cast<std::size_t>(code)))
        corrupt("column '" + schema_.columns[c].name + "' holds text code " + std::to_string(code) + " of " + std::to_string(known[c]));
    }
  }
  for (auto& [column, text] : labels) schema_.columns[column].labels.push_back(std::move(text));

  out.rows = rows;
  out.values.swap(block_);
  ++chunks_;
  return true;
}

std::size_t LogReader::readAll(LogRows& out) {
  const std::size_t width = schema_.columns.size();
  if (out.values.size() != out.rows * width) throw std::invalid_argument("readAll: a table of another width");
  std::vector<LogRows> chunks;
  for (LogRows chunk; readChunk(chunk);) chunks.push_back(std::move(chunk));
  std::size_t added = 0;
  for (const auto& chunk : chunks) added += chunk.rows;
  // Column-major over all rows: each column's run is the old rows, then every chunk's.
  std::vector<double> merged((out.rows + added) * width);
  const std::size_t total = out.rows + added;
  for (std::size_t c = 0; c < width; ++c) {
    auto to = merged.begin() + static_cast<long>(c * total);
    to = std::copy_n(out.values.begin() + static_cast<long>(c * out.rows), out.rows, to);
    for (const auto& chunk : chunks) to = std::copy_n(chunk.values.begin() + static_cast<long>(c * chunk.rows), chunk.rows, to);
  }
  out.values = std::move(merged);
  out.rows = total;
  return added;
}

std::uint64_t LogReader::trailingBytes() const {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path_, ec);
  return ec || size < offset_ ? 0 : size - offset_;
}

std::vector<double> LogFile::column(const std::string& name) const {
  const int c = schema.find(name);
  if (c < 0) throw std::out_of_range("the log has no column '" + name + "'");
  const auto first = rows.values.begin() + static_cast<long>(static_cast<std::size_t>(c) * rows.rows);
  return {first, first + static_cast<long>(rows.rows)};
}

LogFile readLog(const std::filesystem::path& path) {
  LogReader reader(path);
  LogFile f;
  reader.readAll(f.rows);
  f.schema = reader.schema();
  f.chunks = reader.chunks();
  f.trailing_bytes = reader.trailingBytes();
  return f;
}

}  // namespace stride::log
