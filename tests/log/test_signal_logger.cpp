// log::SignalLogger against core::CsvLogger fed the same calls: the same columns, and every value the CSV
// holds (its cells are %.17g, which reads back to the same double) is the log's, bit for bit — a signal
// recorded short or not at all included.
#include <stride/core/csv_logger.hpp>
#include <stride/log/reader.hpp>
#include <stride/log/signal_logger.hpp>

#include <stride/testing/scratch_file.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace {

using stride::testing::scratchPath;

/// The same declarations and cycles to any Logger: a 3-vector signal recorded whole, then short, then not
/// at all; a scalar every cycle.
void feed(stride::core::Logger& logger) {
  stride::core::NamedVector error{"hand", "error", "m", false, Eigen::VectorXd::Zero(3), 3, {}};
  stride::core::NamedVector gain{"posture", "kp", "", false, Eigen::VectorXd::Zero(1), 1, {}};
  logger.declare(0, error);
  logger.declare(1, gain);
  for (int k = 0; k < 7; ++k) {
    logger.beginCycle(0.005 * k);
    const Eigen::Vector3d e(std::sin(k), 1.0 / (k + 1), -0.1 * k);
    if (k < 3) logger.record(0, e);
    else if (k < 5) logger.record(0, e.head(1));
    logger.record(1, Eigen::VectorXd::Constant(1, 20.0 + k));
    logger.endCycle();
  }
}

TEST(SignalLogger, WritesWhatTheCsvLoggerWritesValueForValue) {
  const auto csv_path = scratchPath("signals.csv"), log_path = scratchPath("signals.stlog");
  {
    stride::core::CsvLogger csv(csv_path.string());
    feed(csv);
    stride::log::SignalLogger log(log_path);
    feed(log);
  }
  const stride::log::LogFile log = stride::log::readLog(log_path);
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream cells(line); std::getline(cells, line, ',');) header.push_back(line);
  ASSERT_EQ(header.size(), log.schema.columns.size());
  for (std::size_t c = 0; c < header.size(); ++c) EXPECT_EQ(log.schema.columns[c].name, header[c]);
  EXPECT_EQ(header, (std::vector<std::string>{"time", "hand.error[0]", "hand.error[1]", "hand.error[2]", "posture.kp"}));
  std::size_t r = 0;
  for (; std::getline(in, line); ++r) {
    std::stringstream cells(line);
    std::string cell;
    for (std::size_t c = 0; c < header.size(); ++c) {
      std::getline(cells, cell, ',');
      const double x = log.rows.value(r, c);
      if (cell.empty()) EXPECT_TRUE(std::isnan(x)) << "row " << r << " " << header[c];  // not recorded
      else EXPECT_EQ(std::stod(cell), x) << "row " << r << " " << header[c];
    }
  }
  EXPECT_EQ(r, 7u);
  EXPECT_EQ(log.rows.rows, 7u);
  EXPECT_TRUE(std::isnan(log.rows.value(4, 2)));   // recorded short at cycle 4
  EXPECT_FALSE(std::isnan(log.rows.value(4, 1)));
  EXPECT_TRUE(std::isnan(log.rows.value(6, 1)));   // not recorded at cycle 6
}

TEST(SignalLogger, AnUnwritablePathIsNamedAtTheFirstCycle) {
  stride::log::SignalLogger log(scratchPath("no_such_folder") / "signals.stlog");
  stride::core::NamedVector gain{"posture", "kp", "", false, Eigen::VectorXd::Zero(1), 1, {}};
  log.declare(0, gain);
  try {
    log.beginCycle(0.0);
    FAIL() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_folder"), std::string::npos) << e.what();
  }
}

}  // namespace
