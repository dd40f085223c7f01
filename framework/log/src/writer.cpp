#include <stride/log/format.hpp>
#include <stride/log/writer.hpp>

#include "codec.hpp"

#include <spdlog/spdlog.h>
#include <zstd.h>

#include <cstring>
#include <stdexcept>

namespace stride::log {
namespace {

void checkField(const std::string& text, const char* what) {
  if (text.find_first_of("\t\r\n") != std::string::npos)
    throw std::invalid_argument(std::string("log ") + what + " '" + text + "' holds a tab or a line break");
}

/// The significant bits a column keeps: `bits` for a general one, all of them otherwise.
int keptBits(core::ColumnFormat format, int bits) { return format == core::ColumnFormat::General ? bits : 53; }

std::string schemaText(const core::ColumnRegistry& columns, const LogWriterOptions& options) {
  std::string s;
  for (const auto& [key, value] : options.metadata) {
    checkField(key, "metadata key");
    checkField(value, "metadata value");
    s += "meta\t" + key + "\t" + value + "\n";
  }
  for (const auto& spec : columns.specs()) {
    checkField(spec.name, "quantity");
    checkField(spec.unit, "unit");
    for (const auto& c : spec.columns) {
      checkField(c, "column");
      s += "column\t" + c + "\t" + spec.name + "\t" + spec.unit + "\t" + core::toString(spec.format) + "\t" +
           (spec.wall_clock ? "1" : "0") + "\t" + std::to_string(keptBits(spec.format, options.significant_bits)) + "\n";
    }
  }
  return s;
}

}  // namespace

LogWriter::LogWriter(const std::filesystem::path& path, core::ColumnRegistry& columns, LogWriterOptions options)
    : path_(path), columns_(columns), chunk_rows_(options.chunk_rows), level_(options.compression_level) {
  if (chunk_rows_ < 1) throw std::invalid_argument("log chunk_rows must be at least 1, got " + std::to_string(chunk_rows_));
  if (options.significant_bits < 1 || options.significant_bits > 53)
    throw std::invalid_argument("log significant_bits must be 1 to 53, got " + std::to_string(options.significant_bits));
  const std::string schema = schemaText(columns, options);
  columns_.fix();
  width_ = static_cast<std::size_t>(columns_.columnCount());
  for (std::size_t q = 0; q < columns_.specs().size(); ++q) {
    const auto& spec = columns_.specs()[q];
    if (spec.format == core::ColumnFormat::Text) texts_.push_back({q, columns_.firstColumn(q), {}});
    if (keptBits(spec.format, options.significant_bits) < 53)
      for (std::size_t c = 0; c < spec.columns.size(); ++c) rounded_.push_back(columns_.firstColumn(q) + c);
  }
  significant_bits_ = options.significant_bits;
  for (auto& texts : texts_) texts.values.reserve(16);
  for (auto& chunk : chunks_) {
    chunk.values.assign(width_ * static_cast<std::size_t>(chunk_rows_), 0.0);
    chunk.additions.reserve(16);
  }
  const std::size_t block = width_ * static_cast<std::size_t>(chunk_rows_) * 8;
  raw_.reserve(4 + block + 1024);
  compressed_.resize(4 + ZSTD_compressBound(block + 1024));
  auto* cctx = ZSTD_createCCtx();
  zstd_ = cctx;
  if (!cctx) throw std::runtime_error("log " + path_.string() + ": cannot create a zstd context");
  ZSTD_CCtx_setParameter(cctx, ZSTD_c_compressionLevel, level_);
  ZSTD_CCtx_setParameter(cctx, ZSTD_c_checksumFlag, 1);

  file_ = std::fopen(path_.c_str(), "wb");
  if (!file_) {
    ZSTD_freeCCtx(cctx);
    throw std::runtime_error("cannot write the log " + path_.string() + ": " + std::strerror(errno));
  }
  std::vector<std::uint8_t> header(kRecordHeaderSize + 4 + schema.size());
  std::memcpy(header.data(), kHeaderTag.data(), 4);
  detail::writeU32(header.data() + 4, static_cast<std::uint32_t>(4 + schema.size()));
  detail::writeU32(header.data() + 8, kFormatVersion);
  std::memcpy(header.data() + 12, schema.data(), schema.size());
  if (std::fwrite(header.data(), 1, header.size(), file_) != header.size() || std::fflush(file_) != 0) {
    std::fclose(file_);
    ZSTD_freeCCtx(cctx);
    throw std::runtime_error("cannot write the log " + path_.string() + ": " + std::strerror(errno));
  }
  thread_ = std::thread(&LogWriter::run, this);
}

LogWriter::~LogWriter() {
  try {
    close();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
  }
  if (thread_.joinable()) {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
  if (file_) std::fclose(file_);
  ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(zstd_));
}

double LogWriter::textCode(TextColumn& t, Chunk& chunk) {
  const char* text = columns_.text(t.quantity);
  for (std::size_t i = 0; i < t.values.size(); ++i)
    if (t.values[i] == text) return static_cast<double>(i);
  const auto code = static_cast<std::uint32_t>(t.values.size());
  t.values.emplace_back(text);
  chunk.additions.push_back({static_cast<std::uint32_t>(t.column), code, t.values.back()});
  return code;
}

void LogWriter::writeRow() {
  throwIfFailed();
  if (!file_) throw std::logic_error("log " + path_.string() + " is closed");
  columns_.sample();
  Chunk& chunk = chunks_[filling_];
  const auto r = static_cast<std::size_t>(chunk.rows), n = static_cast<std::size_t>(chunk_rows_);
  const std::span<const double> row = columns_.row();
  for (std::size_t c = 0; c < width_; ++c) chunk.values[c * n + r] = row[c];
  for (std::size_t c : rounded_) chunk.values[c * n + r] = detail::roundToSignificantBits(row[c], significant_bits_);
  for (auto& t : texts_) chunk.values[t.column * n + r] = textCode(t, chunk);
  ++rows_;
  if (++chunk.rows == chunk_rows_) handOver();
}

void LogWriter::handOver() {
  waitIdle();
  {
    std::lock_guard lock(mutex_);
    pending_ = true;
    filling_ = 1 - filling_;
  }
  changed_.notify_all();
}

void LogWriter::waitIdle() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !pending_; });
}

void LogWriter::flush() {
  throwIfFailed();
  if (file_ && chunks_[filling_].rows > 0) handOver();
  waitIdle();
  throwIfFailed();
}

void LogWriter::close() {
  if (!file_) return;
  flush();
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) throw std::runtime_error("cannot close the log " + path_.string() + ": " + std::strerror(errno));
}

void LogWriter::throwIfFailed() {
  std::lock_guard lock(mutex_);
  if (!error_.empty()) throw std::runtime_error(error_);
}

void LogWriter::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return pending_ || stopping_; });
    if (!pending_) return;  // stopping with nothing left
    Chunk& chunk = chunks_[1 - filling_];
    lock.unlock();
    std::string error;
    try {
      writeChunk(chunk);
    } catch (const std::exception& e) {
      error = e.what();
    }
    chunk.rows = 0;
    chunk.additions.clear();
    lock.lock();
    if (!error.empty() && error_.empty()) error_ = error;
    pending_ = false;
    changed_.notify_all();
  }
}

void LogWriter::writeChunk(const Chunk& chunk) {
  const auto rows = static_cast<std::size_t>(chunk.rows);
  std::size_t additions = 4;
  for (const auto& a : chunk.additions) additions += 12 + a.text.size();
  if (additions > kMaxChunkTextBytes)
    throw std::runtime_error("log " + path_.string() + ": the chunk's new text values take " + std::to_string(additions) +
                             " bytes, more than a reader takes (" + std::to_string(kMaxChunkTextBytes) + ")");
  raw_.resize(additions + rows * width_ * 8);
  std::uint8_t* p = raw_.data();
  detail::writeU32(p, static_cast<std::uint32_t>(chunk.additions.size()));
  p += 4;
  for (const auto& a : chunk.additions) {
    detail::writeU32(p, a.column);
    detail::writeU32(p + 4, a.code);
    detail::writeU32(p + 8, static_cast<std::uint32_t>(a.text.size()));
    std::memcpy(p + 12, a.text.data(), a.text.size());
    p += 12 + a.text.size();
  }
  // The chunk's columns are `chunk_rows_` apart; a shorter chunk is packed to `rows` first.
  const std::span<std::uint8_t> block(raw_.data() + additions, rows * width_ * 8);
  if (rows == static_cast<std::size_t>(chunk_rows_)) {
    detail::encodeBlock(chunk.values, rows, width_, block);
  } else {
    std::vector<double> packed(rows * width_);
    for (std::size_t c = 0; c < width_; ++c)
      std::copy_n(chunk.values.begin() + static_cast<long>(c * static_cast<std::size_t>(chunk_rows_)), rows,
                  packed.begin() + static_cast<long>(c * rows));
    detail::encodeBlock(packed, rows, width_, block);
  }
  const std::size_t bound = ZSTD_compressBound(raw_.size());
  if (compressed_.size() < kRecordHeaderSize + 4 + bound) compressed_.resize(kRecordHeaderSize + 4 + bound);
  const std::size_t size = ZSTD_compress2(static_cast<ZSTD_CCtx*>(zstd_), compressed_.data() + kRecordHeaderSize + 4,
                                          bound, raw_.data(), raw_.size());
  if (ZSTD_isError(size)) throw std::runtime_error("log " + path_.string() + ": zstd: " + ZSTD_getErrorName(size));
  std::memcpy(compressed_.data(), kChunkTag.data(), 4);
  detail::writeU32(compressed_.data() + 4, static_cast<std::uint32_t>(4 + size));
  detail::writeU32(compressed_.data() + 8, static_cast<std::uint32_t>(rows));
  const std::size_t total = kRecordHeaderSize + 4 + size;
  if (std::fwrite(compressed_.data(), 1, total, file_) != total || std::fflush(file_) != 0)
    throw std::runtime_error("cannot write the log " + path_.string() + ": " + std::strerror(errno) +
                             " (the file holds the rows before this chunk)");
}

}  // namespace stride::log
