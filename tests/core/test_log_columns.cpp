// The column registry: header and rows written from the same entries, sizes, units, formats, a name
// declared twice refused, signals registered like any quantity (their columns named after their elements'
// labels), no allocation per row.
#include <stride/core/csv_logger.hpp>
#include <stride/core/log_columns.hpp>
#include <stride/testing/allocation_counter.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

using namespace stride::core;

namespace {

/// Everything written to a temporary FILE.
struct Capture {
  std::FILE* f = std::tmpfile();
  ~Capture() { std::fclose(f); }
  std::string text() {
    std::fflush(f);
    std::string s(static_cast<std::size_t>(std::ftell(f)), '\0');
    std::rewind(f);
    const std::size_t n = std::fread(s.data(), 1, s.size(), f);
    s.resize(n);
    return s;
  }
};

/// The text of a file (empty when it cannot be read).
std::string fileText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST(ColumnRegistry, HeaderAndRowComeFromTheSameEntries) {
  double t = 0.25;
  Eigen::Vector3d com(1, 2, 3);
  int contact = 1;
  ColumnRegistry log;
  log.add("time", "s", [&] { return t; }, ColumnFormat::Fixed);
  log.add(ColumnSpec{"com", "m", ColumnRegistry::suffixed("com", {"x", "y", "z"})},
          [&](std::span<double> out) { for (std::size_t i = 0; i < out.size(); ++i) out[i] = com[static_cast<int>(i)]; });
  log.add("contact", "", [&] { return static_cast<double>(contact); }, ColumnFormat::Integer);
  log.addText("status", [] { return "Solved"; });
  log.add(ColumnSpec{"ms", "ms", {"ms_total"}, ColumnFormat::Fixed, true}, [](std::span<double> out) { out[0] = 0.5; });
  EXPECT_EQ(log.columnCount(), 7);
  ASSERT_EQ(log.specs().size(), 5u);
  EXPECT_EQ(log.specs()[1].unit, "m");
  EXPECT_EQ(log.specs()[1].columns.size(), 3u);
  EXPECT_TRUE(log.specs()[4].wall_clock);

  Capture c;
  log.writeHeader(c.f);
  log.writeRow(c.f);
  com.x() = std::numeric_limits<double>::quiet_NaN();
  t = 0.5;
  contact = 0;
  log.writeRow(c.f);
  EXPECT_EQ(c.text(),
            "time,com_x,com_y,com_z,contact,status,ms_total\n"
            "0.250000,1,2,3,1,Solved,0.500000\n"
            "0.500000,nan,2,3,0,Solved,0.500000\n");

  Capture units;
  log.writeUnits(units.f);
  EXPECT_EQ(units.text().substr(0, 58), "column,quantity,unit,wall_clock\ntime,time,s,0\ncom_x,com,m,");
}

TEST(ColumnRegistry, RefusesANameOrAColumnDeclaredTwice) {
  ColumnRegistry log;
  log.add("com_x", "m", [] { return 0.0; });
  try {
    log.add("com_x", "m", [] { return 1.0; });
    FAIL() << "a quantity declared twice was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'com_x' is declared twice"), std::string::npos) << e.what();
  }
  // Another quantity whose columns would repeat one: refused as well, naming both.
  try {
    log.add(ColumnSpec{"com", "m", ColumnRegistry::suffixed("com", {"x", "y"})}, [](std::span<double>) {});
    FAIL() << "a repeated column was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'com_x' of 'com' is already a column of 'com_x'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(log.columnCount(), 1);
}

TEST(ColumnRegistry, TheShapeIsFixedOnceTheHeaderIsWritten) {
  ColumnRegistry log;
  log.add("a", "", [] { return 1.0; });
  Capture c;
  log.writeHeader(c.f);
  EXPECT_TRUE(log.headerWritten());
  EXPECT_THROW(log.add("b", "", [] { return 2.0; }), std::logic_error);
}

TEST(ColumnRegistry, ASignalIsAnEntryWithNaNBeyondItsSize) {
  NamedVector s;
  s.owner = "hand";
  s.name = "error";
  s.unit = "m";
  s.data = Eigen::VectorXd::Constant(3, 7.0);
  s.size = 3;
  ColumnRegistry log;
  addSignal(log, s, ColumnRegistry::indexed("hand.error", 3));
  EXPECT_EQ(log.specs()[0].name, "hand.error");
  EXPECT_EQ(log.specs()[0].unit, "m");
  Capture c;
  log.writeHeader(c.f);
  log.writeRow(c.f);
  s.size = 1;
  log.writeRow(c.f);
  EXPECT_EQ(c.text(), "hand.error_0,hand.error_1,hand.error_2\n7,7,7\n7,nan,nan\n");
}

TEST(ColumnRegistry, ASignalThatNamesItsElementsNamesItsColumnsAfterThem) {
  NamedVector s;
  s.owner = "avoid";
  s.name = "zone";
  s.data = Eigen::VectorXd::Zero(2);
  s.size = 2;
  SignalHandle handle(&s);
  EXPECT_THROW(handle.setLabels({"margin"}), std::invalid_argument);  // one label per element
  EXPECT_EQ(elementNames(s), (std::vector<std::string>{"0", "1"}));
  handle.setLabels({"margin", "influence"});
  EXPECT_EQ(ColumnRegistry::suffixed("avoid.zone", elementNames(s)),
            (std::vector<std::string>{"avoid.zone_margin", "avoid.zone_influence"}));
  const std::string path = ::testing::TempDir() + "/stride_csv_logger_labels.csv";
  {
    CsvLogger log(path);
    log.declare(0, s);
    log.beginCycle(0.0);
    log.record(0, Eigen::Vector2d(0.25, 0.5));
    log.endCycle();
  }
  EXPECT_EQ(fileText(path), "time,avoid.zone[margin],avoid.zone[influence]\n0,0.25,0.5\n");
}

TEST(ColumnRegistry, WritingARowDoesNotAllocate) {
  Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(40, 0.0, 1.0);
  ColumnRegistry log;
  log.add("time", "s", [] { return 1.5; }, ColumnFormat::Fixed);
  log.add(ColumnSpec{"q", "rad", ColumnRegistry::indexed("q", 40)},
          [&q](std::span<double> out) { for (std::size_t i = 0; i < out.size(); ++i) out[i] = q[static_cast<int>(i)]; });
  log.addText("status", [] { return "Solved"; });
  log.add("n", "", [] { return 3.0; }, ColumnFormat::Integer);
  log.add(ColumnSpec{"x", "", {"x"}, ColumnFormat::Exact}, [](std::span<double> out) { out[0] = 0.1; });
  std::FILE* f = std::fopen("/dev/null", "w");
  ASSERT_NE(f, nullptr);
  log.writeHeader(f);
  log.writeRow(f);  // stdio's buffer is allocated at the first write
  long allocations = 0;
  {
    stride::testing::AllocationCounter counter;
    for (int k = 0; k < 100; ++k) log.writeRow(f);
    allocations = counter.count();
  }
  std::fclose(f);
  EXPECT_EQ(allocations, 0);
}

TEST(CsvLogger, WritesSignalsThroughTheRegistry) {
  const std::string path = ::testing::TempDir() + "/stride_csv_logger_registry.csv";
  {
    CsvLogger log(path);
    NamedVector a, b;
    a.owner = "t";
    a.name = "residual";
    a.data = Eigen::VectorXd::Zero(2);
    b.owner = "t";
    b.name = "scalar";
    b.data = Eigen::VectorXd::Zero(1);
    log.declare(0, a);
    log.declare(1, b);
    EXPECT_THROW(log.declare(2, a), std::invalid_argument);  // the same name again
    log.beginCycle(0.125);
    log.record(0, Eigen::VectorXd::Constant(1, 0.5));  // this cycle's size 1: the second cell stays empty
    log.record(1, Eigen::VectorXd::Constant(1, 2.0));
    log.endCycle();
  }
  EXPECT_EQ(fileText(path), "time,t.residual[0],t.residual[1],t.scalar\n0.125,0.5,,2\n");
}
