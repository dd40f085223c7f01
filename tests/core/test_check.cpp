// stride-check: JSON summary of the toy hierarchy, --describe, and a located error with a non-zero status.
#include "test_util.hpp"

#include <cstdio>
#include <sys/wait.h>

namespace {

struct Outcome {
  int status;
  std::string out;
};

Outcome run(const std::string& args) {
  const std::string cmd = "STRIDE_PLUGIN_PATH=" STRIDE_TEST_PLUGIN_DIR " " STRIDE_CHECK_EXE " " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t k = std::fread(buf, 1, sizeof buf, p)) out.append(buf, k);
  const int st = ::pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(StrideCheck, JsonSummaryOfTheToyHierarchy) {
  const Outcome r = run("--json " STRIDE_TEST_DATA_DIR "/toy.xml");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out,
            "{\"variables\": 5, \"levels\": ["
            "{\"name\": \"limits\", \"equalities\": 0, \"inequalities\": 0, \"bounds\": 3}, "
            "{\"name\": \"hard\", \"equalities\": 2, \"inequalities\": 1, \"bounds\": 0}, "
            "{\"name\": \"goals\", \"equalities\": 5, \"inequalities\": 0, \"bounds\": 0}]}\n");
}

TEST(StrideCheck, TextSummaryNamesTermsAndBlocks) {
  const Outcome r = run(STRIDE_TEST_DATA_DIR "/toy.xml");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "valid")) << r.out;
  EXPECT_TRUE(contains(r.out, "qdd_box")) << r.out;
  EXPECT_TRUE(contains(r.out, "columns 3..4")) << r.out;
  EXPECT_TRUE(contains(r.out, "simple bounds 3")) << r.out;
}

TEST(StrideCheck, DescribePrintsParametersWithDocs) {
  const Outcome r = run("--describe toy_box");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "toy_box (term, library stride_toy")) << r.out;
  EXPECT_TRUE(contains(r.out, "lower <= x_block <= upper")) << r.out;
  EXPECT_TRUE(contains(r.out, "upper bound")) << r.out;
  EXPECT_TRUE(contains(r.out, "required")) << r.out;
  const Outcome d = run("--describe toy_all_types");
  EXPECT_TRUE(contains(d.out, "default 1.5")) << d.out;
  EXPECT_TRUE(contains(d.out, "vector[2]")) << d.out;
  const Outcome u = run("--describe no_such_type");
  EXPECT_EQ(u.status, 1);
  EXPECT_TRUE(contains(u.out, "toy_target (stride_toy)")) << u.out;
}

TEST(StrideCheck, InvalidFileGivesLocatedErrorAndStatus1) {
  const std::string file = stride::core::test::writeFile(
      "check_bad.xml", stride::core::test::toyHeader() +
                           "  <hierarchy>\n    <level name=\"a\">\n      <term type=\"toy_box\" variable=\"qdd\" lower=\"x\" upper=\"1\"/>\n"
                           "    </level>\n  </hierarchy>\n</stride>\n");
  const Outcome r = run(file);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.out, file + ":11:")) << r.out;
  EXPECT_TRUE(contains(r.out, "expected a real number")) << r.out;
}

TEST(StrideCheck, APluginThatCrashesIsReportedNotFatal) {
  const std::string file = stride::core::test::writeFile(
      "check_segfault.xml", stride::core::test::toyHeader() +
                                "  <plugins><library name=\"stride_broken_segfault\"/></plugins>\n"
                                "  <hierarchy>\n    <level name=\"a\">\n      <term type=\"segfaults_in_constructor\"/>\n"
                                "    </level>\n  </hierarchy>\n</stride>\n");
  const Outcome r = run(file);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.out, "crashed with signal 11")) << r.out;
}
