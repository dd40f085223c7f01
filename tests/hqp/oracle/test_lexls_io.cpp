// LexLS text format: reading, bit-exact round trip, and an error with the right line for every malformed case.
#include <stride/hqp/lexls_io.hpp>
#include <stride/hqp/solver.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

using stride::hqp::FormatError;
using stride::hqp::GeneralLevel;
using stride::hqp::Hierarchy;
using stride::hqp::LexlsExtras;
using stride::hqp::readLexls;
using stride::hqp::RowStatus;
using stride::hqp::writeLexls;

Hierarchy parse(const std::string& text, LexlsExtras* extras = nullptr) {
  std::istringstream in(text);
  return readLexls(in, "mem.dat", extras);
}

/// A valid HierType 210 file: 3 variables, a simple-bound level and one general level; line numbers noted.
const char* const kValid =
    "# a comment\n"        // 1
    "\n"                   // 2
    "#HierType\n"          // 3
    "210\n"                // 4
    "\n"                   // 5
    "#nVar\n"              // 6
    "3\n"                  // 7
    "\n"                   // 8
    "#nObj\n"              // 9
    "2\n"                  // 10
    "\n"                   // 11
    "#nCtr\n"              // 12
    "2 3\n"                // 13
    "\n"                   // 14
    "#ObjType\n"           // 15
    "100 200\n"            // 16
    "\n"                   // 17
    "#OBJECTIVE 0\n"       // 18
    " 3 -1 2 1\n"          // 19
    " 1 0.5 0.5 3\n"       // 20
    "\n"                   // 21
    "#OBJECTIVE 1\n"       // 22
    " 1 2 3 0 0 3\n"       // 23
    " 0 1 0 -1e12 4 2\n"   // 24
    " -0.25 0 1e-3 1 2 0\n"// 25
    "\n"                   // 26
    "#SolGuess\n"          // 27
    "1\n2\n3\n"            // 28-30
    "\n"                   // 31
    "#Solution\n"          // 32
    "4 5 6\n";             // 33

TEST(LexlsRead, MapsEveryFieldAndReservesExactSizes) {
  LexlsExtras extras;
  const Hierarchy h = parse(kValid, &extras);
  EXPECT_EQ(extras.hier_type, 210);
  EXPECT_TRUE(extras.has_active_set);
  EXPECT_EQ(extras.comment, "a comment");
  ASSERT_EQ(h.n, 3);
  ASSERT_TRUE(h.has_bounds);
  ASSERT_EQ(h.levelCount(), 2);
  ASSERT_EQ(h.bounds.count, 2);
  EXPECT_EQ(h.bounds.capacity(), 2);
  // 1-based indices in the file, 0-based in memory
  EXPECT_EQ(h.bounds.index[0], 2);
  EXPECT_EQ(h.bounds.index[1], 0);
  EXPECT_EQ(h.bounds.lb[0], -1.0);
  EXPECT_EQ(h.bounds.ub[0], 2.0);
  EXPECT_EQ(h.bounds.status[0], RowStatus::Lower);
  EXPECT_EQ(h.bounds.status[1], RowStatus::Equality);
  const GeneralLevel& g = h.levels.at(0);
  ASSERT_EQ(g.rows, 3);
  EXPECT_EQ(g.capacity(), 3);
  EXPECT_EQ(g.A.cols(), 3);
  EXPECT_EQ(g.A(0, 2), 3.0);
  EXPECT_EQ(g.A(2, 0), -0.25);
  EXPECT_EQ(g.A(2, 2), 1e-3);
  EXPECT_EQ(g.lb[1], -1e12);
  EXPECT_EQ(g.ub[1], 4.0);
  EXPECT_EQ(g.status[0], RowStatus::Equality);
  EXPECT_EQ(g.status[1], RowStatus::Upper);
  EXPECT_EQ(g.status[2], RowStatus::Inactive);
  EXPECT_EQ(g.weight[0], 1.0);
  ASSERT_TRUE(extras.sol_guess && extras.solution);
  EXPECT_EQ(*extras.sol_guess, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(*extras.solution, Eigen::Vector3d(4, 5, 6));
}

TEST(LexlsRead, EqualityFilesHaveOneRightHandSide) {
  const Hierarchy h = parse(
      "#HierType\n100\n\n#nVar\n2\n\n#nObj\n2\n\n#nCtr\n1 1\n\n#ObjType\n100 200\n\n"
      "#OBJECTIVE 0\n 2 7\n\n#OBJECTIVE 1\n 1 1 3\n");
  ASSERT_TRUE(h.has_bounds);
  EXPECT_EQ(h.bounds.index[0], 1);
  EXPECT_EQ(h.bounds.lb[0], 7.0);
  EXPECT_EQ(h.bounds.ub[0], 7.0);
  EXPECT_EQ(h.levels[0].lb[0], 3.0);
  EXPECT_EQ(h.levels[0].ub[0], 3.0);
  EXPECT_EQ(h.levels[0].status[0], RowStatus::Equality);
}

TEST(LexlsRead, InequalityFilesWithoutGuessGetDefaultStatuses) {
  LexlsExtras extras;
  const Hierarchy h = parse(
      "#nVar\n1\n\n#HierType\n200\n\n#ObjType\n200\n\n#nObj\n1\n\n#nCtr\n2\n\n"  // header fields in any order
      "#OBJECTIVE 0\n 1 0 1\n 2 3 3\n",
      &extras);
  EXPECT_FALSE(extras.has_active_set);
  EXPECT_FALSE(extras.sol_guess.has_value());
  EXPECT_FALSE(h.has_bounds);
  EXPECT_EQ(h.levels[0].status[0], RowStatus::Inactive);
  EXPECT_EQ(h.levels[0].status[1], RowStatus::Equality);
}

/// Random hierarchy with awkward doubles; capacities larger than the parts in use.
Hierarchy awkward(std::mt19937_64& rng, bool with_bounds, bool guess) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double specials[] = {1.0 / 3.0, -0.0, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308,
                             0.1, -1e-300, 123456789.123456789, std::nextafter(1.0, 2.0)};
  auto value = [&](int i) { return i % 4 == 0 ? specials[(i / 4) % 9] : u(rng) * std::pow(10.0, 20 * u(rng)); };
  Hierarchy h;
  h.n = 5;
  h.has_bounds = with_bounds;
  int c = 0;
  if (with_bounds) {
    h.bounds.reserve(6);
    h.bounds.count = 4;
    for (int i = 0; i < 4; ++i) {
      h.bounds.index[static_cast<std::size_t>(i)] = (i * 3) % 5;
      const double a = value(c++), b = value(c++);
      h.bounds.lb[i] = i == 1 ? a : std::min(a, b);
      h.bounds.ub[i] = i == 1 ? a : std::max(a, b);
      h.bounds.status[static_cast<std::size_t>(i)] = i == 1 ? RowStatus::Equality : RowStatus::Inactive;
    }
  }
  for (int g = 0; g < 3; ++g) {
    GeneralLevel level;
    level.reserve(7, 8);  // capacity beyond what is used
    level.rows = 2 + g;
    for (int i = 0; i < level.rows; ++i) {
      for (int j = 0; j < h.n; ++j) level.A(i, j) = value(c++);
      const double a = value(c++), b = value(c++);
      const bool eq = (i + g) % 3 == 0;
      level.lb[i] = eq ? a : std::min(a, b);
      level.ub[i] = eq ? a : std::max(a, b);
      level.status[static_cast<std::size_t>(i)] = eq ? RowStatus::Equality : RowStatus::Inactive;
      if (guess && !eq) level.status[static_cast<std::size_t>(i)] = static_cast<RowStatus>(i % 3);
    }
    h.levels.push_back(level);
  }
  if (guess && with_bounds) h.bounds.status[0] = RowStatus::Upper;
  return h;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectIdentical(const Hierarchy& a, const Hierarchy& b) {
  ASSERT_EQ(a.n, b.n);
  ASSERT_EQ(a.has_bounds, b.has_bounds);
  ASSERT_EQ(a.levels.size(), b.levels.size());
  if (a.has_bounds) {
    ASSERT_EQ(a.bounds.count, b.bounds.count);
    for (int i = 0; i < a.bounds.count; ++i) {
      EXPECT_EQ(a.bounds.index[static_cast<std::size_t>(i)], b.bounds.index[static_cast<std::size_t>(i)]);
      EXPECT_TRUE(sameBits(a.bounds.lb[i], b.bounds.lb[i])) << "bound " << i;
      EXPECT_TRUE(sameBits(a.bounds.ub[i], b.bounds.ub[i])) << "bound " << i;
      EXPECT_EQ(a.bounds.status[static_cast<std::size_t>(i)], b.bounds.status[static_cast<std::size_t>(i)]);
    }
  }
  for (std::size_t g = 0; g < a.levels.size(); ++g) {
    const auto &la = a.levels[g], &lb = b.levels[g];
    ASSERT_EQ(la.rows, lb.rows);
    for (int i = 0; i < la.rows; ++i) {
      for (int j = 0; j < a.n; ++j) EXPECT_TRUE(sameBits(la.A(i, j), lb.A(i, j))) << g << " " << i << " " << j;
      EXPECT_TRUE(sameBits(la.lb[i], lb.lb[i]));
      EXPECT_TRUE(sameBits(la.ub[i], lb.ub[i]));
      EXPECT_EQ(la.status[static_cast<std::size_t>(i)], lb.status[static_cast<std::size_t>(i)]);
    }
  }
}

TEST(LexlsWrite, RoundTripIsBitIdentical) {
  std::mt19937_64 rng(7);
  for (int variant = 0; variant < 4; ++variant) {
    const bool bounds = variant & 1, guess = variant & 2;
    const Hierarchy h = awkward(rng, bounds, guess);
    const Eigen::VectorXd x0 = Eigen::VectorXd::LinSpaced(5, -1.0 / 3.0, 1e-17);
    const Eigen::VectorXd xs = Eigen::VectorXd::Constant(5, 1.0 / 7.0);
    std::stringstream s;
    writeLexls(s, h, &x0, &xs);
    LexlsExtras extras;
    const Hierarchy back = readLexls(s, "round-trip", &extras);
    expectIdentical(h, back);
    EXPECT_EQ(extras.hier_type, guess ? 210 : 200);
    ASSERT_TRUE(extras.sol_guess && extras.solution);
    for (int i = 0; i < 5; ++i) {
      EXPECT_TRUE(sameBits((*extras.sol_guess)[i], x0[i]));
      EXPECT_TRUE(sameBits((*extras.solution)[i], xs[i]));
    }
  }
}

// LexLS reads every number of a row with `std::istream >> double`, which takes no `inf`: each token of a
// written file must read that way, and the problem read back must solve to the same point.
TEST(LexlsWrite, InfiniteBoundsAreWrittenAsLexlsReadsThem) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Hierarchy h;
  h.n = 2;
  h.has_bounds = true;
  h.bounds.reserve(2);
  h.bounds.count = 2;
  h.bounds.index = {0, 1};
  h.bounds.lb << 0.5, -inf;
  h.bounds.ub << inf, 2.0;
  h.bounds.status = {RowStatus::Inactive, RowStatus::Inactive};
  GeneralLevel level;
  level.reserve(2, 2);
  level.rows = 2;
  level.A << 1, 1, 1, -1;
  level.lb << -inf, 3.0;
  level.ub << 1.0, inf;
  level.weight << 2.0, 1.0;
  level.status = {RowStatus::Inactive, RowStatus::Inactive};
  h.levels.push_back(level);

  std::stringstream text;
  writeLexls(text, h);
  const std::string written = text.str();
  EXPECT_EQ(written.find("inf"), std::string::npos) << written;
  std::istringstream lines(written);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    double v = 0.0;
    int tokens = 0;
    while (row >> v) ++tokens;
    EXPECT_TRUE(row.eof()) << "a token of '" << line << "' does not read as a double";
    EXPECT_GT(tokens, 0) << line;
  }

  Hierarchy back = readLexls(text, "written");
  EXPECT_EQ(back.bounds.ub[0], stride::hqp::kLexlsInfinity);
  EXPECT_EQ(back.bounds.lb[1], -stride::hqp::kLexlsInfinity);
  EXPECT_EQ(back.levels[0].lb[0], -stride::hqp::kLexlsInfinity);  // a stand-in is not weighted
  stride::hqp::Solver solver;
  solver.reserve(h);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2), y = Eigen::VectorXd::Zero(2);
  ASSERT_EQ(solver.solve(h, x, false).status, stride::hqp::SolveStatus::Solved);
  ASSERT_EQ(solver.solve(back, y, false).status, stride::hqp::SolveStatus::Solved);
  EXPECT_TRUE(sameBits(x[0], y[0]) && sameBits(x[1], y[1])) << x.transpose() << " vs " << y.transpose();
}

TEST(LexlsWrite, ChoosesHierTypeFromTheData) {
  Hierarchy h;
  h.n = 2;
  GeneralLevel level;
  level.reserve(1, 2);
  level.rows = 1;
  level.A << 1, 2;
  level.lb << 3;
  level.ub << 3;
  level.status[0] = RowStatus::Equality;
  h.levels.push_back(level);
  auto type = [&] {
    std::stringstream s;
    writeLexls(s, h);
    LexlsExtras e;
    readLexls(s, "t", &e);
    return e.hier_type;
  };
  EXPECT_EQ(type(), 100);
  h.levels[0].ub[0] = 4;
  h.levels[0].status[0] = RowStatus::Inactive;
  EXPECT_EQ(type(), 200);
  h.levels[0].status[0] = RowStatus::Upper;
  EXPECT_EQ(type(), 210);
}

TEST(LexlsWrite, FoldsWeightsIntoRowsAndRejectsNonPositiveOnes) {
  Hierarchy h;
  h.n = 2;
  GeneralLevel level;
  level.reserve(1, 2);
  level.rows = 1;
  level.A << 1, -3;
  level.lb << -1;
  level.ub << 1;
  level.weight << 0.5;
  h.levels.push_back(level);
  std::stringstream s;
  writeLexls(s, h);
  const Hierarchy back = readLexls(s, "w");
  EXPECT_EQ(back.levels[0].A(0, 0), 0.5);
  EXPECT_EQ(back.levels[0].A(0, 1), -1.5);
  EXPECT_EQ(back.levels[0].lb[0], -0.5);  // bounds apply to the unweighted row: w lb ≤ w a x ≤ w ub
  EXPECT_EQ(back.levels[0].ub[0], 0.5);
  h.levels[0].weight << 0.0;
  std::stringstream t;
  EXPECT_THROW(writeLexls(t, h), std::invalid_argument);
}

TEST(LexlsWrite, FoldedWeightsDescribeTheSameProblemToTheSolver) {
  // x = 0 with weight 3 against x = 1 with weight 1: min 9 x² + (x − 1)² → x = 0.1, ‖W v‖² = 0.9
  Hierarchy h;
  h.n = 1;
  GeneralLevel level;
  level.reserve(2, 1);
  level.rows = 2;
  level.A << 1, 1;
  level.lb << 0, 1;
  level.ub << 0, 1;
  level.weight << 3, 1;
  level.status.assign(2, RowStatus::Equality);
  h.levels.push_back(level);
  std::stringstream s;
  writeLexls(s, h);
  Hierarchy folded = readLexls(s, "folded");
  for (Hierarchy* p : {&h, &folded}) {
    stride::hqp::Solver solver;
    solver.reserve(*p);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(1);
    ASSERT_EQ(solver.solve(*p, x, false).status, stride::hqp::SolveStatus::Solved);
    EXPECT_NEAR(x[0], 0.1, 1e-12);
    EXPECT_NEAR(solver.violationNormSq(0), 0.9, 1e-12);
  }
}

std::string lexlsSnapshot() {
  if (const char* env = std::getenv("STRIDE_LEXLS_DATA")) {
    std::filesystem::path p(env);
    if (std::filesystem::is_directory(p)) p /= "test_01.dat";
    return std::filesystem::is_regular_file(p) ? p.string() : "";
  }
  return std::filesystem::is_regular_file(STRIDE_LEXLS_DEFAULT) ? STRIDE_LEXLS_DEFAULT : "";
}

TEST(LexlsSnapshot, Test01ReadsAndRoundTrips) {
  const std::string path = lexlsSnapshot();
  if (path.empty()) GTEST_SKIP() << "test_01.dat not found ($STRIDE_LEXLS_DATA or " STRIDE_LEXLS_DEFAULT ")";
  LexlsExtras extras;
  const Hierarchy h = readLexls(path, &extras);
  EXPECT_EQ(extras.hier_type, 210);
  ASSERT_EQ(h.n, 88);
  ASSERT_EQ(h.levelCount(), 5);
  ASSERT_TRUE(h.has_bounds);
  EXPECT_EQ(h.bounds.count, 74);
  EXPECT_EQ(h.levels[0].rows, 33);
  EXPECT_EQ(h.levels[1].rows, 3);
  EXPECT_EQ(h.levels[2].rows, 2);
  EXPECT_EQ(h.levels[3].rows, 97);
  // first simple bound "85 0 0 3": variable 85 (1-based) is fixed at 0
  EXPECT_EQ(h.bounds.index[0], 84);
  EXPECT_EQ(h.bounds.status[0], RowStatus::Equality);
  EXPECT_EQ(h.bounds.ub[1], -0.095);
  EXPECT_EQ(h.bounds.ub[h.bounds.count - 1], 1e12);
  int eq = 0, guessed = 0;
  for (int i = 0; i < h.bounds.count; ++i) {
    eq += h.bounds.status[static_cast<std::size_t>(i)] == RowStatus::Equality;
    guessed += h.bounds.status[static_cast<std::size_t>(i)] == RowStatus::Lower;
  }
  EXPECT_EQ(eq, 2);
  EXPECT_EQ(guessed, 6);
  ASSERT_TRUE(extras.sol_guess && extras.solution);
  EXPECT_NEAR((*extras.sol_guess - *extras.solution).norm(), 1.644, 1e-3);
  std::stringstream s;
  writeLexls(s, h, &*extras.sol_guess, &*extras.solution);
  LexlsExtras back_extras;
  expectIdentical(h, readLexls(s, "test_01 round trip", &back_extras));
  EXPECT_EQ(*back_extras.solution, *extras.solution);
}

// --- malformed files: each gives a FormatError naming the file and the right line ---

struct Malformed {
  const char* what;
  std::string text;
  int line;
  const char* says;  // a word the message must contain
};

std::string replaceLine(const std::string& text, int line, const std::string& with) {
  std::istringstream in(text);
  std::string out, l;
  for (int k = 1; std::getline(in, l); ++k) out += (k == line ? with : l) + "\n";
  return out;
}

std::string dropLines(const std::string& text, int first, int last) {
  std::istringstream in(text);
  std::string out, l;
  for (int k = 1; std::getline(in, l); ++k)
    if (k < first || k > last) out += l + "\n";
  return out;
}

class LexlsMalformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(LexlsMalformed, ThrowsWithFileAndLine) {
  const Malformed& m = GetParam();
  try {
    parse(m.text);
    FAIL() << m.what << ": no error";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.line(), m.line) << m.what << ": " << e.what();
    EXPECT_EQ(e.file(), "mem.dat");
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("mem.dat:" + std::to_string(m.line) + ": expected", 0), 0u) << msg;
    EXPECT_NE(msg.find(m.says), std::string::npos) << m.what << ": " << msg;
  }
}

const std::string kV = kValid;
INSTANTIATE_TEST_SUITE_P(
    EveryCase, LexlsMalformed,
    ::testing::Values(
        Malformed{"first line neither comment nor header", replaceLine(kV, 1, "Exported at noon"), 1, "'Exported'"},
        Malformed{"misspelt header", replaceLine(kV, 3, "#HierTyp"), 3, "'#HierTyp'"},
        Malformed{"unsupported HierType", replaceLine(kV, 4, "150"), 4, "150"},
        Malformed{"non-numeric nVar", replaceLine(kV, 7, "three"), 7, "'three'"},
        Malformed{"two values for nVar", replaceLine(kV, 7, "3 4"), 7, "'4'"},
        Malformed{"empty nObj", dropLines(kV, 10, 10), 9, "empty"},
        Malformed{"nCtr count below nObj", replaceLine(kV, 13, "2"), 13, "found 1"},
        Malformed{"nCtr count above nObj", replaceLine(kV, 13, "2 3 4"), 13, "'4'"},
        Malformed{"bad objective type", replaceLine(kV, 16, "100 300"), 16, "300"},
        Malformed{"simple bounds below level 0", replaceLine(kV, 16, "200 100"), 16, "level 0 only"},
        Malformed{"duplicate header field", replaceLine(kV, 14, "#nVar"), 14, "once"},
        Malformed{"missing header field", dropLines(kV, 6, 8), 15, "#nVar"},
        Malformed{"missing objective block", dropLines(kV, 21, 25), 22, "'#OBJECTIVE 1'"},
        Malformed{"objective out of order", replaceLine(kV, 22, "#OBJECTIVE 2"), 22, "'#OBJECTIVE 1'"},
        Malformed{"no objective at all", dropLines(kV, 17, 33), 16, "#OBJECTIVE 0"},
        Malformed{"file ends before the last level", dropLines(kV, 21, 33), 20, "end of file"},
        Malformed{"too few rows", replaceLine(kV, 13, "2 4"), 26, "found 3"},
        Malformed{"too many rows", replaceLine(kV, 13, "1 3"), 20, "found more"},
        // Found by fuzzing (tests/fuzz/regressions/lexls): the header alone sized the storage, so these
        // few bytes asked for tens of gigabytes before the rows were read (and n + 3 overflowed an int).
        Malformed{"row count far above the block", replaceLine(kV, 13, "2 2000000000"), 26, "found 3"},
        Malformed{"nVar far above the row width", replaceLine(kV, 7, "2147483647"), 23, "2147483650 numbers"},
        Malformed{"too few numbers on a general row", replaceLine(kV, 24, " 0 1 0 -1e12 4"), 24, "found 5"},
        Malformed{"too many numbers on a general row", replaceLine(kV, 24, " 0 1 0 -1e12 4 2 9"), 24, "found 7"},
        Malformed{"too few numbers on a bound row", replaceLine(kV, 19, " 3 -1 2"), 19, "found 3"},
        Malformed{"non-numeric coefficient", replaceLine(kV, 25, " -0.25 0 1e-3x 1 2 0"), 25, "'1e-3x'"},
        Malformed{"NaN coefficient", replaceLine(kV, 25, " -0.25 nan 1e-3 1 2 0"), 25, "NaN"},
        Malformed{"infinite coefficient", replaceLine(kV, 25, " -0.25 inf 1e-3 1 2 0"), 25, "finite"},
        Malformed{"bound index 0 (file indices are 1-based)", replaceLine(kV, 19, " 0 -1 2 1"), 19, "1..3"},
        Malformed{"bound index above nVar", replaceLine(kV, 19, " 4 -1 2 1"), 19, "1..3"},
        Malformed{"fractional bound index", replaceLine(kV, 19, " 1.5 -1 2 1"), 19, "'1.5'"},
        Malformed{"lb above ub", replaceLine(kV, 24, " 0 1 0 5 4 2"), 24, "lb"},
        Malformed{"unknown active-set code", replaceLine(kV, 23, " 1 2 3 0 0 4"), 23, "code"},
        Malformed{"data line after a blank line", replaceLine(kV, 21, "\n1 2 3"), 22, "'1'"},
        Malformed{"SolGuess too short", dropLines(kV, 30, 30), 29, "found 2"},
        Malformed{"Solution too long", replaceLine(kV, 33, "4 5 6 7"), 33, "found 4"},
        Malformed{"extra objective block", replaceLine(kV, 31, "\n#OBJECTIVE 2"), 32, "'#OBJECTIVE 2'"},
        Malformed{"SolGuess before the levels", replaceLine(kV, 17, "\n#SolGuess\n1 2 3\n"), 18, "'#SolGuess'"},
        Malformed{"empty file", "", 1, "#HierType"},
        Malformed{"second line '#Word' is a header, not a comment", replaceLine(kV, 2, "#Exported by me"), 2,
                  "'#Exported'"}));

/// kValid with "# ..." comment lines added between blocks, inside a block and after the last one.
TEST(LexlsRead, CommentLinesAnywhereAreSkipped) {
  std::string text = replaceLine(kV, 2, "# Exported by stride::hqp::writeLexls");
  text = replaceLine(text, 22, "#OBJECTIVE 1\n# a comment inside a block\n#");
  text += "# trailing comment\n";
  LexlsExtras extras, reference_extras;
  const Hierarchy h = parse(text, &extras);
  const Hierarchy reference = parse(kValid, &reference_extras);
  expectIdentical(reference, h);
  EXPECT_EQ(extras.comment, "a comment");
  ASSERT_TRUE(extras.solution);
  EXPECT_EQ(*extras.solution, *reference_extras.solution);
}

/// A dump as framework/core's Controller::setProblemDump writes it: per cycle the line
/// "# stride cycle <index> t=<time> status=<s>" then writeLexls (whose first line is a comment).
TEST(LexlsRead, SelectsOneCycleOfAMultiCycleDump) {
  std::mt19937_64 rng(11);
  std::vector<Hierarchy> cycles;
  const std::string path =
      (std::filesystem::temp_directory_path() / ("stride_lexls_cycles_" + std::to_string(::getpid()) + ".dat")).string();
  {
    std::ofstream out(path);
    for (int k = 0; k < 3; ++k) {
      cycles.push_back(awkward(rng, k != 1, k == 2));
      const Eigen::VectorXd x = Eigen::VectorXd::Constant(5, 0.1 * k);
      out << "# stride cycle " << 40 + k << " t=" << 0.005 * (40 + k) << " status=IterationLimit\n";
      writeLexls(out, cycles.back(), &x, &x);
    }
  }
  EXPECT_EQ(stride::hqp::lexlsCycles(path), (std::vector<long>{40, 41, 42}));
  for (int k = 0; k < 3; ++k) {
    LexlsExtras extras;
    const Hierarchy h = stride::hqp::readLexlsCycle(path, 40 + k, &extras);
    expectIdentical(cycles[static_cast<std::size_t>(k)], h);
    EXPECT_EQ(extras.comment.rfind("stride cycle " + std::to_string(40 + k) + " t=", 0), 0u) << extras.comment;
    ASSERT_TRUE(extras.sol_guess);
    EXPECT_EQ(*extras.sol_guess, Eigen::VectorXd::Constant(5, 0.1 * k));
  }
  try {
    stride::hqp::readLexlsCycle(path, 7);
    FAIL() << "no error for a missing cycle";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("# stride cycle 7"), std::string::npos) << e.what();
  }
  try {
    readLexls(path);  // the whole dump is not one problem
    FAIL() << "no error for a multi-cycle file read as one problem";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("'#HierType'"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(LexlsRead, MissingFileIsAnErrorNamingIt) {
  try {
    readLexls("/nonexistent/dir/none.dat");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/none.dat"), std::string::npos);
  }
}

}  // namespace
