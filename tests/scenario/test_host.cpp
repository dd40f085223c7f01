// The host loop end to end on the stand scenario (toy standing hierarchy): the ODE engine with the torque
// held over 5 ms does not fall, summary.json has its fields with sane values, and runs are deterministic.
#include <stride/sim/host.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace stride::sim;

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The raw JSON token after `"key": ` at the top level of summary.json (numbers, true/false/null, or the
/// start of an object/array).
std::string jsonToken(const std::string& json, const std::string& key) {
  const std::string k = "\"" + key + "\": ";
  const auto at = json.find(k);
  if (at == std::string::npos) return "<missing>";
  const auto start = at + k.size();
  const auto end = json.find_first_of(",\n}", start);
  return json.substr(start, end - start);
}

double jsonNumber(const std::string& json, const std::string& key) { return std::stod(jsonToken(json, key)); }

Scenario stand() { return loadScenario(std::string(STRIDE_FIXTURE_DIR) + "/stand_toy.xml"); }

RunOptions options(const std::string& dir, EngineKind engine, double duration) {
  RunOptions o;
  o.engine = engine;
  o.duration = duration;
  o.out_dir = (fs::temp_directory_path() / "stride_scenario_host" / dir).string();
  o.plots = false;
  return o;
}

/// log.csv without the wall-clock columns (ms_*), which are the only ones allowed to differ between runs.
std::vector<std::string> deterministicColumns(const fs::path& log) {
  std::ifstream in(log);
  std::vector<std::string> out;
  std::vector<bool> keep;
  for (std::string line; std::getline(in, line);) {
    std::stringstream cells(line);
    std::string cell, row;
    std::size_t i = 0;
    const bool header = keep.empty();
    for (; std::getline(cells, cell, ','); ++i) {
      if (header) keep.push_back(cell.rfind("ms_", 0) != 0);
      if (i < keep.size() && keep[i]) row += cell + ",";
    }
    out.push_back(row);
  }
  return out;
}

TEST(Host, OdeStandsWithTheTorqueHeldOverFiveMilliseconds) {
  Scenario sc = stand();
  RunOptions o = options("ode", EngineKind::Ode, 1.2);
  o.control_period = 0.005;
  const RunSummary s = runScenario(sc, o);
  EXPECT_FALSE(s.fell) << s.fall_reason << " at " << s.fall_time;
  EXPECT_EQ(s.cycles, 240);
  EXPECT_EQ(s.steps_taken, 0);
  // Both feet stay down and the measured CoP stays inside the double support.
  EXPECT_GE(s.cop_inside_support_ratio, 0.99);
  EXPECT_GT(s.final_hand_error, 0.0);
  EXPECT_LT(s.final_hand_error, 0.1);
}

TEST(Host, SummaryHasEveryFieldWithSaneValues) {
  Scenario sc = stand();
  const RunSummary s = runScenario(sc, options("summary", EngineKind::Ideal, 2.2));
  const std::string js = readFile(fs::path(s.out_dir) / "summary.json");
  EXPECT_EQ(jsonToken(js, "fell"), "false");
  EXPECT_EQ(jsonToken(js, "engine"), "\"ideal\"");
  EXPECT_EQ(jsonNumber(js, "cycles"), 440);
  EXPECT_EQ(jsonNumber(js, "steps_taken"), 0);
  const double final_error = jsonNumber(js, "final_hand_error_m");
  const double max_settled = jsonNumber(js, "max_hand_error_after_settle_m");
  EXPECT_GT(final_error, 0.0);
  EXPECT_LT(final_error, 0.1);
  EXPECT_GE(max_settled, 0.0);
  EXPECT_LT(max_settled, 0.1);
  for (const char* key : {"cycle_ms", "solve_ms", "iterations", "pushes", "cop_inside_support_ratio",
                          "real_time_factor", "cpu", "footsteps", "soles", "status", "feet_drift_m"})
    EXPECT_NE(jsonToken(js, key), "<missing>") << key;
  // Ideal engine: the feet are kinematically fixed, and the CoP of the commanded motion stays in the support.
  EXPECT_LT(jsonNumber(js, "feet_drift_m"), 1e-6);
  EXPECT_GE(jsonNumber(js, "cop_inside_support_ratio"), 0.99);
  EXPECT_NE(js.find("\"cycle_ms\": {\"mean\": "), std::string::npos);
  EXPECT_NE(js.find("\"p99\": "), std::string::npos);
  // The push of stand_toy.xml (2 N·s along x at 2.0 s) is reported as delivered.
  EXPECT_NE(js.find("\"delivered_Ns\": [2, 0, 0], \"complete\": true"), std::string::npos) << js;
  EXPECT_LE(s.solve_ms.p50, s.solve_ms.p99);
  EXPECT_LE(s.solve_ms.p99, s.solve_ms.max);
  EXPECT_LE(s.solve_ms.mean, s.cycle_ms.mean);
  // log.csv: one header plus one row per cycle.
  std::ifstream log(fs::path(s.out_dir) / "log.csv");
  long lines = 0;
  for (std::string line; std::getline(log, line);) ++lines;
  EXPECT_EQ(lines, 441);
}

TEST(Host, SameRunTwiceGivesTheSameLog) {
  for (EngineKind e : {EngineKind::Ideal, EngineKind::Ode}) {
    Scenario sc = stand();
    const double duration = e == EngineKind::Ode ? 0.3 : 0.6;
    const auto a = runScenario(sc, options(std::string("det_a_") + toString(e), e, duration));
    const auto b = runScenario(sc, options(std::string("det_b_") + toString(e), e, duration));
    const auto la = deterministicColumns(fs::path(a.out_dir) / "log.csv");
    const auto lb = deterministicColumns(fs::path(b.out_dir) / "log.csv");
    ASSERT_EQ(la.size(), lb.size());
    ASSERT_GT(la.size(), 50u);
    for (std::size_t i = 0; i < la.size(); ++i) ASSERT_EQ(la[i], lb[i]) << toString(e) << " row " << i;
  }
}

/// The walking hierarchy (preview, contact switches, warm-started active sets) on the ideal engine: 1.5 s
/// of walk_in_place.xml covers the first lift-off and touch-down.
TEST(Host, WalkingRunTwiceGivesTheSameLog) {
  const fs::path file = fs::path(STRIDE_SCENARIO_DIR) / "walk_in_place.xml";
  if (!fs::exists(fs::path(STRIDE_CONFIG_DIR) / "hrp2_walking.xml")) GTEST_SKIP() << "configs/hrp2_walking.xml absent";
  Scenario sc = loadScenario(file.string());
  const auto a = runScenario(sc, options("walk_det_a", EngineKind::Ideal, 1.5));
  const auto b = runScenario(sc, options("walk_det_b", EngineKind::Ideal, 1.5));
  EXPECT_GE(a.steps_taken, 1);
  const auto la = deterministicColumns(fs::path(a.out_dir) / "log.csv");
  const auto lb = deterministicColumns(fs::path(b.out_dir) / "log.csv");
  ASSERT_EQ(la.size(), lb.size());
  ASSERT_EQ(la.size(), 301u);  // header + 300 cycles
  for (std::size_t i = 0; i < la.size(); ++i) ASSERT_EQ(la[i], lb[i]) << "row " << i;
}

TEST(Host, DumpProblemsWritesEveryCycle) {
  Scenario sc = stand();
  RunOptions o = options("dump", EngineKind::Ideal, 0.05);
  o.dump_problems = true;
  const RunSummary s = runScenario(sc, o);
  std::ifstream in(fs::path(s.out_dir) / "problems.lexls");
  int cycles = 0;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("# stride cycle", 0) == 0) ++cycles;
  EXPECT_EQ(cycles, 10);
}

/// A scenario on the toy standing hierarchy with `extra` elements, written to a temporary file.
Scenario scenarioWith(const std::string& name, const std::string& controller_attrs, const std::string& extra) {
  const fs::path dir = fs::temp_directory_path() / "stride_scenario_host";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".xml");
  std::ofstream(file) << "<?xml version=\"1.0\"?>\n<scenario>\n  <controller hierarchy=\"" << STRIDE_CONFIG_DIR
                      << "/hrp2_stand_pd.xml\" " << controller_attrs << "/>\n  <simulation duration=\"0.02\"/>\n"
                      << extra << "</scenario>\n";
  return loadScenario(file.string());
}

TEST(Host, OdeNeedsTheTorqueOutput) {
  Scenario sc = scenarioWith("no_tau", "torque_output=\"hand.tau\"", "");
  try {
    runScenario(sc, options("no_tau", EngineKind::Ode, 0.02));
    ADD_FAILURE() << "a missing torque output was accepted";
  } catch (const ScenarioError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("torque_output=\"hand.tau\""), std::string::npos) << m;
  }
  // The ideal engine does not need it.
  EXPECT_NO_THROW(runScenario(sc, options("no_tau_ideal", EngineKind::Ideal, 0.02)));
}

TEST(Host, InitialPostureByName) {
  Scenario ok = scenarioWith("posture_ok", "", "  <initial posture=\"half_sitting\"/>\n");
  EXPECT_FALSE(runScenario(ok, options("posture_ok", EngineKind::Ideal, 0.02)).fell);
  Scenario bad = scenarioWith("posture_bad", "", "  <initial posture=\"crouch\"/>\n");
  try {
    runScenario(bad, options("posture_bad", EngineKind::Ideal, 0.02));
    ADD_FAILURE() << "an unknown posture was accepted";
  } catch (const ScenarioError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("crouch"), std::string::npos) << m;
    EXPECT_NE(m.find("half_sitting"), std::string::npos) << m;  // lists the description's postures
  }
}

TEST(Host, LogsControllerVectorsNamedInOutputs) {
  // Stand-ins for a walking preview's planned CoP and footsteps: the toy's output `dynamics.tau` (an output)
  // and its signal `dynamics.wrenches` (a signal). The first two values of the planned CoP go to
  // plan_cop_x/y; the footsteps vector goes to footsteps_plan.csv whenever it changes.
  Scenario sc = scenarioWith("vectors", "", "  <outputs planned_cop=\"dynamics.tau\" footsteps=\"dynamics.wrenches\"/>\n");
  const RunSummary s = runScenario(sc, options("vectors", EngineKind::Ode, 0.02));
  std::ifstream log(fs::path(s.out_dir) / "log.csv");
  std::string header, row;
  std::getline(log, header);
  std::getline(log, row);
  auto column = [&](const std::string& name) {
    std::stringstream h(header), r(row);
    for (std::string hc, rc; std::getline(h, hc, ',') && std::getline(r, rc, ',');)
      if (hc == name) return rc;
    return std::string("<missing>");
  };
  EXPECT_EQ(column("plan_cop_x"), column("tau_" + std::string("CHEST_JOINT0")));
  EXPECT_NE(column("plan_cop_x"), "nan");
  std::ifstream plan(fs::path(s.out_dir) / "footsteps_plan.csv");
  int rows = 0;
  for (std::string line; std::getline(plan, line);) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 12) << line;  // time + 12 values
  }
  EXPECT_GE(rows, 2);
}

TEST(Host, TimelineErrorsNameTheScenarioLine) {
  const fs::path dir = fs::temp_directory_path() / "stride_scenario_host";
  fs::create_directories(dir);
  const fs::path file = dir / "bad_timeline.xml";
  std::ofstream(file) << "<?xml version=\"1.0\"?>\n<scenario>\n  <controller hierarchy=\"" << STRIDE_CONFIG_DIR
                      << "/hrp2_stand_pd.xml\"/>\n  <simulation engine=\"ideal\" duration=\"0.1\"/>\n"
                      << "  <timeline>\n    <set time=\"0.05\" object=\"hand\" parameter=\"targt\" value=\"1 2 3\"/>\n"
                      << "  </timeline>\n</scenario>\n";
  Scenario sc = loadScenario(file.string());
  try {
    runScenario(sc, options("bad_timeline", EngineKind::Ideal, 0.1));
    ADD_FAILURE() << "an unknown parameter in the timeline was accepted";
  } catch (const ScenarioError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad_timeline.xml:6:"), std::string::npos) << m;
    EXPECT_NE(m.find("targt"), std::string::npos) << m;
  }
}

}  // namespace
