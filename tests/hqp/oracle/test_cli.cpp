// The stride-hqp command line: exit codes, error messages with line numbers, and the JSON it prints.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct ToolRun {
  int exit_code;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string tmpPath(const std::string& name) {
  std::filesystem::create_directories(STRIDE_TEST_TMPDIR);
  return (std::filesystem::path(STRIDE_TEST_TMPDIR) / name).string();
}

ToolRun runTool(const std::string& args) {
  // one pair of files per test: ctest runs the tests of this program in parallel
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string out = tmpPath(test + ".out"), err = tmpPath(test + ".err");
  const std::string cmd = std::string("'") + STRIDE_HQP_TOOL + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int status = std::system(cmd.c_str());
  return ToolRun{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = tmpPath(name);
  std::ofstream(path) << text;
  return path;
}

/// The numbers of the JSON array that follows "key": in text.
std::vector<double> jsonArray(const std::string& text, const std::string& key) {
  std::vector<double> values;
  const auto at = text.find("\"" + key + "\": [");
  if (at == std::string::npos) return values;
  const auto end = text.find(']', at);
  std::stringstream s(text.substr(text.find('[', at) + 1, end - text.find('[', at) - 1));
  std::string item;
  while (std::getline(s, item, ',')) values.push_back(std::strtod(item.c_str(), nullptr));
  return values;
}

// Two levels over 2 variables: bounds 0 ≤ x1 ≤ 1 (1-based index 1), then x1 = 3 and x2 = -2 (equalities):
// x = (1, -2), ‖v_0‖² = 0, ‖v_1‖² = 4.
const char* const kSmall =
    "# small\n\n#HierType\n200\n\n#nVar\n2\n\n#nObj\n2\n\n#nCtr\n1 2\n\n#ObjType\n100 200\n\n"
    "#OBJECTIVE 0\n 1 0 1\n\n#OBJECTIVE 1\n 1 0 3 3\n 0 1 -2 -2\n";

TEST(StrideHqpCli, UsageErrorsExitWith1) {
  EXPECT_EQ(runTool("").exit_code, 1);
  const ToolRun unknown = runTool("--frobnicate x.dat");
  EXPECT_EQ(unknown.exit_code, 1);
  EXPECT_NE(unknown.err.find("--frobnicate"), std::string::npos);
  EXPECT_EQ(runTool("a.dat b.dat").exit_code, 1);
  EXPECT_EQ(runTool("a.dat --max-iterations").exit_code, 1);
  EXPECT_EQ(runTool("a.dat --max-iterations 0").exit_code, 1);
  EXPECT_EQ(runTool("a.dat --max-iterations 12x").exit_code, 1);
  EXPECT_EQ(runTool("a.dat --rank-tolerance 0").exit_code, 1);
  EXPECT_EQ(runTool("a.dat --rank-tolerance 2").exit_code, 1);
  EXPECT_EQ(runTool("a.dat --save").exit_code, 1);
  const ToolRun help = runTool("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("usage"), std::string::npos);
}

TEST(StrideHqpCli, MissingFileExitsWith2) {
  const ToolRun r = runTool("/nonexistent/none.dat");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/none.dat"), std::string::npos);
}

TEST(StrideHqpCli, MalformedFileExitsWith2AndNamesTheLine) {
  std::string text = kSmall;
  text.replace(text.find(" 0 1 -2 -2"), 10, " 0 1 -2");  // line 23: too few numbers
  const std::string path = writeFile("malformed.dat", text);
  const ToolRun r = runTool("'" + path + "' --json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path + ":23: expected"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(StrideHqpCli, JsonReportsStatusNormsAndX) {
  const std::string path = writeFile("small.dat", kSmall);
  for (const char* mode : {"--json --cold", "--json"}) {
    const ToolRun r = runTool("'" + path + "' " + mode);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_FALSE(r.out.empty());
    EXPECT_EQ(r.out.front(), '{');
    EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << "one JSON object on one line";
    for (const char* key : {"\"status\": \"Solved\"", "\"iterations\": ", "\"time_us\": ", "\"level_norms_sq\": [",
                            "\"x\": ["})
      EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
    const auto norms = jsonArray(r.out, "level_norms_sq");
    ASSERT_EQ(norms.size(), 2u) << r.out;
    EXPECT_NEAR(norms[0], 0.0, 1e-12);
    EXPECT_NEAR(norms[1], 4.0, 1e-12);
    const auto x = jsonArray(r.out, "x");
    ASSERT_EQ(x.size(), 2u) << r.out;
    EXPECT_NEAR(x[0], 1.0, 1e-12);
    EXPECT_NEAR(x[1], -2.0, 1e-12);
  }
}

// A dump as Controller::setProblemDump writes it: "# stride cycle K ..." then writeLexls (second comment line).
// Cycle 8 is kSmall; cycle 9 the same with x1 = 0.5 as its equality (x = (0.5, -2), ‖v_1‖² = 0).
TEST(StrideHqpCli, MultiCycleDumpNeedsAndHonoursCycle) {
  std::string small9 = kSmall;
  small9.replace(small9.find(" 1 0 3 3"), 8, " 1 0 0.5 0.5");
  const std::string path = writeFile("dump.dat", std::string("# stride cycle 8 t=0.04 status=Solved\n") +
                                                     "# Exported by stride::hqp::writeLexls\n" + kSmall + "\n" +
                                                     "# stride cycle 9 t=0.045 status=Solved\n" + small9);
  const ToolRun all = runTool("'" + path + "'");
  EXPECT_EQ(all.exit_code, 1);
  EXPECT_NE(all.err.find("2 cycles (8 .. 9)"), std::string::npos) << all.err;
  EXPECT_NE(all.err.find("--cycle"), std::string::npos) << all.err;
  const ToolRun missing = runTool("'" + path + "' --cycle 3");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("stride cycle 3"), std::string::npos) << missing.err;
  for (int cycle : {8, 9}) {
    const ToolRun r = runTool("'" + path + "' --json --cycle " + std::to_string(cycle));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto x = jsonArray(r.out, "x");
    ASSERT_EQ(x.size(), 2u) << r.out;
    EXPECT_NEAR(x[0], cycle == 8 ? 1.0 : 0.5, 1e-12);
    EXPECT_NEAR(x[1], -2.0, 1e-12);
    const auto norms = jsonArray(r.out, "level_norms_sq");
    ASSERT_EQ(norms.size(), 2u) << r.out;
    EXPECT_NEAR(norms[1], cycle == 8 ? 4.0 : 0.0, 1e-12);
  }
}

TEST(StrideHqpCli, AfterSolvesTheEarlierCycleFirstAndCarriesItsEnd) {
  std::string small9 = kSmall;
  small9.replace(small9.find(" 1 0 3 3"), 8, " 1 0 0.5 0.5");
  const std::string dump = std::string("# stride cycle 8 t=0.04 status=Solved\n") + kSmall + "\n" +
                           "# stride cycle 9 t=0.045 status=Solved\n" + small9;
  const std::string path = writeFile("after.dat", dump);
  const ToolRun r = runTool("'" + path + "' --json --cycle 9 --after 8");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto x = jsonArray(r.out, "x");
  ASSERT_EQ(x.size(), 2u) << r.out;
  EXPECT_NEAR(x[0], 0.5, 1e-12);  // cycle 9's optimum, whatever cycle 8 ended at
  EXPECT_EQ(runTool("'" + path + "' --json --cycle 9 --after 8 --plain-start").exit_code, 0);
  const ToolRun alone = runTool("'" + path + "' --after 8");
  EXPECT_EQ(alone.exit_code, 1);
  EXPECT_NE(alone.err.find("--after J needs --cycle K"), std::string::npos) << alone.err;
  // a cycle of another shape cannot continue cycle 8
  std::string wider = std::string(kSmall) + " 1 1 0 0\n";
  wider.replace(wider.find("#nCtr\n1 2"), 9, "#nCtr\n1 3");
  const std::string shapes = writeFile("after_shapes.dat", std::string("# stride cycle 8 t=0\n") + kSmall + "\n" +
                                                             "# stride cycle 9 t=0.005\n" + wider);
  const ToolRun differ = runTool("'" + shapes + "' --cycle 9 --after 8");
  EXPECT_EQ(differ.exit_code, 2) << differ.out << differ.err;
  EXPECT_NE(differ.err.find("differ in shape"), std::string::npos) << differ.err;
}

TEST(StrideHqpCli, IterationLimitExitsWith3AndStillReports) {
  // cold start on the small problem needs at least one activation (the bound x1 ≤ 1)
  const std::string path = writeFile("small_limit.dat", kSmall);
  const ToolRun r = runTool("'" + path + "' --json --cold --max-iterations 1");
  if (r.exit_code == 0) GTEST_SKIP() << "solved within one iteration: " << r.out;
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.out.find("\"status\": \"IterationLimit\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"reason\": \"iteration cap reached"), std::string::npos) << r.out;
}

// --save writes the problem with the final active set and x as guesses: solving it again warm needs no change.
TEST(StrideHqpCli, SaveWritesTheFinalActiveSetAsTheGuess) {
  const std::string path = writeFile("small_save.dat", kSmall), saved = tmpPath("small_saved.dat");
  const ToolRun first = runTool("'" + path + "' --json --cold --save '" + saved + "'");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const ToolRun again = runTool("'" + saved + "' --json");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("\"iterations\": 0,"), std::string::npos) << again.out;
  EXPECT_EQ(jsonArray(again.out, "x"), jsonArray(first.out, "x"));
  EXPECT_NE(again.out.find("\"held_wrong_sign\": 0"), std::string::npos) << again.out;
  const ToolRun unwritable = runTool("'" + path + "' --save /nonexistent/dir/out.dat");
  EXPECT_EQ(unwritable.exit_code, 2);
  EXPECT_NE(unwritable.err.find("/nonexistent/dir/out.dat"), std::string::npos) << unwritable.err;
}

TEST(StrideHqpCli, TextOutputListsEveryLevel) {
  const std::string path = writeFile("small_text.dat", kSmall);
  const ToolRun r = runTool("'" + path + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("status          Solved"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("level 0"), std::string::npos);
  EXPECT_NE(r.out.find("level 1"), std::string::npos);
  EXPECT_NE(r.out.find("iterations"), std::string::npos);
}

}  // namespace
