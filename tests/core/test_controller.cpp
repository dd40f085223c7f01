// The Controller on a hierarchy of toy plugins: assembled rows, solution against the solver called directly on
// the same rows and against the closed form, run-time changes, outputs, signals, failure policy, dump.
#include <stride/core/controller.hpp>
#include <stride/hqp/lexls_io.hpp>
#include <stride/hqp/solver.hpp>

#include "test_util.hpp"

#include <functional>
#include <limits>
#include <fstream>
#include <sstream>
#include <vector>

using namespace stride::core;
using stride::core::test::writeFile;
namespace hqp = stride::hqp;

namespace {

const double kInf = std::numeric_limits<double>::infinity();

ControllerOptions toyOptions() {
  ControllerOptions o;
  o.plugin_dirs = {STRIDE_TEST_PLUGIN_DIR};
  return o;
}

std::string toyFile() { return std::string(STRIDE_TEST_DATA_DIR) + "/toy.xml"; }

/// The rows of data/toy.xml, written by hand: x = [qdd (3); y (2)].
hqp::Hierarchy handWrittenToyHierarchy() {
  hqp::Hierarchy h;
  h.n = 5;
  h.has_bounds = true;
  h.bounds.reserve(3);
  h.bounds.count = 3;
  for (int i = 0; i < 3; ++i) {
    h.bounds.index[static_cast<std::size_t>(i)] = i;
    h.bounds.lb[i] = -1;
    h.bounds.ub[i] = 1;
  }
  h.levels.resize(2);
  auto& hard = h.levels[0];
  hard.reserve(3, 5);
  hard.rows = 3;
  hard.A.row(0) << 0, 0, 0, 1, 1;  // y0 + y1 ≤ 0.5
  hard.lb[0] = -kInf;
  hard.ub[0] = 0.5;
  hard.A.row(1) << 1, 0, 0, -1, 0;  // qdd0 = y0
  hard.A.row(2) << 0, 1, 0, 0, -1;  // qdd1 = y1
  auto& goals = h.levels[1];
  goals.reserve(5, 5);
  goals.rows = 5;
  goals.A.topLeftCorner(3, 3).setIdentity();  // qdd = (2, -0.3, 0.4)
  goals.lb.head(3) << 2, -0.3, 0.4;
  goals.ub.head(3) = goals.lb.head(3);
  goals.A(3, 3) = 0.5;  // 0.5 (y − (0.7, 0.6)) = 0
  goals.A(4, 4) = 0.5;
  goals.lb.segment(3, 2) << 0.35, 0.3;
  goals.ub.segment(3, 2) = goals.lb.segment(3, 2);
  return h;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(Controller, AssemblesTheRowsTheTermsDescribe) {
  Controller c(toyFile(), toyOptions());
  c.assemble(c.initialState(), 0.0);
  const hqp::Hierarchy& h = c.hierarchy();
  const hqp::Hierarchy ref = handWrittenToyHierarchy();
  ASSERT_EQ(h.n, 5);
  ASSERT_TRUE(h.has_bounds);
  ASSERT_EQ(h.bounds.count, 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(h.bounds.index[static_cast<std::size_t>(i)], ref.bounds.index[static_cast<std::size_t>(i)]);
    EXPECT_EQ(h.bounds.lb[i], -1.0);
    EXPECT_EQ(h.bounds.ub[i], 1.0);
  }
  ASSERT_EQ(h.levels.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    ASSERT_EQ(h.levels[k].rows, ref.levels[k].rows) << k;
    const int m = ref.levels[k].rows;
    EXPECT_TRUE(h.levels[k].A.topLeftCorner(m, 5).isApprox(ref.levels[k].A.topLeftCorner(m, 5))) << k;
    EXPECT_EQ(h.levels[k].lb.head(m), ref.levels[k].lb.head(m)) << k;
    EXPECT_EQ(h.levels[k].ub.head(m), ref.levels[k].ub.head(m)) << k;
    EXPECT_EQ(h.levels[k].weight.head(m), Eigen::VectorXd::Ones(m)) << k;
  }
  const auto levels = c.levels();
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_EQ(levels[0].bounds, 3);
  EXPECT_EQ(levels[1].equalities, 2);
  EXPECT_EQ(levels[1].inequalities, 1);
  EXPECT_EQ(levels[2].equalities, 5);
  const auto vars = c.variables();
  ASSERT_EQ(vars.size(), 2u);
  EXPECT_EQ(vars[0].name, "qdd");
  EXPECT_EQ(vars[1].name, "y");
  EXPECT_EQ(vars[1].offset, 3);
  EXPECT_EQ(vars[1].owner, "blocks");
  EXPECT_EQ(c.componentOrder(), (std::vector<std::string>{"robot", "blocks"}));
}

TEST(Controller, SolutionMatchesTheSolverOnTheSameRowsAndTheClosedForm) {
  Controller c(toyFile(), toyOptions());
  const CycleResult& r = c.update(c.initialState(), 0.0);
  ASSERT_EQ(r.status, CycleStatus::Solved) << r.message;

  hqp::Hierarchy ref = handWrittenToyHierarchy();
  hqp::Solver solver;
  solver.reserve(ref);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(5);
  const auto info = solver.solve(ref, x, false);
  ASSERT_EQ(info.status, hqp::SolveStatus::Solved) << info.message;
  EXPECT_LT((c.command() - x).norm(), 1e-12) << c.command().transpose() << " vs " << x.transpose();

  // Closed form (KKT by hand): the box holds qdd0 = 1, the sum row then gives y1 = −0.5, qdd2 is free: 0.4.
  Eigen::VectorXd expected(5);
  expected << 1, -0.5, 0.4, 1, -0.5;
  EXPECT_LT((c.command() - expected).norm(), 1e-9) << c.command().transpose();
  EXPECT_LT((c.value("qdd") - expected.head(3)).norm(), 1e-9);
  EXPECT_LT((c.value("y") - expected.tail(2)).norm(), 1e-9);
  EXPECT_EQ(r.variables, 5);
  EXPECT_GE(r.timing.total, r.timing.solve);
}

TEST(Controller, OutputsSignalsAndResiduals) {
  Controller c(toyFile(), toyOptions());
  c.update(c.initialState(), 0.0);
  EXPECT_LT((c.output("qdd_goal.doubled") - 2.0 * c.value("qdd")).norm(), 1e-15);
  Eigen::Vector3d target(2, -0.3, 0.4);
  EXPECT_LT((c.signal("qdd_goal.error") - (c.value("qdd") - target)).norm(), 1e-12);
  // An equality's residual is A x − b; the satisfied hard level has none.
  EXPECT_LT((c.signal("qdd_goal.residual") - (c.value("qdd") - target)).norm(), 1e-9);
  EXPECT_LT(c.signal("couple.residual").norm(), 1e-9);
  EXPECT_LT(c.signal("sum.residual").norm(), 1e-9);
  // The weight is divided out: residual of y_goal is y − target, not 0.5 (y − target).
  EXPECT_LT((c.signal("y_goal.residual") - (c.value("y") - Eigen::Vector2d(0.7, 0.6))).norm(), 1e-9);
  EXPECT_THROW(c.output("nobody.tau"), ConfigError);
}

TEST(Controller, BlockSizeChangesAtRunTimeWithoutRebuilding) {
  Controller c(toyFile(), toyOptions());
  c.update(c.initialState(), 0.0);
  c.setParameter("blocks", "size", 3);
  const auto& r = c.update(c.initialState(), 0.005);
  ASSERT_EQ(r.status, CycleStatus::Solved) << r.message;
  EXPECT_EQ(r.variables, 6);
  ASSERT_EQ(c.value("y").size(), 3);
  EXPECT_LT((c.value("y") - c.value("qdd")).norm(), 1e-9);  // coupling now has 3 rows
  EXPECT_LE(c.value("y").sum(), 0.5 + 1e-9);
  EXPECT_EQ(c.levels()[1].equalities, 3);
  c.setParameter("blocks", "size", 0);
  const auto& r0 = c.update(c.initialState(), 0.010);
  ASSERT_EQ(r0.status, CycleStatus::Solved) << r0.message;
  EXPECT_EQ(r0.variables, 3);
  EXPECT_LT((c.value("qdd") - Eigen::Vector3d(1, -0.3, 0.4)).norm(), 1e-9);  // only the box binds now
}

TEST(Controller, DeactivatingATermChangesTheSolutionNotTheStructure) {
  Controller c(toyFile(), toyOptions());
  c.setActive("qdd_goal", false);
  const auto& r = c.update(c.initialState(), 0.0);
  ASSERT_EQ(r.status, CycleStatus::Solved) << r.message;
  // min ‖y − (0.7, 0.6)‖ s.t. y0 + y1 ≤ 0.5: y = (0.3, 0.2).
  EXPECT_LT((c.value("y") - Eigen::Vector2d(0.3, 0.2)).norm(), 1e-9) << c.value("y").transpose();
  EXPECT_EQ(c.levels()[2].terms[0].rows, 0);
  EXPECT_FALSE(c.active("qdd_goal"));
  c.setActive("qdd_goal", true);
  c.update(c.initialState(), 0.005);
  EXPECT_LT((c.value("qdd") - Eigen::Vector3d(1, -0.5, 0.4)).norm(), 1e-9);
}

// An inactive term computes nothing: what it publishes reads NaN (a log or a viewer shows no stale value),
// and again its own values once it is back. What a term writes after the solve stays its own.
TEST(Controller, AnInactiveTermsSignalsReadNaNUntilItIsBack) {
  Controller c(toyFile(), toyOptions());
  const NamedVector& shift = c.namedVector("qdd_box.shift");  // written while the box is assembled
  const NamedVector& error = c.namedVector("qdd_goal.error");  // written by afterSolve, active or not
  c.update(c.initialState(), 0.0);
  c.update(c.initialState(), 0.005);
  ASSERT_TRUE(shift.data.head(shift.size).allFinite());
  EXPECT_EQ(shift.data[1], 3.0);  // its rows this cycle
  c.setActive("qdd_box", false);
  c.setActive("qdd_goal", false);
  c.update(c.initialState(), 0.01);
  EXPECT_TRUE(shift.data.head(shift.size).array().isNaN().all()) << shift.data.transpose();
  EXPECT_TRUE(error.data.head(error.size).allFinite()) << error.data.transpose();
  c.setActive("qdd_box", true);
  c.update(c.initialState(), 0.015);
  EXPECT_TRUE(shift.data.head(shift.size).allFinite()) << shift.data.transpose();
  EXPECT_EQ(shift.data[0], 0.0);  // no rows the cycle before
  EXPECT_EQ(shift.data[1], 3.0);
}

TEST(Controller, TermWeightsTradeObjectivesOnALevel) {
  Controller c(toyFile(), toyOptions());
  c.setParameter("sum", "upper", 10.0);  // the sum row no longer binds
  c.setWeight("y_goal", 3.0);
  c.update(c.initialState(), 0.0);
  // b: minimise (b + 0.3)² + 9 (b − 0.6)²  →  b = (−0.3 + 5.4)/10 = 0.51.
  EXPECT_NEAR(c.value("qdd")[1], 0.51, 1e-9);
  c.setLevelWeight("goals", 7.0);  // a common factor changes nothing on a strict level
  c.update(c.initialState(), 0.005);
  EXPECT_NEAR(c.value("qdd")[1], 0.51, 1e-9);
  EXPECT_THROW(c.setWeight("y_goal", 0.0), ConfigError);
  EXPECT_THROW(c.setLevelWeight("nope", 1.0), ConfigError);
}

TEST(Controller, HotStartReusesTheActiveSet) {
  Controller c(toyFile(), toyOptions());
  const int cold = c.update(c.initialState(), 0.0).iterations;
  const int warm = c.update(c.initialState(), 0.005).iterations;
  EXPECT_GT(cold, 0);
  EXPECT_EQ(warm, 0);
}

TEST(Controller, RunTimeParameterChangesAreChecked) {
  Controller c(toyFile(), toyOptions());
  c.setParameter("qdd_goal", "target", Eigen::VectorXd(Eigen::Vector3d(0.1, 0.2, 0.3)));
  c.update(c.initialState(), 0.0);
  EXPECT_NEAR(c.value("qdd")[2], 0.3, 1e-9);
  c.setParameterText("qdd_goal", "frame", "hand");
  try {
    c.setParameter("qdd_goal", "kp", 1.0);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.kind(), ConfigErrorKind::UnknownParameter);
    EXPECT_TRUE(contains(e.what(), "expected one of: variable, target, frame")) << e.what();
  }
  try {
    c.setParameter("qdd_goal", "frame", std::string("elbow"));
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.kind(), ConfigErrorKind::UnknownFrame);
  }
  try {
    c.setParameter("qdd_goal", "target", true);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.kind(), ConfigErrorKind::WrongType);
  }
  try {
    c.setParameter("qdd_goal", "target", Eigen::VectorXd(Eigen::VectorXd::Ones(1)));  // the term rejects it
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.kind(), ConfigErrorKind::InvalidValue);
    EXPECT_TRUE(contains(e.what(), "target too short")) << e.what();
  }
  EXPECT_EQ(std::get<Eigen::VectorXd>(c.parameter("qdd_goal", "target")).size(), 3);  // restored
  EXPECT_THROW(c.setParameter("blocks", "robot", std::string("x")), ConfigError);  // references are fixed
  EXPECT_THROW(c.setActive("nobody", false), ConfigError);
}

TEST(Controller, TermTimesAreMeasuredOnlyWhenAsked) {
  Controller c(toyFile(), toyOptions());
  auto total = [&] {
    double sum = 0.0;
    for (const auto& l : c.levels())
      for (const auto& t : l.terms) sum += t.assembly_time;
    return sum;
  };
  c.update(c.initialState(), 0.0);
  EXPECT_EQ(total(), 0.0);
  c.measureTermTimes(true);
  c.setActive("y_goal", false);
  c.update(c.initialState(), 0.005);
  EXPECT_GT(total(), 0.0);
  for (const auto& l : c.levels())
    for (const auto& t : l.terms) {
      EXPECT_GE(t.assembly_time, 0.0) << t.name;
      EXPECT_LT(t.assembly_time, c.lastResult().timing.total) << t.name;
      if (t.name == "y_goal") {
        EXPECT_EQ(t.assembly_time, 0.0);  // inactive: not assembled
      }
    }
  c.measureTermTimes(false);
  c.update(c.initialState(), 0.01);
  EXPECT_EQ(total(), 0.0);
}

// A misspelled name given to the run-time API gets the closest defined name as a hint.
TEST(Controller, RunTimeNamesThatAreMisspelledGetAHint) {
  Controller c(toyFile(), toyOptions());
  auto message = [](const std::function<void()>& call) {
    try {
      call();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_TRUE(contains(message([&] { c.setParameter("qdd_goal", "tagret", 1.0); }), "did you mean 'target'?"));
  EXPECT_TRUE(contains(message([&] { c.parameter("qdd_goal", "fram"); }), "did you mean 'frame'?"));
  EXPECT_TRUE(contains(message([&] { c.setParameter("qdd_gaol", "target", 1.0); }), "did you mean 'qdd_goal'?"));
  EXPECT_TRUE(contains(message([&] { c.setLevelWeight("goal", 1.0); }), "did you mean 'goals'?"));
  EXPECT_TRUE(contains(message([&] { c.setActive("y_gol", false); }), "did you mean 'y_goal'?"));
  const std::string far = message([&] { c.setLevelWeight("nope", 1.0); });
  EXPECT_TRUE(contains(far, "no level named 'nope'; defined: limits, hard, goals")) << far;
  EXPECT_FALSE(contains(far, "did you mean")) << far;
}

namespace {
std::string faultyXml(const std::string& policy) {
  return std::string("<stride>\n  <plugins path=\"") + STRIDE_TEST_PLUGIN_DIR + "\"><library name=\"stride_toy\"/></plugins>\n"
         "  <robot type=\"toy_robot\" damping=\"2\"/>\n"
         "  <failure policy=\"" + policy + "\"/>\n"
         "  <hierarchy>\n"
         "    <level name=\"limits\"><term type=\"toy_box\" variable=\"qdd\" lower=\"-1\" upper=\"1\"/></level>\n"
         "    <level name=\"goals\">\n"
         "      <term name=\"goal\" type=\"toy_target\" variable=\"qdd\" target=\"0.5 -0.5 0.25\"/>\n"
         "      <term name=\"fault\" type=\"toy_faulty\" variable=\"qdd\"/>\n"
         "    </level>\n  </hierarchy>\n</stride>\n";
}
}  // namespace

TEST(ControllerFailure, LastPolicyKeepsTheLastCommandAndCallsBack) {
  Controller c(writeFile("faulty_last.xml", faultyXml("last")));
  int calls = 0;
  std::string seen;
  c.onFailure([&](const CycleResult& r) {
    ++calls;
    seen = r.message;
  });
  ASSERT_EQ(c.update(c.initialState(), 0.0).status, CycleStatus::Solved);
  const Eigen::VectorXd good = c.command();
  c.setParameter("fault", "fail", true);
  const auto& r = c.update(c.initialState(), 0.005);
  EXPECT_EQ(r.status, CycleStatus::Fallback);
  EXPECT_TRUE(contains(r.message, "term 'fault' (")) << r.message;  // then its file:line
  EXPECT_TRUE(contains(r.message, ") threw while filling its rows: sensor value out of range")) << r.message;
  EXPECT_EQ(c.command(), good);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(seen, r.message);
  c.setParameter("fault", "fail", false);
  EXPECT_EQ(c.update(c.initialState(), 0.010).status, CycleStatus::Solved);
  EXPECT_EQ(calls, 1);
}

TEST(ControllerFailure, SafePolicyUsesEachBlocksSafeValue) {
  Controller c(writeFile("faulty_safe.xml", faultyXml("safe")));
  c.setParameter("fault", "fail", true);
  const RobotState s = c.initialState();
  const auto& r = c.update(s, 0.0);
  EXPECT_EQ(r.status, CycleStatus::Fallback);
  EXPECT_LT((c.value("qdd") + 2.0 * s.v).norm(), 1e-15);  // damping: −2 v
}

TEST(ControllerFailure, IterationCapWithSatisfiedCriticalLevelsIsDegradedNotSilent) {
  std::string xml = faultyXml("last");
  xml.replace(xml.find("<failure"), 0, "<solver max_iterations=\"1\"/>\n  ");
  xml.replace(xml.find("policy=\"last\""), 13, "policy=\"last\" critical_levels=\"0\"");
  Controller c(writeFile("capped.xml", xml));
  int calls = 0;
  c.onFailure([&](const CycleResult&) { ++calls; });
  c.setParameter("goal", "target", Eigen::VectorXd(Eigen::Vector3d(3, -3, 3)));  // needs 3 bound activations
  const auto& r = c.update(c.initialState(), 0.0);
  if (r.solver_status != hqp::SolveStatus::IterationLimit) GTEST_SKIP() << "the solver needed no second iteration";
  EXPECT_EQ(r.status, CycleStatus::Degraded);
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(contains(r.message, "iteration cap")) << r.message;
}

// A solve stopped at its cap with a critical level violated falls back, and the next cycle goes on from the
// working set it reached instead of starting cold again: with one change allowed per cycle, the three
// bound activations the target needs are made over three cycles and the fourth solves.
TEST(ControllerFailure, ASolveStoppedAtItsCapIsContinuedByTheNextCycle) {
  std::string xml = faultyXml("last");
  xml.replace(xml.find("<failure"), 0, "<solver max_iterations=\"1\"/>\n  ");
  xml.replace(xml.find("policy=\"last\""), 13, "policy=\"last\" critical_levels=\"2\"");
  Controller c(writeFile("capped_continued.xml", xml));
  c.setParameter("goal", "target", Eigen::VectorXd(Eigen::Vector3d(3, -3, 3)));  // every bound binds
  const RobotState s = c.initialState();
  for (int k = 0; k < 3; ++k) {
    const auto& r = c.update(s, 0.005 * k);
    ASSERT_EQ(r.solver_status, hqp::SolveStatus::IterationLimit) << "cycle " << k;
    EXPECT_EQ(r.status, CycleStatus::Fallback) << "cycle " << k;  // the goals level is violated
    EXPECT_TRUE(contains(r.message, "continues from its working set")) << r.message;
  }
  const auto& r = c.update(s, 0.015);
  EXPECT_EQ(r.solver_status, hqp::SolveStatus::Solved);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.status, CycleStatus::Solved);
  EXPECT_LT((c.value("qdd") - Eigen::Vector3d(1, -1, 1)).norm(), 1e-12);
}

namespace {
struct MemoryLogger final : Logger {
  std::vector<std::string> names;
  std::vector<Eigen::VectorXd> last;
  int cycles = 0;
  void declare(int id, const NamedVector& s) override {
    if (static_cast<int>(names.size()) <= id) names.resize(static_cast<std::size_t>(id) + 1), last.resize(names.size());
    names[static_cast<std::size_t>(id)] = s.owner + "." + s.name;
  }
  void beginCycle(double) override { ++cycles; }
  void record(int id, const Eigen::Ref<const Eigen::VectorXd>& v) override { last[static_cast<std::size_t>(id)] = v; }
};
}  // namespace

TEST(Controller, LoggerReceivesEverySignal) {
  Controller c(toyFile(), toyOptions());
  MemoryLogger log;
  c.setLogger(&log);
  c.update(c.initialState(), 0.0);
  c.update(c.initialState(), 0.005);
  EXPECT_EQ(log.cycles, 2);
  bool found = false;
  for (std::size_t i = 0; i < log.names.size(); ++i)
    if (log.names[i] == "qdd_goal.residual") {
      found = true;
      EXPECT_EQ(log.last[i], Eigen::VectorXd(c.signal("qdd_goal.residual")));
    }
  EXPECT_TRUE(found);
  c.setLogger(nullptr);
}

TEST(Controller, ProblemDumpIsReadableLexls) {
  Controller c(toyFile(), toyOptions());
  std::stringstream dump;
  c.setProblemDump(&dump);
  c.update(c.initialState(), 0.0);
  c.setProblemDump(nullptr);
  const std::string text = dump.str();
  ASSERT_FALSE(text.empty());
  const std::string body = text.substr(text.find('\n') + 1);  // skip our comment line
  std::istringstream in(body);
  stride::hqp::LexlsExtras extras;
  hqp::Hierarchy back = hqp::readLexls(in, "dump", &extras);
  hqp::Hierarchy ref = handWrittenToyHierarchy();
  ASSERT_EQ(back.n, 5);
  ASSERT_EQ(back.levels.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const int m = ref.levels[k].rows;
    ASSERT_EQ(back.levels[k].rows, m);
    EXPECT_TRUE(back.levels[k].A.topLeftCorner(m, 5).isApprox(ref.levels[k].A.topLeftCorner(m, 5)));
  }
}

// The dump holds each cycle as the solver received it (the hot-start active set and x guess, not the final
// ones): solving a dumped cycle again warm gives the controller's own solve back.
TEST(Controller, ProblemDumpReplaysTheSolveOfEachCycle) {
  const std::string path = (stride::core::test::tempDir() / "replay.lexls").string();
  std::vector<CycleResult> results;
  std::vector<Eigen::VectorXd> solutions;
  {
    Controller c(toyFile(), toyOptions());
    std::ofstream dump(path);
    c.setProblemDump(&dump);
    for (int k = 0; k < 3; ++k) {
      results.push_back(c.update(c.initialState(), 0.005 * k));
      solutions.push_back(c.value("qdd"));
    }
    c.setProblemDump(nullptr);
  }
  ASSERT_EQ(hqp::lexlsCycles(path), (std::vector<long>{0, 1, 2}));
  std::ifstream in(path);
  std::string line, headers;
  while (std::getline(in, line))
    if (line.rfind("# stride cycle ", 0) == 0) headers += line + "\n";
  EXPECT_NE(headers.find("# stride cycle 0 t=0 status=Solved iterations=" + std::to_string(results[0].iterations) +
                         " cold"),
            std::string::npos)
      << headers;
  EXPECT_NE(headers.find("# stride cycle 1 t=0.005 status=Solved iterations=" +
                         std::to_string(results[1].iterations) + " warm"),
            std::string::npos)
      << headers;
  for (long k = 0; k < 3; ++k) {
    stride::hqp::LexlsExtras extras;
    hqp::Hierarchy h = hqp::readLexlsCycle(path, k, &extras);
    ASSERT_TRUE(extras.sol_guess.has_value());
    ASSERT_TRUE(extras.solution.has_value());
    hqp::Solver s;
    s.reserve(h);
    Eigen::VectorXd x = *extras.sol_guess;
    const hqp::SolveInfo info = s.solve(h, x, k > 0);
    EXPECT_EQ(info.status, hqp::SolveStatus::Solved);
    EXPECT_EQ(info.iterations, results[static_cast<std::size_t>(k)].iterations) << "cycle " << k;
    EXPECT_LT((x - *extras.solution).norm(), 1e-12) << "cycle " << k;
    EXPECT_LT((x.head(solutions[static_cast<std::size_t>(k)].size()) - solutions[static_cast<std::size_t>(k)]).norm(),
              1e-12);
  }
}

#include <stride/core/csv_logger.hpp>

#include <fstream>

TEST(Controller, CsvLoggerWritesOneRowPerCycleWithEveryResidual) {
  const std::string path = (stride::core::test::tempDir() / "log.csv").string();
  {
    Controller c(toyFile(), toyOptions());
    CsvLogger log(path);
    c.setLogger(&log);
    c.update(c.initialState(), 0.0);
    c.update(c.initialState(), 0.005);
    c.setLogger(nullptr);
  }
  std::ifstream in(path);
  std::string header, row1, row2, extra;
  std::getline(in, header);
  std::getline(in, row1);
  std::getline(in, row2);
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header.rfind("time,", 0), 0u);
  EXPECT_TRUE(contains(header, "qdd_goal.residual[0]")) << header;
  EXPECT_TRUE(contains(header, "sum.residual")) << header;
  EXPECT_NEAR(std::stod(row2.substr(0, row2.find(','))), 0.005, 1e-15) << row2;
  const auto columns = [](const std::string& s) { return std::count(s.begin(), s.end(), ',') + 1; };
  EXPECT_EQ(columns(row1), columns(header));
}

TEST(Controller, ShiftActiveSetHookSeesLastCyclesRowsAndStatuses) {
  std::string xml = std::string("<stride>\n  <plugins path=\"") + STRIDE_TEST_PLUGIN_DIR +
                    "\"><library name=\"stride_toy\"/></plugins>\n  <robot type=\"toy_robot\"/>\n"
                    "  <components><component name=\"blocks\" type=\"toy_blocks\" size=\"2\"/></components>\n"
                    "  <hierarchy>\n"
                    "    <level name=\"limits\"><term name=\"ybox\" type=\"toy_box\" variable=\"y\" lower=\"-1\" upper=\"1\"/></level>\n"
                    "    <level name=\"goals\"><term name=\"g\" type=\"toy_target\" variable=\"y\" target=\"5 0 0 0\"/>"
                    "<term name=\"q\" type=\"toy_target\" variable=\"qdd\" target=\"0 0 0\"/></level>\n"
                    "  </hierarchy>\n</stride>\n";
  Controller c(writeFile("shift.xml", xml));
  c.update(c.initialState(), 0.0);  // y0 is pushed to its upper bound
  c.setParameter("blocks", "size", 3);
  c.update(c.initialState(), 0.005);
  const auto shift = c.signal("ybox.shift");
  EXPECT_EQ(shift[0], 2.0);  // rows last cycle
  EXPECT_EQ(shift[1], 3.0);  // rows now
  EXPECT_EQ(shift[2], static_cast<double>(hqp::RowStatus::Upper));  // y0 ended on its upper bound
  EXPECT_NEAR(c.value("y")[0], 1.0, 1e-12);
}
