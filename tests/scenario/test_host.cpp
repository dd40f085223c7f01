// The host loop end to end on the stand scenario (toy standing hierarchy): the ODE engine with the torque
// held over 5 ms does not fall, summary.json has its fields with sane values, and runs are deterministic.
#include <stride/log/reader.hpp>
#include <stride/sim/host.hpp>
#include <stride/testing/scratch_file.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <cstdlib>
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
  o.out_dir = stride::testing::scratchPath(dir).string();
  o.plots = false;
  return o;
}

/// The log's columns but the wall-clock ones (ms_*), which are the only ones allowed to differ between runs,
/// bit for bit (a NaN equals a NaN of the same bits), with their names.
std::vector<std::pair<std::string, std::vector<std::uint64_t>>> deterministicColumns(const fs::path& path) {
  const stride::log::LogFile log = stride::log::readLog(path);
  std::vector<std::pair<std::string, std::vector<std::uint64_t>>> out;
  for (const auto& c : log.schema.columns) {
    if (c.wall_clock) continue;
    std::vector<std::uint64_t> bits;
    for (double x : log.column(c.name)) bits.push_back(std::bit_cast<std::uint64_t>(x));
    out.emplace_back(c.name, std::move(bits));
  }
  return out;
}

/// Expects the two runs' logs to hold the same columns and rows, bit for bit, but the wall-clock ones.
void expectSameLog(const fs::path& a, const fs::path& b, std::size_t rows, const std::string& what) {
  const auto la = deterministicColumns(a), lb = deterministicColumns(b);
  ASSERT_EQ(la.size(), lb.size()) << what;
  ASSERT_GT(la.size(), 50u) << what;
  for (std::size_t c = 0; c < la.size(); ++c) {
    ASSERT_EQ(la[c].first, lb[c].first) << what;
    ASSERT_EQ(la[c].second.size(), rows) << what << ": " << la[c].first;
    ASSERT_EQ(la[c].second, lb[c].second) << what << ": column " << la[c].first;
  }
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
                          "real_time_factor", "cpu", "footsteps", "soles", "status", "feet_drift_m",
                          "base_drift_m", "targets", "violated_cycles"})
    EXPECT_NE(jsonToken(js, key), "<missing>") << key;
  // Ideal engine: the feet are kinematically fixed, and the CoP of the commanded motion stays in the support.
  EXPECT_LT(jsonNumber(js, "feet_drift_m"), 1e-6);
  EXPECT_LT(jsonNumber(js, "base_drift_m"), 0.01);  // standing: the base sways after the push, it does not walk
  EXPECT_GE(jsonNumber(js, "cop_inside_support_ratio"), 0.99);
  EXPECT_NE(js.find("\"cycle_ms\": {\"mean\": "), std::string::npos);
  EXPECT_NE(js.find("\"p99\": "), std::string::npos);
  // The push of stand_toy.xml (2 N·s along x at 2.0 s) is reported as delivered.
  EXPECT_NE(js.find("\"delivered_Ns\": [2, 0, 0], \"complete\": true"), std::string::npos) << js;
  EXPECT_LE(s.solve_ms.p50, s.solve_ms.p99);
  EXPECT_LE(s.solve_ms.p99, s.solve_ms.max);
  EXPECT_LE(s.solve_ms.mean, s.cycle_ms.mean);
  // The four phases tile the cycle (CycleTiming: consecutive clock readings), so their means add up to its.
  EXPECT_NEAR(s.model_ms.mean + s.assembly_ms.mean + s.solve_ms.mean + s.post_ms.mean, s.cycle_ms.mean,
              1e-9 * s.cycle_ms.mean + 1e-12);
  for (const Stats* p : {&s.model_ms, &s.assembly_ms, &s.post_ms}) EXPECT_LE(p->max, s.cycle_ms.max);
  EXPECT_NE(js.find("\"phases_ms\": {\"model\": {\"mean\": "), std::string::npos) << js;
  // The slowest cycle is named: the one whose total is the maximum.
  ASSERT_GE(s.slowest_cycle, 0);
  ASSERT_LT(s.slowest_cycle, 440);
  EXPECT_NEAR(s.slowest_cycle_time, 0.005 * static_cast<double>(s.slowest_cycle), 1e-9);
  EXPECT_NE(js.find("\"slowest_cycle\": {\"index\": " + std::to_string(s.slowest_cycle) + ","), std::string::npos) << js;
  // log.stlog: one row per cycle, every chunk complete.
  const stride::log::LogFile log = stride::log::readLog(fs::path(s.out_dir) / "log.stlog");
  EXPECT_EQ(log.rows.rows, 440u);
  EXPECT_EQ(log.trailing_bytes, 0u);
  EXPECT_EQ(log.schema.meta("scenario"), sc.name);
  EXPECT_EQ(log.schema.meta("engine"), "ideal");
}

TEST(Host, SameRunTwiceGivesTheSameLog) {
  for (EngineKind e : {EngineKind::Ideal, EngineKind::Ode}) {
    Scenario sc = stand();
    const double duration = e == EngineKind::Ode ? 0.3 : 0.6;
    const auto a = runScenario(sc, options(std::string("det_a_") + toString(e), e, duration));
    const auto b = runScenario(sc, options(std::string("det_b_") + toString(e), e, duration));
    expectSameLog(fs::path(a.out_dir) / "log.stlog", fs::path(b.out_dir) / "log.stlog",
                  static_cast<std::size_t>(std::lround(duration / 0.005)), toString(e));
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
  expectSameLog(fs::path(a.out_dir) / "log.stlog", fs::path(b.out_dir) / "log.stlog", 300, "walk_in_place");
  // The cycle of the most active-set changes is the first logged row that reaches the column's maximum.
  const stride::log::LogFile log = stride::log::readLog(fs::path(a.out_dir) / "log.stlog");
  const std::vector<double> iterations = log.column("iterations");
  const auto most = std::max_element(iterations.begin(), iterations.end());  // the first of the maxima
  ASSERT_GT(*most, 1.0);  // the lift-off and the touch-down change the active set
  const auto row = static_cast<long>(most - iterations.begin());
  EXPECT_EQ(a.iterations_max, static_cast<int>(*most));
  EXPECT_EQ(a.iterations_max_cycle, row);
  EXPECT_EQ(a.iterations_max_time, log.column("time")[static_cast<std::size_t>(row)]);
  const std::string js = readFile(fs::path(a.out_dir) / "summary.json");
  EXPECT_NE(js.find("\"max_index\": " + std::to_string(row) + ", \"max_time_s\": "), std::string::npos) << js;
}

/// A table: column names and rows of numbers (non-numeric cells read as NaN).
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  }
};
/// A CSV file without a header (footsteps_plan.csv).
Csv readCsv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) {
    std::stringstream cells(line);
    std::vector<std::string> words;
    for (std::string cell; std::getline(cells, cell, ',');) words.push_back(cell);
    std::vector<double> row;
    for (const auto& w : words) {
      char* end = nullptr;
      const double x = std::strtod(w.c_str(), &end);
      row.push_back(end != w.c_str() ? x : std::nan(""));
    }
    c.rows.push_back(row);
  }
  return c;
}

/// The numbers of the first JSON array after `key` at or after `from` in `json`.
std::vector<double> jsonArrayAfter(const std::string& json, const std::string& key, std::size_t from) {
  const auto at = json.find("\"" + key + "\": [", from);
  std::vector<double> out;
  if (at == std::string::npos) return out;
  std::stringstream in(json.substr(json.find('[', at) + 1, json.find(']', at) - json.find('[', at) - 1));
  for (std::string w; std::getline(in, w, ',');) out.push_back(std::stod(w));
  return out;
}

/// The run's log.stlog in the same shape: the columns' names and the rows.
Csv readRunLog(const fs::path& p) {
  const stride::log::LogFile log = stride::log::readLog(p);
  Csv c;
  for (const auto& column : log.schema.columns) c.header.push_back(column.name);
  c.rows.assign(log.rows.rows, std::vector<double>(c.header.size()));
  for (std::size_t r = 0; r < log.rows.rows; ++r)
    for (std::size_t k = 0; k < c.header.size(); ++k) c.rows[r][k] = log.rows.value(r, k);
  return c;
}

/// Recomputes the first push's landing shift and both drifts from log.stlog and footsteps_plan.csv, the
/// definitions of docs/sim.md written out again here, and compares them with summary.json.
void expectMeasuresMatchTheLogs(const RunSummary& s, const Scenario& sc, const std::string& expected_foot) {
  const Csv log = readRunLog(fs::path(s.out_dir) / "log.stlog");
  const Csv plan = readCsv(fs::path(s.out_dir) / "footsteps_plan.csv");
  const std::string summary = readFile(fs::path(s.out_dir) / "summary.json");
  const double t_push = sc.pushes.at(0).time, T = 0.005;
  // The plan of the last cycle before the push: the last plan row (written on change) with time < t_push.
  std::vector<double> before;
  for (const auto& r : plan.rows)
    if (r[0] < t_push - 1e-9) before.assign(r.begin() + 1, r.end());
  ASSERT_FALSE(before.empty());
  // The first touch-down seen later than one period after the push.
  const int time = log.column("time");
  int landing_row = -1;
  std::string foot;
  for (std::size_t i = 1; i < log.rows.size() && landing_row < 0; ++i)
    for (const std::string f : {"r_sole", "l_sole"}) {
      const int c = log.column(f + "_contact");
      if (log.rows[i][time] > t_push + T + 1e-9 && log.rows[i - 1][c] == 0 && log.rows[i][c] == 1) {
        landing_row = static_cast<int>(i);
        foot = f;
      }
    }
  ASSERT_GE(landing_row, 0) << "no landing after the push";
  EXPECT_EQ(foot, expected_foot);
  const double plan_foot = foot == "l_sole" ? 0 : 1;  // plan_feet = "l_sole r_sole"
  double px = std::nan(""), py = std::nan("");
  for (std::size_t j = 0; j + 2 < before.size(); j += 3)
    if (before[j + 2] == plan_foot) {
      px = before[j];
      py = before[j + 1];
      break;
    }
  const auto& L = log.rows[static_cast<std::size_t>(landing_row)];
  const double shift = std::hypot(L[log.column(foot + "_x")] - px, L[log.column(foot + "_y")] - py);
  const auto pushes = summary.find("\"pushes\"");
  EXPECT_NEAR(jsonArrayAfter(summary, "landed", pushes).at(0), L[log.column(foot + "_x")], 1e-8);
  EXPECT_NEAR(jsonArrayAfter(summary, "planned_before_push", pushes).at(1), py, 1e-8);
  EXPECT_NEAR(std::stod(jsonToken(summary.substr(pushes), "landing_shift_m")), shift, 1e-7);
  // Feet drift: the mid-point of where each foot last stood, against the start.
  double end_x = 0, end_y = 0, start_x = 0, start_y = 0;
  for (const std::string f : {"r_sole", "l_sole"}) {
    const int c = log.column(f + "_contact");
    std::size_t last = 0;
    for (std::size_t i = 0; i < log.rows.size(); ++i)
      if (i == 0 || log.rows[i][c] == 1) last = i;
    end_x += 0.5 * log.rows[last][log.column(f + "_x")];
    end_y += 0.5 * log.rows[last][log.column(f + "_y")];
    start_x += 0.5 * log.rows[0][log.column(f + "_x")];
    start_y += 0.5 * log.rows[0][log.column(f + "_y")];
  }
  EXPECT_NEAR(jsonNumber(summary, "feet_drift_m"), std::hypot(end_x - start_x, end_y - start_y), 1e-7);
  // Base drift: the base at the start against its mean over the last 1.6 s (320 cycles).
  double bx = 0, by = 0;
  const std::size_t n = log.rows.size(), w = 320;
  for (std::size_t i = n - w; i < n; ++i) {
    bx += log.rows[i][log.column("q_base_x")] / static_cast<double>(w);
    by += log.rows[i][log.column("q_base_y")] / static_cast<double>(w);
  }
  EXPECT_NEAR(jsonNumber(summary, "base_drift_m"),
              std::hypot(bx - log.rows[0][log.column("q_base_x")], by - log.rows[0][log.column("q_base_y")]), 1e-7);
}

/// reach_push's first push (+15 N s along y at 2.5 s) on the ideal engine, 3 s: it comes while the left
/// foot swings (schedule started at 0.2 s), so the left landing answers it. With the schedule started at 0
/// the push comes at a left touch-down: the left foot lands in the push's own period, and the landing that
/// answers the push is the right one, compared with the right step of the plan before the push (the plan's
/// second step then).
TEST(Host, LandingShiftAndDriftsFollowTheirDefinitions) {
  const fs::path file = fs::path(STRIDE_SCENARIO_DIR) / "reach_push.xml";
  if (!fs::exists(fs::path(STRIDE_CONFIG_DIR) / "hrp2_walking.xml")) GTEST_SKIP() << "configs/hrp2_walking.xml absent";
  Scenario sc = loadScenario(file.string());
  {
    const auto s = runScenario(sc, options("landing_swing", EngineKind::Ideal, 3.0));
    ASSERT_FALSE(s.fell);
    expectMeasuresMatchTheLogs(s, sc, "l_sole");
  }
  sc.timeline.erase(std::remove_if(sc.timeline.begin(), sc.timeline.end(),
                                   [](const TimelineEntry& e) { return e.object == "schedule"; }),
                    sc.timeline.end());
  const auto s = runScenario(sc, options("landing_double_support", EngineKind::Ideal, 3.5));
  ASSERT_FALSE(s.fell);
  expectMeasuresMatchTheLogs(s, sc, "r_sole");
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
  const fs::path file = stride::testing::scratchPath(name + ".xml");
  std::ofstream(file) << "<?xml version=\"1.0\"?>\n<scenario>\n  <controller hierarchy=\"" << STRIDE_FIXTURE_DIR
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
  const stride::log::LogFile log = stride::log::readLog(fs::path(s.out_dir) / "log.stlog");
  ASSERT_GE(log.rows.rows, 1u);
  const double plan_cop_x = log.column("plan_cop_x").at(0);
  EXPECT_EQ(plan_cop_x, log.column("tau_CHEST_JOINT0").at(0));
  EXPECT_FALSE(std::isnan(plan_cop_x));
  std::ifstream plan(fs::path(s.out_dir) / "footsteps_plan.csv");
  int rows = 0;
  for (std::string line; std::getline(plan, line);) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 12) << line;  // time + 12 values
  }
  EXPECT_GE(rows, 2);
}

TEST(Host, TimelineErrorsNameTheScenarioLine) {
  const fs::path file = stride::testing::scratchPath("bad_timeline.xml");
  std::ofstream(file) << "<?xml version=\"1.0\"?>\n<scenario>\n  <controller hierarchy=\"" << STRIDE_FIXTURE_DIR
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
