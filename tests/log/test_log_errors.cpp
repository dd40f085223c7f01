// The log's failure paths: a file that is not a log, a version this reader does not know, a malformed
// schema, a damaged chunk (zstd's checksum), an unwritable path, names that would break the schema — each a
// clear error naming the file (and the byte), never a crash and never rows made up.
#include <stride/log/format.hpp>
#include <stride/log/reader.hpp>
#include <stride/log/writer.hpp>

#include <stride/testing/scratch_file.hpp>

#include <gtest/gtest.h>
#include <zstd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using stride::testing::scratchPath;
using stride::core::ColumnRegistry;
using stride::log::LogError;

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// A header record with `version` and `schema`.
std::string header(std::uint32_t version, const std::string& schema) {
  std::string s = "SLOG";
  auto u32 = [&s](std::uint32_t x) {
    for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>(x >> (8 * i)));
  };
  u32(static_cast<std::uint32_t>(4 + schema.size()));
  u32(version);
  return s + schema;
}

/// Expects reading `path` to throw a LogError whose message holds every one of `parts`.
void expectLogError(const fs::path& path, std::initializer_list<const char*> parts) {
  try {
    stride::log::readLog(path);
    FAIL() << path << " was read";
  } catch (const LogError& e) {
    for (const char* part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

fs::path smallLog(const std::string& name) {
  const fs::path path = scratchPath(name);
  double t = 0;
  ColumnRegistry reg;
  reg.add("time", "s", [&t] { return t; });
  stride::log::LogWriterOptions o;
  o.chunk_rows = 4;
  stride::log::LogWriter w(path, reg, o);
  for (int k = 0; k < 8; ++k, t += 0.01) w.writeRow();
  w.close();
  return path;
}

TEST(LogErrors, AFileThatIsNotALog) {
  const fs::path p = scratchPath("not_a_log.csv");
  writeBytes(p, "time,q_0\n0,1\n");
  expectLogError(p, {"not a Stride log"});
  writeBytes(p, "");
  expectLogError(p, {"not a Stride log"});
  EXPECT_THROW(stride::log::readLog(scratchPath("missing.stlog")), LogError);
}

TEST(LogErrors, AVersionThisReaderDoesNotKnow) {
  const fs::path p = scratchPath("version.stlog");
  writeBytes(p, header(99, "column\ttime\ttime\ts\tfixed\t0\t53\n"));
  expectLogError(p, {"version 99", "knows version 1"});
}

TEST(LogErrors, AMalformedSchemaNamesItsLine) {
  const fs::path p = scratchPath("schema.stlog");
  writeBytes(p, header(1, "meta\tscenario\tx\ncolumn\ttime\ttime\ts\tfixed\t0\t53\ncolumn\tq\tq\trad\tround\t0\t53\n"));
  expectLogError(p, {"schema line 3", "unknown format 'round'"});
  writeBytes(p, header(1, "column\ttime\ttime\ts\tfixed\t0\t53\ncolumn\ttime\ttime\ts\tfixed\t0\t53\n"));
  expectLogError(p, {"schema line 2", "appears twice"});
  writeBytes(p, header(1, "colum\ttime\ttime\ts\tfixed\t0\t53\n"));
  expectLogError(p, {"schema line 1", "expected 'meta"});
  writeBytes(p, header(1, "column\ttime\ttime\ts\tfixed\t0\t64\n"));
  expectLogError(p, {"schema line 1", "significant bits '64', expected 1 to 53"});
  writeBytes(p, header(1, "column\ttime\ttime\ts\tfixed\t0\n"));
  expectLogError(p, {"schema line 1", "expected 'meta"});
  writeBytes(p, header(1, "meta\tscenario\tx\n"));
  expectLogError(p, {"declares no column"});
}

TEST(LogErrors, ADamagedChunkFailsItsChecksumAndNamesItsByte) {
  const fs::path p = smallLog("damaged.stlog");
  std::string bytes = readBytes(p);
  stride::log::LogReader reader(p);
  const std::uint64_t first_chunk = reader.offset();
  bytes[bytes.size() - 6] ^= 0x5a;  // inside the second chunk's zstd frame
  writeBytes(p, bytes);
  stride::log::LogReader damaged(p);
  stride::log::LogRows rows;
  EXPECT_TRUE(damaged.readChunk(rows));  // the first chunk is intact
  EXPECT_EQ(rows.rows, 4u);
  try {
    damaged.readChunk(rows);
    FAIL() << "a damaged chunk was read";
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find("does not decompress"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("byte " + std::to_string(damaged.offset())), std::string::npos) << e.what();
  }
  EXPECT_GT(damaged.offset(), first_chunk);
}

TEST(LogErrors, AnImpossibleRecordLengthIsRefusedNotAllocated) {
  const fs::path p = smallLog("length.stlog");
  std::string bytes = readBytes(p);
  stride::log::LogReader reader(p);
  const auto at = static_cast<std::size_t>(reader.offset());
  bytes[at + 7] = static_cast<char>(0x7f);  // the first chunk's length: ~2 GiB
  writeBytes(p, bytes);
  const std::string byte = "byte " + std::to_string(at) + ": a record of";
  expectLogError(p, {byte.c_str(), "at most"});
}

TEST(LogErrors, AChunkClaimingMoreTextThanAReaderTakesIsRefusedBeforeItIsAllocated) {
  // A header of one numeric column, then a chunk of 1 row whose zstd frame holds 17 MiB (zeros: tiny once
  // compressed): more than its row and the text values a chunk may hold.
  const fs::path p = scratchPath("claims.stlog");
  std::string bytes = header(1, "column\tx\tx\t\tgeneral\t0\t53\n");
  const std::string raw(std::size_t{17} << 20, '\0');
  std::string frame(ZSTD_compressBound(raw.size()), '\0');
  frame.resize(ZSTD_compress(frame.data(), frame.size(), raw.data(), raw.size(), 1));
  const auto at = bytes.size();
  std::string chunk = "CHNK";
  for (std::uint32_t x : {static_cast<std::uint32_t>(4 + frame.size()), 1u})
    for (int i = 0; i < 4; ++i) chunk.push_back(static_cast<char>(x >> (8 * i)));
  writeBytes(p, bytes + chunk + frame);
  const std::string byte = "byte " + std::to_string(at) + ": a chunk of 1 rows claims";
  expectLogError(p, {byte.c_str(), "new text values"});
}

TEST(LogErrors, AWriterRefusesAChunkOfMoreTextThanAReaderTakes) {
  const std::string huge(stride::log::kMaxChunkTextBytes + 1, 'x');
  ColumnRegistry reg;
  reg.addText("status", [&huge] { return huge.c_str(); });
  stride::log::LogWriterOptions o;
  o.chunk_rows = 1;
  const fs::path p = scratchPath("huge_text.stlog");
  stride::log::LogWriter w(p, reg, o);
  w.writeRow();  // handed to the writer's thread, which refuses it
  try {
    w.flush();
    FAIL() << "a chunk of more text than a reader takes was written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("more than a reader takes"), std::string::npos) << e.what();
  }
  EXPECT_THROW(w.writeRow(), std::runtime_error);  // the writer stays failed: no chunk after a lost one
  EXPECT_EQ(stride::log::readLog(p).rows.rows, 0u);  // what is in the file still reads
}

TEST(LogErrors, AnUnwritablePathIsNamed) {
  double t = 0;
  ColumnRegistry reg;
  reg.add("time", "s", [&t] { return t; });
  const fs::path p = scratchPath("no_such_folder") / "log.stlog";
  try {
    stride::log::LogWriter w(p, reg);
    FAIL() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
  }
}

TEST(LogErrors, ANameWithATabWouldBreakTheSchemaAndIsRefused) {
  double t = 0;
  ColumnRegistry reg;
  reg.add("ti\tme", "s", [&t] { return t; });
  EXPECT_THROW(stride::log::LogWriter(scratchPath("tab.stlog"), reg), std::invalid_argument);
  ColumnRegistry ok;
  ok.add("time", "s", [&t] { return t; });
  stride::log::LogWriterOptions o;
  o.metadata = {{"scenario", "a\nb"}};
  EXPECT_THROW(stride::log::LogWriter(scratchPath("newline.stlog"), ok, o), std::invalid_argument);
  o.metadata.clear();
  o.chunk_rows = 0;
  EXPECT_THROW(stride::log::LogWriter(scratchPath("zero.stlog"), ok, o), std::invalid_argument);
  o.chunk_rows = 10;
  for (int bits : {0, 54}) {
    o.significant_bits = bits;
    EXPECT_THROW(stride::log::LogWriter(scratchPath("bits.stlog"), ok, o), std::invalid_argument) << bits;
  }
}

}  // namespace
