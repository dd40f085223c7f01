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

TEST(StrideCheck, DescribeWithoutAFileLooksAtTheShippedPlugins) {
  const Outcome r = run("--describe frame_position");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "frame_position (term, library stride_wholebody")) << r.out;
  EXPECT_TRUE(contains(r.out, "target")) << r.out;
}

TEST(StrideCheck, DescribeOfAMisspelledTypeSuggestsOne) {
  const Outcome r = run("--describe toy_tagret");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(contains(r.out, "no loaded library provides the type 'toy_tagret' in the default plugin directories (a plugin "
                              "of your own: give the hierarchy file that loads it, stride-check --describe toy_tagret "
                              "FILE.xml); did you mean 'toy_target'?")) << r.out;
  EXPECT_TRUE(contains(r.out, "toy_box (stride_toy)")) << r.out;  // and lists what exists
}

TEST(StrideCheck, TimePrintsMedianAndMaximumPerPartLevelAndTerm) {
  const Outcome r = run("--time " STRIDE_TEST_DATA_DIR "/toy.xml --cycles 5");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "5 cycles on the initial state, period 5 ms")) << r.out;
  EXPECT_TRUE(contains(r.out, "median us")) << r.out;
  EXPECT_TRUE(contains(r.out, "max us")) << r.out;
  for (const char* row : {"cycle (total)", "model (component updates)", "assembly (terms' rows)", "solve (HQP, all levels)",
                          "0 limits", "1 hard", "2 goals", "qdd_box (toy_box)", "y_goal (toy_target)"})
    EXPECT_TRUE(contains(r.out, row)) << row << "\n" << r.out;
  EXPECT_TRUE(contains(r.out, "status: 5 Solved;")) << r.out;
}

TEST(StrideCheck, TimeNeedsAPositiveCycleCount) {
  for (const char* bad : {"--cycles 0", "--cycles x", "--cycles 2.5", "--period -1"}) {
    const Outcome r = run(std::string("--time " STRIDE_TEST_DATA_DIR "/toy.xml ") + bad);
    EXPECT_EQ(r.status, 2) << bad << "\n" << r.out;
  }
  const Outcome both = run("--time --schema " STRIDE_TEST_DATA_DIR "/toy.xml");
  EXPECT_EQ(both.status, 2) << both.out;
  EXPECT_TRUE(contains(both.out, "give one of --describe, --list, --time, --schema, --schematron")) << both.out;
}

TEST(StrideCheck, SchemaNamesEveryTypeAndParameter) {
  const Outcome r = run("--schema " STRIDE_TEST_DATA_DIR "/toy.xml");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "<xs:schema xmlns:xs=\"http://www.w3.org/2001/XMLSchema\">")) << r.out;
  EXPECT_TRUE(contains(r.out, "<xs:enumeration value=\"toy_target\">")) << r.out;
  EXPECT_TRUE(contains(r.out, "<xs:enumeration value=\"robot_model\">")) << r.out;  // the built-in type
  EXPECT_TRUE(contains(r.out, "<xs:attribute name=\"upper\" type=\"real\">")) << r.out;
  EXPECT_TRUE(contains(r.out, "<xs:simpleType name=\"vec3\">")) << r.out;
}

// The shipped composition example loads with the shipped plugins, its added level in place.
TEST(StrideCheck, TheComposedWalkingHierarchyIsValid) {
  const Outcome r = run(STRIDE_TEST_CONFIGS_DIR "/hrp2_walking_look_at_hand.xml");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto orientations = r.out.find(" orientations ");
  const auto gaze = r.out.find(" gaze ");
  const auto objectives = r.out.find(" objectives ");
  ASSERT_NE(gaze, std::string::npos) << r.out;
  EXPECT_LT(orientations, gaze) << r.out;
  EXPECT_LT(gaze, objectives) << r.out;
}

TEST(StrideCheck, SchematronHasTheRulesOfEachType) {
  const Outcome r = run("--schematron " STRIDE_TEST_DATA_DIR "/toy.xml");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "<schema xmlns=\"http://purl.oclc.org/dsdl/schematron\">")) << r.out;
  EXPECT_TRUE(contains(r.out, "&lt;term&gt; of type 'toy_box' requires the parameter 'upper' (real)")) << r.out;
  EXPECT_TRUE(contains(r.out, "&lt;term&gt; of type 'toy_target' has an attribute that is not one of its parameters; "
                              "expected one of: variable, target, frame"))
      << r.out;
}
