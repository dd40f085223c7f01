// Malformed hierarchy files: every case gives a ConfigError of its own kind, with file:line, the element
// path and what was expected. Includes and overrides.
#include <stride/core/config.hpp>
#include <stride/core/controller.hpp>

#include "test_util.hpp"

#include <algorithm>

using namespace stride::core;
using stride::core::test::toyHeader;
using stride::core::test::writeFile;

namespace {

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// Loads `xml` (written to `name`) and returns the ConfigError; fails the test if none or another kind.
ConfigError configError(const std::string& name, const std::string& xml, ConfigErrorKind kind, int line) {
  const std::string file = writeFile(name, xml);
  try {
    Controller c(file);
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.kind(), kind) << e.what();
    EXPECT_EQ(e.where().file, file) << e.what();
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_TRUE(contains(e.what(), file + ":" + std::to_string(line) + ":")) << e.what();
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected a ConfigError, got: " << e.what();
    throw;
  }
  ADD_FAILURE() << "expected a ConfigError for " << name;
  throw std::runtime_error("no error");
}

/// toyHeader() + one level holding `terms` (first term on line 11) + the end.
std::string oneLevel(const std::string& terms) {
  return toyHeader() + "  <hierarchy>\n" +  // 9
         "    <level name=\"goals\">\n" +     // 10
         terms +                              // 11...
         "    </level>\n  </hierarchy>\n</stride>\n";
}

}  // namespace

TEST(ConfigErrors, BadSyntax) {
  const auto e = configError("syntax.xml", "<stride>\n  <hierarchy>\n    <level name=\"a\">\n  </hierarchy>\n</stride>\n",
                             ConfigErrorKind::Syntax, 3);  // tinyxml2 names the unclosed element
  EXPECT_TRUE(contains(e.what(), "syntax error"));
}

TEST(ConfigErrors, UnknownElementNamesWhatIsAllowed) {
  auto e = configError("unknown_top.xml", toyHeader() + "  <herarchy/>\n</stride>\n", ConfigErrorKind::UnknownElement, 9);
  EXPECT_TRUE(contains(e.what(), "<herarchy> is not a Stride element; expected one of")) << e.what();
  e = configError("unknown_level.xml", toyHeader() + "  <hierarchy>\n    <levle name=\"a\"/>\n  </hierarchy>\n</stride>\n",
                  ConfigErrorKind::UnknownElement, 10);
  EXPECT_TRUE(contains(e.what(), "/stride/hierarchy/levle[a]")) << e.what();
  EXPECT_TRUE(contains(e.what(), "expected <level name=")) << e.what();
  e = configError("unknown_attr.xml", toyHeader() + "  <solver max_iter=\"3\"/>\n</stride>\n",
                  ConfigErrorKind::UnknownElement, 9);
  EXPECT_TRUE(contains(e.what(), "attribute 'max_iter' is not allowed on <solver>; expected: max_iterations")) << e.what();
}

TEST(ConfigErrors, BudgetClockIsWallOrThread) {
  const auto e = configError("budget_clock.xml", toyHeader() + "  <solver time_budget=\"0.001\" budget_clock=\"cpu\"/>\n</stride>\n",
                             ConfigErrorKind::InvalidValue, 9);
  EXPECT_TRUE(contains(e.what(), "budget_clock must be \"wall\" or \"thread\", got \"cpu\"")) << e.what();
}

TEST(ConfigErrors, WarmStartIsPathOrPlain) {
  const auto e = configError("warm_start.xml", toyHeader() + "  <solver warm_start=\"hot\"/>\n</stride>\n",
                             ConfigErrorKind::InvalidValue, 9);
  EXPECT_TRUE(contains(e.what(), "warm_start must be \"path\" or \"plain\", got \"hot\"")) << e.what();
}

TEST(ConfigErrors, RankToleranceIsBetweenZeroAndOne) {
  for (const char* bad : {"0", "1", "-1e-12", "2"}) {
    const auto e = configError("rank_tolerance.xml", toyHeader() + "  <solver rank_tolerance=\"" + bad + "\"/>\n</stride>\n",
                               ConfigErrorKind::InvalidValue, 9);
    EXPECT_TRUE(contains(e.what(), "rank_tolerance must be in (0, 1)")) << e.what();
  }
  configError("rank_tolerance_text.xml", toyHeader() + "  <solver rank_tolerance=\"small\"/>\n</stride>\n",
              ConfigErrorKind::WrongType, 9);
}

TEST(ConfigSolver, TheRankToleranceReachesTheSolver) {
  const std::string level = "  <hierarchy>\n    <level name=\"goals\">\n"
                            "      <term name=\"t\" type=\"toy_target\" variable=\"qdd\" target=\"1 2 3\"/>\n"
                            "    </level>\n  </hierarchy>\n</stride>\n";
  const Controller with(writeFile("rank_set.xml", toyHeader() + "  <solver rank_tolerance=\"1e-10\"/>\n" + level));
  EXPECT_EQ(with.solver().settings().rank_tolerance, 1e-10);
  const Controller without(writeFile("rank_default.xml", toyHeader() + level));
  EXPECT_EQ(without.solver().settings().rank_tolerance, stride::hqp::SolverSettings{}.rank_tolerance);
}

TEST(ConfigErrors, UnknownParameterListsTheDeclaredOnes) {
  const auto e = configError("unknown_param.xml",
                             oneLevel("      <term name=\"t\" type=\"toy_target\" variable=\"qdd\" target=\"1 2 3\" tagret=\"1\"/>\n"),
                             ConfigErrorKind::UnknownParameter, 11);
  EXPECT_TRUE(contains(e.what(), "/stride/hierarchy/level[goals]/term[t]/@tagret")) << e.what();
  EXPECT_TRUE(contains(e.what(), "type 'toy_target' has no parameter 'tagret'; expected one of: variable, target, frame"))
      << e.what();
  EXPECT_TRUE(contains(e.what(), "; did you mean 'target'?")) << e.what();
}

TEST(ConfigErrors, WrongTypeSaysWhatWasExpected) {
  auto e = configError("wrong_type.xml",
                       oneLevel("      <term name=\"t\" type=\"toy_box\" variable=\"qdd\" lower=\"-1\" upper=\"one\"/>\n"),
                       ConfigErrorKind::WrongType, 11);
  EXPECT_TRUE(contains(e.what(), "parameter 'upper' (real, live): upper bound: expected a real number, got 'one'")) << e.what();
  e = configError("wrong_type_attr.xml",
                  oneLevel("      <term name=\"t\" type=\"toy_target\" variable=\"qdd\" target=\"1 2 3\" weight=\"heavy\"/>\n"),
                  ConfigErrorKind::WrongType, 11);
  EXPECT_TRUE(contains(e.what(), "weight: expected a real number")) << e.what();
}

TEST(ConfigErrors, MissingRequiredValue) {
  const auto e = configError("missing.xml", oneLevel("      <term name=\"t\" type=\"toy_target\" variable=\"qdd\"/>\n"),
                             ConfigErrorKind::MissingValue, 11);
  EXPECT_TRUE(contains(e.what(), "requires the parameter 'target' (vector, live)")) << e.what();
  const auto f = configError("missing_type.xml", oneLevel("      <term name=\"t\" variable=\"qdd\"/>\n"),
                             ConfigErrorKind::MissingValue, 11);
  EXPECT_TRUE(contains(f.what(), "<term> needs the attribute type=")) << f.what();
}

TEST(ConfigErrors, DuplicateNames) {
  auto e = configError("dup_term.xml",
                       oneLevel("      <term name=\"t\" type=\"toy_target\" variable=\"qdd\" target=\"1 2 3\"/>\n"
                                "      <term name=\"t\" type=\"toy_target\" variable=\"y\" target=\"1 2 3 4\"/>\n"),
                       ConfigErrorKind::DuplicateName, 12);
  EXPECT_TRUE(contains(e.what(), "the name 't' is already used at")) << e.what();
  e = configError("dup_level.xml",
                  toyHeader() + "  <hierarchy>\n    <level name=\"a\"><term type=\"toy_target\" variable=\"qdd\" target=\"1 2 3\"/></level>\n"
                                "    <level name=\"a\"><term name=\"u\" type=\"toy_target\" variable=\"qdd\" target=\"1 2 3\"/></level>\n"
                                "  </hierarchy>\n</stride>\n",
                  ConfigErrorKind::DuplicateName, 11);
  EXPECT_TRUE(contains(e.what(), "level 'a' is defined twice")) << e.what();
  e = configError("dup_param.xml",
                  oneLevel("      <term name=\"t\" type=\"toy_target\" variable=\"qdd\" target=\"1 2 3\">\n"
                           "        <param name=\"target\">3 2 1</param>\n      </term>\n"),
                  ConfigErrorKind::DuplicateName, 12);
  EXPECT_TRUE(contains(e.what(), "parameter 'target' is given twice")) << e.what();
}

TEST(ConfigErrors, UnknownFrameListsTheRobotsFrames) {
  const auto e = configError("frame.xml",
                             oneLevel("      <term name=\"t\" type=\"toy_target\" variable=\"qdd\" target=\"1 2 3\" frame=\"elbow\"/>\n"),
                             ConfigErrorKind::UnknownFrame, 11);
  EXPECT_TRUE(contains(e.what(), "names the frame 'elbow', which the robot 'robot' does not have; frames: base, hand, foot"))
      << e.what();
  EXPECT_FALSE(contains(e.what(), "did you mean")) << e.what();  // no frame is close to 'elbow'
  const auto f = configError("frame_typo.xml",
                             oneLevel("      <term name=\"t\" type=\"toy_target\" variable=\"qdd\" target=\"1 2 3\" frame=\"hnad\"/>\n"),
                             ConfigErrorKind::UnknownFrame, 11);
  EXPECT_TRUE(contains(f.what(), "frames: base, hand, foot; did you mean 'hand'?")) << f.what();
}

TEST(ConfigErrors, EmptyLevel) {
  auto e = configError("empty.xml", toyHeader() + "  <hierarchy>\n    <level name=\"nothing\"/>\n  </hierarchy>\n</stride>\n",
                       ConfigErrorKind::EmptyLevel, 10);
  EXPECT_TRUE(contains(e.what(), "level 'nothing' has no <term>")) << e.what();
  e = configError("zero_rows.xml", oneLevel("      <term name=\"t\" type=\"toy_all_types\" needed=\"1\"/>\n"),
                  ConfigErrorKind::EmptyLevel, 10);
  EXPECT_TRUE(contains(e.what(), "its terms declare no rows")) << e.what();
}

TEST(ConfigErrors, UnknownAndWrongComponent) {
  auto e = configError("unknown_component.xml", oneLevel("      <term name=\"s\" type=\"toy_sum\" source=\"wrenches\" upper=\"1\"/>\n"),
                       ConfigErrorKind::UnknownComponent, 11);
  EXPECT_TRUE(contains(e.what(), "names the component 'wrenches', which is not declared; components: robot, blocks"))
      << e.what();
  EXPECT_FALSE(contains(e.what(), "did you mean")) << e.what();
  e = configError("component_typo.xml", oneLevel("      <term name=\"s\" type=\"toy_sum\" source=\"blokcs\" upper=\"1\"/>\n"),
                  ConfigErrorKind::UnknownComponent, 11);
  EXPECT_TRUE(contains(e.what(), "components: robot, blocks; did you mean 'blocks'?")) << e.what();
  e = configError("wrong_component.xml", oneLevel("      <term name=\"s\" type=\"toy_sum\" source=\"robot\" upper=\"1\"/>\n"),
                  ConfigErrorKind::WrongComponentType, 11);
  EXPECT_TRUE(contains(e.what(), "component 'robot' is of type 'toy_robot'")) << e.what();
  EXPECT_TRUE(contains(e.what(), "does not provide toy::ToyBlocks")) << e.what();
}

TEST(ConfigErrors, DependencyCycleIsReportedBeforeAnythingIsBuilt) {
  const std::string xml = std::string("<stride>\n  <plugins path=\"") + STRIDE_TEST_PLUGIN_DIR +
                          "\"><library name=\"stride_toy\"/></plugins>\n"
                          "  <robot type=\"toy_robot\"/>\n"
                          "  <components>\n"
                          "    <component name=\"b1\" type=\"toy_blocks\" robot=\"b2\" block=\"y1\"/>\n"  // 5
                          "    <component name=\"b2\" type=\"toy_blocks\" robot=\"b1\" block=\"y2\"/>\n"  // 6
                          "  </components>\n"
                          "  <hierarchy><level name=\"a\"><term type=\"toy_target\" variable=\"qdd\" target=\"1 2 3\"/></level></hierarchy>\n"
                          "</stride>\n";
  const auto e = configError("cycle.xml", xml, ConfigErrorKind::DependencyCycle, 5);
  EXPECT_TRUE(contains(e.what(), "b1 -> b2 -> b1")) << e.what();
}

TEST(ConfigErrors, AComponentNamingAMisspelledComponentGetsAHint) {
  const std::string xml = std::string("<stride>\n  <plugins path=\"") + STRIDE_TEST_PLUGIN_DIR +
                          "\"><library name=\"stride_toy\"/></plugins>\n"
                          "  <robot type=\"toy_robot\"/>\n"
                          "  <components>\n"
                          "    <component name=\"b1\" type=\"toy_blocks\" robot=\"robto\" block=\"y1\"/>\n"  // 5
                          "  </components>\n"
                          "  <hierarchy><level name=\"a\"><term type=\"toy_target\" variable=\"qdd\" target=\"1 2 3\"/></level></hierarchy>\n"
                          "</stride>\n";
  const auto e = configError("component_ref_typo.xml", xml, ConfigErrorKind::UnknownComponent, 5);
  EXPECT_TRUE(contains(e.what(), "names the component 'robto', which is not declared; components: robot, b1; did you mean 'robot'?"))
      << e.what();
}

TEST(ConfigErrors, UnknownVariableListsTheBlocks) {
  const auto e = configError("variable.xml", oneLevel("      <term name=\"t\" type=\"toy_target\" variable=\"wrench\" target=\"1 2 3\"/>\n"),
                             ConfigErrorKind::UnknownVariable, 11);
  EXPECT_TRUE(contains(e.what(), "uses the variable block 'wrench', which no component declares; declared blocks: qdd, y"))
      << e.what();
}

TEST(ConfigErrors, PluginRejectsAValue) {
  const auto e = configError("invalid.xml", oneLevel("      <term name=\"t\" type=\"toy_target\" variable=\"y\" target=\"1 2\"/>\n"),
                             ConfigErrorKind::InvalidValue, 11);
  EXPECT_TRUE(contains(e.what(), "term 't' (type toy_target): target needs at least 4 values")) << e.what();
}

TEST(ConfigErrors, ParamElementsAreReadLikeAttributes) {
  const std::string file = writeFile("param_elements.xml", oneLevel("      <term name=\"t\" type=\"toy_target\" variable=\"qdd\">\n"
                                                                     "        <param name=\"target\">1 2 3</param>\n"
                                                                     "        <param name=\"frame\" value=\"hand\"/>\n"
                                                                     "      </term>\n"));
  Controller c(file);
  EXPECT_EQ(std::get<Eigen::VectorXd>(c.parameter("t", "target"))[2], 3.0);
  EXPECT_EQ(std::get<std::string>(c.parameter("t", "frame")), "hand");
}

// ---- includes and overrides ----------------------------------------------------------------------------------

namespace {
std::string baseHierarchy() {
  return toyHeader() +
         "  <hierarchy>\n"
         "    <level name=\"limits\"><term name=\"box\" type=\"toy_box\" variable=\"qdd\" lower=\"-1\" upper=\"1\"/></level>\n"
         "    <level name=\"goals\">\n"
         "      <term name=\"hand\" type=\"toy_target\" variable=\"qdd\" target=\"0.1 0.2 0.3\" weight=\"2\"/>\n"
         "    </level>\n"
         "  </hierarchy>\n</stride>\n";
}
}  // namespace

TEST(ConfigInclude, ScenarioReusesAHierarchyAndChangesTwoValues) {
  writeFile("inc/base.xml", baseHierarchy());
  const std::string scenario = writeFile("inc/scenario.xml",
                                         "<stride>\n"
                                         "  <include file=\"base.xml\"/>\n"
                                         "  <override name=\"hand\" target=\"1 2 3\" weight=\"0.5\"/>\n"
                                         "  <override name=\"box\"><param name=\"upper\">2</param></override>\n"
                                         "  <override level=\"goals\" weight=\"3\"/>\n"
                                         "</stride>\n");
  Controller c(scenario);
  EXPECT_EQ(std::get<Eigen::VectorXd>(c.parameter("hand", "target"))[1], 2.0);
  EXPECT_EQ(std::get<double>(c.parameter("box", "upper")), 2.0);
  EXPECT_EQ(std::get<double>(c.parameter("box", "lower")), -1.0);
  const auto levels = c.levels();
  ASSERT_EQ(levels.size(), 2u);
  EXPECT_EQ(levels[1].weight, 3.0);
  EXPECT_EQ(levels[1].terms[0].weight, 0.5);
}

// The document keeps each included file's text as read; read again with those texts, it is the same
// document whatever the file holds now (a recorded session rerun), and without them it reads the file.
TEST(ConfigInclude, TheTextsReadAreKeptAndReadAgainInsteadOfTheFiles) {
  const std::string base = writeFile("inc_texts/base.xml", baseHierarchy());
  const std::string top = "<stride>\n  <include file=\"base.xml\"/>\n</stride>\n";
  const std::string as = (std::filesystem::path(base).parent_path() / "top.xml").string();
  const ConfigDocument first = parseConfigString(top, as);
  ASSERT_EQ(first.included.size(), 1u);
  EXPECT_EQ(first.included[0].path, std::filesystem::weakly_canonical(base).string());
  EXPECT_EQ(first.included[0].text, baseHierarchy());
  std::string changed = baseHierarchy();
  const std::string target = "target=\"0.1 0.2 0.3\"";
  changed.replace(changed.find(target), target.size(), "target=\"7 8 9\"");
  writeFile("inc_texts/base.xml", changed);
  EXPECT_EQ(std::get<Eigen::VectorXd>(Controller(parseConfigString(top, as)).parameter("hand", "target"))[0], 7.0);
  const ConfigDocument again = parseConfigString(top, as, first.included);
  EXPECT_EQ(std::get<Eigen::VectorXd>(Controller(ConfigDocument(again)).parameter("hand", "target"))[0], 0.1);
  ASSERT_EQ(again.included.size(), 1u);
  EXPECT_EQ(again.included[0].text, baseHierarchy());  // what it read: the given text
}

TEST(ConfigInclude, OverrideOfAnUnknownNameIsLocatedInTheScenario) {
  writeFile("inc2/base.xml", baseHierarchy());
  const auto e = configError("inc2/scenario.xml",
                             "<stride>\n  <include file=\"base.xml\"/>\n  <override name=\"hnad\" kp=\"1\"/>\n</stride>\n",
                             ConfigErrorKind::UnknownName, 3);
  EXPECT_TRUE(contains(e.what(), "no term or component named 'hnad'")) << e.what();
  EXPECT_TRUE(contains(e.what(), "robot, blocks, box, hand; did you mean 'hand'?")) << e.what();
}

TEST(ConfigInclude, OverrideOfAMisspelledLevelSuggestsTheLevel) {
  writeFile("inc8/base.xml", baseHierarchy());
  const auto e = configError("inc8/scenario.xml",
                             "<stride>\n  <include file=\"base.xml\"/>\n  <override level=\"goal\" weight=\"2\"/>\n</stride>\n",
                             ConfigErrorKind::UnknownName, 3);
  EXPECT_TRUE(contains(e.what(), "no level named 'goal' to override")) << e.what();
  EXPECT_TRUE(contains(e.what(), "levels: limits, goals; did you mean 'goals'?")) << e.what();
}

TEST(ConfigInclude, OverrideWithAnUnknownParameterIsLocatedAtTheOverride) {
  writeFile("inc3/base.xml", baseHierarchy());
  const auto e = configError("inc3/scenario.xml",
                             "<stride>\n  <include file=\"base.xml\"/>\n  <override name=\"hand\" kp=\"1\"/>\n</stride>\n",
                             ConfigErrorKind::UnknownParameter, 3);
  EXPECT_TRUE(contains(e.what(), "has no parameter 'kp'")) << e.what();
}

// A level override takes a weight only: a child element (a term meant to be added, a typo) is an error at
// the child's line, not dropped.
TEST(ConfigInclude, ALevelOverrideWithAChildElementIsAnErrorAtTheChild) {
  writeFile("inc5/base.xml", baseHierarchy());
  for (const std::string child : {"<term name=\"extra\" type=\"toy_target\" variable=\"qdd\" target=\"1 2 3\"/>", "<foo/>"}) {
    const auto e = configError("inc5/scenario.xml",
                               "<stride>\n  <include file=\"base.xml\"/>\n  <override level=\"goals\">\n    " + child +
                                   "\n  </override>\n</stride>\n",
                               ConfigErrorKind::UnknownElement, 4);
    EXPECT_TRUE(contains(e.what(), "<override level> takes only a weight attribute, found the element <")) << e.what();
  }
}

TEST(ConfigInclude, ErrorsInsideAnIncludedFileNameThatFile) {
  const std::string base = writeFile("inc4/base.xml", toyHeader() + "  <hierarchy>\n    <level name=\"a\">\n"
                                                                     "      <term type=\"toy_target\" variable=\"qdd\" target=\"x\"/>\n"
                                                                     "    </level>\n  </hierarchy>\n</stride>\n");
  const std::string scenario = writeFile("inc4/scenario.xml", "<stride>\n  <include file=\"base.xml\"/>\n</stride>\n");
  try {
    Controller c(scenario);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.kind(), ConfigErrorKind::WrongType);
    EXPECT_EQ(e.where().file, base);
    EXPECT_EQ(e.where().line, 11);
  }
}

TEST(ConfigInclude, MissingAndCyclicIncludes) {
  auto e = configError("inc5/a.xml", "<stride>\n  <include file=\"missing.xml\"/>\n</stride>\n", ConfigErrorKind::Include, 2);
  EXPECT_TRUE(contains(e.what(), "cannot read include file")) << e.what();
  const std::string b = writeFile("inc6/b.xml", "<stride>\n  <include file=\"a.xml\"/>\n</stride>\n");
  const std::string a = writeFile("inc6/a.xml", "<stride>\n\n  <include file=\"b.xml\"/>\n</stride>\n");
  try {
    Controller c(a);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& err) {
    EXPECT_EQ(err.kind(), ConfigErrorKind::Include);
    EXPECT_EQ(err.where().file, b);  // the include that closes the cycle
    EXPECT_EQ(err.where().line, 2);
    EXPECT_TRUE(contains(err.what(), "includes itself")) << err.what();
  }
}

TEST(ConfigInclude, SecondHierarchyIsRefused) {
  writeFile("inc7/base.xml", baseHierarchy());
  const auto e = configError("inc7/scenario.xml",
                             "<stride>\n  <include file=\"base.xml\"/>\n  <hierarchy>\n"
                             "    <level name=\"x\"><term name=\"q\" type=\"toy_target\" variable=\"qdd\" target=\"1 2 3\"/></level>\n"
                             "  </hierarchy>\n</stride>\n",
                             ConfigErrorKind::DuplicateName, 3);
  EXPECT_TRUE(contains(e.what(), "a second <hierarchy>")) << e.what();
}

// ---- composition: levels and terms added to an included hierarchy -------------------------------------------

namespace {

/// A scenario that includes base.xml (written next to it) and then holds `body` (first line of body: 3).
std::string composed(const std::string& dir, const std::string& body) {
  writeFile(dir + "/base.xml", baseHierarchy());
  return "<stride>\n  <include file=\"base.xml\"/>\n" + body + "</stride>\n";
}

std::string target(const std::string& name) {
  return "<term name=\"" + name + "\" type=\"toy_target\" variable=\"qdd\" target=\"1 2 3\"/>";
}

std::vector<std::string> levelNames(const Controller& c) {
  std::vector<std::string> names;
  for (const auto& l : c.levels()) names.push_back(l.name);
  return names;
}

std::vector<std::string> termNames(const LevelSummary& l) {
  std::vector<std::string> names;
  for (const auto& t : l.terms) names.push_back(t.name);
  return names;
}

}  // namespace

TEST(ConfigCompose, LevelsGoBeforeOrAfterANamedLevelAndTermsAtTheEndOfOne) {
  const std::string file = writeFile("comp1/scenario.xml",
                                     composed("comp1", "  <level name=\"first\" before=\"limits\">" + target("a") + "</level>\n"
                                                       "  <level name=\"middle\" after=\"limits\" weight=\"2\">" + target("b") + target("c") + "</level>\n"
                                                       "  <level name=\"last\" after=\"goals\">" + target("d") + "</level>\n"
                                                       "  <extend level=\"goals\">" + target("e") + "</extend>\n"
                                                       "  <extend level=\"middle\">" + target("f") + "</extend>\n"
                                                       "  <override name=\"e\" target=\"4 5 6\" weight=\"3\"/>\n"));
  Controller c(file);
  EXPECT_EQ(levelNames(c), (std::vector<std::string>{"first", "limits", "middle", "goals", "last"}));
  const auto levels = c.levels();
  EXPECT_EQ(termNames(levels[2]), (std::vector<std::string>{"b", "c", "f"}));
  EXPECT_EQ(levels[2].weight, 2.0);
  EXPECT_EQ(termNames(levels[3]), (std::vector<std::string>{"hand", "e"}));
  EXPECT_EQ(levels[3].terms[1].weight, 3.0);  // an override applies to an added term like to any other
  EXPECT_EQ(std::get<Eigen::VectorXd>(c.parameter("e", "target"))[2], 6.0);
  EXPECT_EQ(termNames(levels[1]), (std::vector<std::string>{"box"}));
}

TEST(ConfigCompose, AddedElementsCarryTheirOwnFileAndLine) {
  const ConfigDocument doc = parseConfigString(composed("comp2", "  <level name=\"x\" after=\"goals\">\n    " + target("a") +
                                                                      "\n  </level>\n  <extend level=\"limits\">\n    " + target("b") +
                                                                      "\n  </extend>\n"),
                                               (test::tempDir() / "comp2/scenario.xml").string());
  ASSERT_EQ(doc.levels.size(), 3u);
  EXPECT_EQ(doc.levels[2].where.line, 3);
  EXPECT_EQ(doc.levels[2].where.path, "/stride/level[x]");
  EXPECT_EQ(doc.levels[2].terms[0].where.line, 4);
  EXPECT_EQ(doc.levels[2].terms[0].where.path, "/stride/level[x]/term[a]");
  EXPECT_EQ(doc.levels[0].terms[1].where.line, 7);
  EXPECT_EQ(doc.levels[0].terms[1].where.path, "/stride/extend[limits]/term[b]");
  EXPECT_EQ(doc.levels[0].terms[1].where.file, (test::tempDir() / "comp2/scenario.xml").string());
}

TEST(ConfigCompose, AnUnknownLevelIsListedWithAHint) {
  auto e = configError("comp3/a.xml", composed("comp3", "  <level name=\"x\" after=\"goal\">" + target("a") + "</level>\n"),
                       ConfigErrorKind::UnknownName, 3);
  EXPECT_TRUE(contains(e.what(), "/stride/level[x]: unknown name: no level named 'goal' to put this level after")) << e.what();
  EXPECT_TRUE(contains(e.what(), "levels: limits, goals; did you mean 'goals'?")) << e.what();
  e = configError("comp3/b.xml", composed("comp3", "  <extend level=\"limts\">" + target("a") + "</extend>\n"),
                  ConfigErrorKind::UnknownName, 3);
  EXPECT_TRUE(contains(e.what(), "/stride/extend[limts]: unknown name: no level named 'limts' to extend")) << e.what();
  EXPECT_TRUE(contains(e.what(), "did you mean 'limits'?")) << e.what();
  // Levels are those defined above: a file without a hierarchy (yet) has none.
  e = configError("comp3/c.xml", toyHeader() + "  <level name=\"x\" before=\"goals\">" + target("a") + "</level>\n</stride>\n",
                  ConfigErrorKind::UnknownName, 9);
  EXPECT_TRUE(contains(e.what(), "levels: (none)")) << e.what();
}

TEST(ConfigCompose, AnAddedLevelNeedsExactlyOnePlace) {
  for (const std::string place : {"", " before=\"goals\" after=\"limits\""}) {
    const auto e = configError("comp4/a.xml", composed("comp4", "  <level name=\"x\"" + place + ">" + target("a") + "</level>\n"),
                               ConfigErrorKind::MissingValue, 3);
    EXPECT_TRUE(contains(e.what(), "needs exactly one of before=\"LEVEL\" or after=\"LEVEL\"")) << e.what();
  }
}

TEST(ConfigCompose, DuplicateLevelAndTermNamesAreRefused) {
  auto e = configError("comp5/a.xml", composed("comp5", "  <level name=\"goals\" after=\"limits\">" + target("a") + "</level>\n"),
                       ConfigErrorKind::DuplicateName, 3);
  EXPECT_TRUE(contains(e.what(), "level 'goals' is defined twice (also at ")) << e.what();
  EXPECT_TRUE(contains(e.what(), "comp5/base.xml:11")) << e.what();
  e = configError("comp5/b.xml", composed("comp5", "  <extend level=\"goals\">\n    " + target("hand") + "\n  </extend>\n"),
                  ConfigErrorKind::DuplicateName, 4);
  EXPECT_TRUE(contains(e.what(), "the name 'hand' is already used at")) << e.what();
}

TEST(ConfigCompose, AChildItCannotTakeIsAnErrorAtTheChild) {
  auto e = configError("comp6/a.xml", composed("comp6", "  <level name=\"x\" after=\"goals\">\n    <param name=\"kp\">1</param>\n  </level>\n"),
                       ConfigErrorKind::UnknownElement, 4);
  EXPECT_TRUE(contains(e.what(), "<param> is not allowed inside <level>; expected <term name=\"...\" type=\"...\">")) << e.what();
  e = configError("comp6/b.xml", composed("comp6", "  <extend level=\"goals\">\n    <level name=\"y\"/>\n  </extend>\n"),
                  ConfigErrorKind::UnknownElement, 4);
  EXPECT_TRUE(contains(e.what(), "<level> is not allowed inside <extend>; expected <term")) << e.what();
}

TEST(ConfigCompose, UnknownAttributesAndEmptyAdditionsAreRefused) {
  auto e = configError("comp7/a.xml", composed("comp7", "  <extend level=\"goals\" weight=\"2\">" + target("a") + "</extend>\n"),
                       ConfigErrorKind::UnknownElement, 3);
  EXPECT_TRUE(contains(e.what(), "attribute 'weight' is not allowed on <extend>; expected: level")) << e.what();
  e = configError("comp7/b.xml", composed("comp7", "  <level name=\"x\" after=\"goals\" active=\"false\">" + target("a") + "</level>\n"),
                  ConfigErrorKind::UnknownElement, 3);
  EXPECT_TRUE(contains(e.what(), "attribute 'active' is not allowed on <level>; expected: name, weight, before, after")) << e.what();
  e = configError("comp7/c.xml", composed("comp7", "  <extend level=\"goals\"/>\n"), ConfigErrorKind::EmptyLevel, 3);
  EXPECT_TRUE(contains(e.what(), "<extend level=\"goals\"> has no <term>")) << e.what();
  e = configError("comp7/d.xml", composed("comp7", "  <level name=\"x\" after=\"goals\"/>\n"), ConfigErrorKind::EmptyLevel, 3);
  EXPECT_TRUE(contains(e.what(), "level 'x' has no <term>")) << e.what();
  e = configError("comp7/e.xml", composed("comp7", "  <extend/>\n"), ConfigErrorKind::MissingValue, 3);
  EXPECT_TRUE(contains(e.what(), "<extend> needs the attribute level=")) << e.what();
}

// The shipped example: the walking hierarchy with a gaze level added before its objectives.
TEST(ConfigCompose, TheShippedExampleAddsALevelToTheWalkingHierarchy) {
  const ConfigDocument base = parseConfigFile(STRIDE_TEST_CONFIGS_DIR "/hrp2_walking.xml");
  const ConfigDocument doc = parseConfigFile(STRIDE_TEST_CONFIGS_DIR "/hrp2_walking_look_at_hand.xml");
  ASSERT_EQ(doc.levels.size(), base.levels.size() + 1);
  std::vector<std::string> expected;
  for (const auto& l : base.levels) expected.push_back(l.name);
  const auto objectives = std::find(expected.begin(), expected.end(), "objectives");
  ASSERT_NE(objectives, expected.end());
  expected.insert(objectives, "gaze");
  std::vector<std::string> got;
  for (const auto& l : doc.levels) got.push_back(l.name);
  EXPECT_EQ(got, expected);
}

TEST(ConfigErrors, LatencyNeedsARobotThatPredictsItsState) {
  // toyHeader() has 8 lines; <latency> is line 9.
  const std::string xml = toyHeader() + "  <latency periods=\"1\"/>\n" +
                          "  <hierarchy>\n    <level name=\"goals\">\n"
                          "      <term name=\"g\" type=\"toy_target\" variable=\"qdd\" target=\"0 0 0\"/>\n"
                          "    </level>\n  </hierarchy>\n</stride>\n";
  const auto e = configError("latency_toy.xml", xml, ConfigErrorKind::InvalidValue, 9);
  EXPECT_TRUE(contains(e.what(), "type 'toy_robot' does not")) << e.what();
}
