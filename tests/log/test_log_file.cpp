// The log file round trip: every value back bit for bit (NaN payloads, ±∞, −0, subnormals), text columns
// by their labels, chunks of any length; a file cut anywhere reads up to its last complete chunk; a reader
// follows a file as it grows; a row allocates nothing once the text values have been seen.
#include <stride/log/format.hpp>
#include <stride/log/reader.hpp>
#include <stride/log/writer.hpp>

#include <stride/testing/allocation_counter.hpp>
#include <stride/testing/scratch_file.hpp>

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

namespace {

namespace fs = std::filesystem;
using stride::testing::scratchPath;
using stride::core::ColumnFormat;
using stride::core::ColumnRegistry;
using stride::core::ColumnSpec;
using stride::log::LogReader;
using stride::log::LogRows;
using stride::log::LogWriter;
using stride::log::LogWriterOptions;

/// A run's quantities: time, a 3-vector of awkward values, a flag, an exact value and a status text; row k
/// is a function of k alone, so a reader can check every cell.
struct Source {
  long k = 0;
  double time() const { return 0.005 * static_cast<double>(k); }
  void vector(std::span<double> out) const {
    static const double awkward[] = {std::numeric_limits<double>::quiet_NaN(), std::bit_cast<double>(0x7ff8dead00000001ull),
                                     std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                                     -0.0, std::numeric_limits<double>::denorm_min(), 1e308};
    out[0] = std::sin(0.01 * static_cast<double>(k));
    out[1] = awkward[k % 7];
    out[2] = static_cast<double>(k) * 1e-3 + 1.0 / 3.0;
  }
  double flag() const { return static_cast<double>(k % 3 == 0); }
  const char* status() const {
    static const char* texts[] = {"Solved", "Degraded", "Solved", "Fallback: a longer text than a short string"};
    return texts[(k / 5) % 4];
  }
};

void declare(ColumnRegistry& reg, const Source& s) {
  reg.add("time", "s", [&s] { return s.time(); }, ColumnFormat::Fixed);
  reg.add(ColumnSpec{"x", "m", {"x_a", "x_b", "x_c"}}, [&s](std::span<double> out) { s.vector(out); });
  reg.add("flag", "", [&s] { return s.flag(); }, ColumnFormat::Integer);
  reg.add("exact", "rad", [&s] { return std::exp(-0.001 * static_cast<double>(s.k)); }, ColumnFormat::Exact);
  reg.addText("status", [&s] { return s.status(); });
}

/// Writes `rows` rows with `chunk_rows` per chunk.
fs::path writeLog(const std::string& name, long rows, int chunk_rows) {
  const fs::path path = scratchPath(name);
  Source s;
  ColumnRegistry reg;
  declare(reg, s);
  LogWriterOptions o;
  o.chunk_rows = chunk_rows;
  o.metadata = {{"scenario", "test"}, {"control_period_s", "0.005"}};
  LogWriter w(path, reg, o);
  for (; s.k < rows; ++s.k) w.writeRow();
  w.close();
  return path;
}

/// Expects row r of `rows` (columns as declare) to be the Source's row `first + r`, bit for bit.
void expectRows(const LogRows& rows, const stride::log::LogSchema& schema, long first) {
  ASSERT_EQ(schema.columns.size(), 7u);
  for (std::size_t r = 0; r < rows.rows; ++r) {
    Source s;
    s.k = first + static_cast<long>(r);
    double v[3];
    s.vector(v);
    const double expected[] = {s.time(), v[0], v[1], v[2], s.flag(), std::exp(-0.001 * static_cast<double>(s.k))};
    for (std::size_t c = 0; c < 6; ++c)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(rows.value(r, c)), std::bit_cast<std::uint64_t>(expected[c]))
          << "row " << s.k << ", column " << schema.columns[c].name;
    const auto code = static_cast<std::size_t>(rows.value(r, 6));
    ASSERT_LT(code, schema.columns[6].labels.size());
    ASSERT_EQ(schema.columns[6].labels[code], s.status()) << "row " << s.k;
  }
}

TEST(LogFile, EveryValueReadsBackBitForBitWithItsSchema) {
  const fs::path path = writeLog("round_trip.stlog", 53, 10);  // five chunks of 10, one of 3
  const stride::log::LogFile log = stride::log::readLog(path);
  EXPECT_EQ(log.rows.rows, 53u);
  EXPECT_EQ(log.chunks, 6u);
  EXPECT_EQ(log.trailing_bytes, 0u);
  EXPECT_EQ(log.schema.version, stride::log::kFormatVersion);
  EXPECT_EQ(log.schema.meta("scenario"), "test");
  EXPECT_EQ(log.schema.meta("control_period_s"), "0.005");
  const auto& c = log.schema.columns;
  ASSERT_EQ(c.size(), 7u);
  EXPECT_EQ(c[1].name, "x_a");
  EXPECT_EQ(c[1].quantity, "x");
  EXPECT_EQ(c[1].unit, "m");
  EXPECT_EQ(c[0].format, ColumnFormat::Fixed);
  EXPECT_EQ(c[4].format, ColumnFormat::Integer);
  EXPECT_EQ(c[5].format, ColumnFormat::Exact);
  EXPECT_EQ(c[6].format, ColumnFormat::Text);
  // Labels in the order first seen; the long one beyond the small-string buffer.
  EXPECT_EQ(c[6].labels, (std::vector<std::string>{"Solved", "Degraded", "Fallback: a longer text than a short string"}));
  expectRows(log.rows, log.schema, 0);
  EXPECT_EQ(log.column("flag").size(), 53u);
  EXPECT_THROW(log.column("nope"), std::out_of_range);
}

TEST(LogFile, ChunksOfOneRowAndAnEmptyLog) {
  const stride::log::LogFile one = stride::log::readLog(writeLog("one_row_chunks.stlog", 4, 1));
  EXPECT_EQ(one.chunks, 4u);
  expectRows(one.rows, one.schema, 0);
  const stride::log::LogFile empty = stride::log::readLog(writeLog("empty.stlog", 0, 10));
  EXPECT_EQ(empty.rows.rows, 0u);
  EXPECT_EQ(empty.chunks, 0u);
  EXPECT_EQ(empty.schema.columns.size(), 7u);
}

TEST(LogFile, HeldAndSlowlyChangingSignalsCompress) {
  // What most columns of a run are: values held for many cycles (targets, flags, NaN columns of a term
  // without rows) and smooth ones. 1 000 rows × 20 columns are 160 000 bytes of doubles: the held ones fold
  // to almost nothing, the smooth ones keep their changing low bytes.
  const fs::path path = scratchPath("compress.stlog");
  long k = 0;
  ColumnRegistry reg;
  reg.add(ColumnSpec{"held", "", ColumnRegistry::indexed("held", 10)}, [](std::span<double> out) {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = i % 2 ? std::nan("") : 0.1 * static_cast<double>(i);
  });
  reg.add(ColumnSpec{"steps", "", ColumnRegistry::indexed("steps", 5)}, [&k](std::span<double> out) {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::floor(static_cast<double>(k) / 100.0) * 0.37 + static_cast<double>(i);
  });
  reg.add(ColumnSpec{"smooth", "", ColumnRegistry::indexed("smooth", 5)}, [&k](std::span<double> out) {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::sin(1e-3 * static_cast<double>(k) + static_cast<double>(i));
  });
  LogWriterOptions o;
  o.chunk_rows = 100;
  {
    LogWriter w(path, reg, o);
    for (; k < 1000; ++k) w.writeRow();
  }
  // The smooth columns alone are 40 000 bytes raw; 6 of their 8 bytes change from row to row.
  EXPECT_LT(fs::file_size(path), 160000u / 4);
  EXPECT_EQ(stride::log::readLog(path).rows.rows, 1000u);  // the destructor wrote the rows
}

/// x rounded to `bits` significant bits, half away from zero: the closed form on frexp's mantissa.
double roundedTo(double x, int bits) {
  int e = 0;
  const double m = std::frexp(x, &e);  // |m| in [0.5, 1)
  return std::ldexp(std::round(std::ldexp(m, bits)), e - bits);
}

TEST(LogFile, GeneralColumnsKeepTheSignificantBitsAskedForAndTheOthersEveryBit) {
  const fs::path path = scratchPath("bits.stlog");
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  double x = 0;
  ColumnRegistry reg;
  reg.add("g", "", [&x] { return x; });
  reg.add("e", "", [&x] { return x; }, ColumnFormat::Exact);
  reg.add("f", "", [&x] { return x; }, ColumnFormat::Fixed);
  LogWriterOptions o;
  o.significant_bits = 24;
  std::vector<double> written;
  {
    LogWriter w(path, reg, o);
    // Edge cases first: a carry into the exponent, ties, the largest finite value, zeros, NaN, ±∞.
    for (double v : {1.0 - std::ldexp(1.0, -30), 1.0 + std::ldexp(1.0, -24), -(1.0 + 3 * std::ldexp(1.0, -25)),
                     std::numeric_limits<double>::max(), 0.0, -0.0, std::nan(""), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity(), 0.1, 1e-300})
      written.push_back(v);
    for (int i = 0; i < 2000; ++i) written.push_back(std::ldexp(mantissa(random), exponent(random)));
    for (double v : written) {
      x = v;
      w.writeRow();
    }
  }
  const stride::log::LogFile log = stride::log::readLog(path);
  EXPECT_EQ(log.schema.columns[0].significant_bits, 24);
  EXPECT_EQ(log.schema.columns[1].significant_bits, 53);
  EXPECT_EQ(log.schema.columns[2].significant_bits, 53);
  const auto g = log.column("g"), e = log.column("e"), f = log.column("f");
  ASSERT_EQ(g.size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    const double v = written[i];
    EXPECT_EQ(std::bit_cast<std::uint64_t>(e[i]), std::bit_cast<std::uint64_t>(v)) << i;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(f[i]), std::bit_cast<std::uint64_t>(v)) << i;
    if (!std::isfinite(v) || !std::isfinite(roundedTo(v, 24)))
      EXPECT_EQ(std::bit_cast<std::uint64_t>(g[i]), std::bit_cast<std::uint64_t>(v)) << i;  // kept as it is
    else
      EXPECT_EQ(g[i], roundedTo(v, 24)) << i << ": " << v;
  }
  EXPECT_EQ(g[0], 1.0);  // 1 − 2⁻³⁰ carries into the exponent
  EXPECT_EQ(std::signbit(g[5]), true);  // −0 stays −0
}

TEST(LogFile, AFileCutAnywhereReadsUpToItsLastCompleteChunk) {
  const fs::path whole = writeLog("whole.stlog", 30, 10);
  std::ifstream in(whole, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Where each record ends, from the whole file's own reader.
  std::vector<std::uint64_t> ends;
  {
    LogReader reader(whole);
    ends.push_back(reader.offset());
    for (LogRows chunk; reader.readChunk(chunk);) ends.push_back(reader.offset());
  }
  ASSERT_EQ(ends.size(), 4u);
  ASSERT_EQ(ends.back(), bytes.size());
  const fs::path cut = scratchPath("cut.stlog");
  for (std::size_t size = ends[0]; size <= bytes.size(); ++size) {
    std::ofstream(cut, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(size));
    const stride::log::LogFile log = stride::log::readLog(cut);
    std::size_t complete = 0;
    while (complete + 1 < ends.size() && ends[complete + 1] <= size) ++complete;
    ASSERT_EQ(log.chunks, complete) << "cut at byte " << size;
    ASSERT_EQ(log.rows.rows, 10 * complete) << "cut at byte " << size;
    ASSERT_EQ(log.trailing_bytes, size - ends[complete]) << "cut at byte " << size;
    expectRows(log.rows, log.schema, 0);
  }
}

TEST(LogFile, AReaderFollowsAFileAsItIsWritten) {
  const fs::path path = scratchPath("growing.stlog");
  Source s;
  ColumnRegistry reg;
  declare(reg, s);
  LogWriterOptions o;
  o.chunk_rows = 8;
  LogWriter w(path, reg, o);
  LogReader reader(path);
  LogRows chunk;
  EXPECT_FALSE(reader.readChunk(chunk));  // nothing written yet
  long read = 0;
  for (int round = 0; round < 5; ++round) {
    for (int i = 0; i < 8 + round; ++i, ++s.k) w.writeRow();
    w.flush();  // the full chunk, and the round's extra rows as a short one
    long got = 0;
    while (reader.readChunk(chunk)) {
      expectRows(chunk, reader.schema(), read + got);
      got += static_cast<long>(chunk.rows);
    }
    EXPECT_EQ(got, 8 + round) << "round " << round;
    read += got;
  }
  w.close();
  EXPECT_FALSE(reader.readChunk(chunk));
  EXPECT_EQ(reader.trailingBytes(), 0u);
}

TEST(LogFile, ARowAllocatesNothingOnceTheTextValuesAreKnown) {
  const fs::path path = scratchPath("allocations.stlog");
  Source s;
  ColumnRegistry reg;
  declare(reg, s);
  LogWriterOptions o;
  o.chunk_rows = 20;
  LogWriter w(path, reg, o);
  for (; s.k < 60; ++s.k) w.writeRow();  // every status value seen; zstd's context sized by its first chunks
  w.flush();
  long allocations = 0;
  {
    stride::testing::AllocationCounter counter;
    for (; s.k < 600; ++s.k) w.writeRow();  // 27 full chunks handed to the writer's thread and written
    w.flush();
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  w.close();
  EXPECT_EQ(stride::log::readLog(path).rows.rows, 600u);
}

}  // namespace
