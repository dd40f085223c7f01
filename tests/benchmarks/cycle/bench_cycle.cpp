// stride-bench-cycle: replays a recorded run through the whole controller and prints the distribution of
// the control cycle per phase (docs/performance.md, "The control cycle replayed").
//
//   stride-bench-cycle [SCENARIO.xml LOG.csv] [--hierarchy FILE] [--repeat K] [--top N]
//
// LOG.csv is a stride-sim log (its `time`, `q_*` and `v_*` columns are read, the others ignored). Each
// recorded state is handed to Controller::update at its recorded time, with the scenario's parameter
// timeline applied as stride-sim does: the controller's inputs are those of the run, without the engine.
// The replay is run K times with a fresh controller; a cycle's time is its fastest of the K (what the code
// costs, not what the scheduler added), and the K replays must take the same active-set changes in every
// cycle (the controller is deterministic), otherwise the exit status is 1.
// Without arguments: the recording shipped with this program (Test 2 up to 0.3 s after its first push).
#include <stride/core/controller.hpp>
#include <stride/sim/scenario.hpp>
#include <stride/sim/timeline.hpp>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using stride::core::Controller;
using stride::core::CycleResult;
using stride::core::RobotState;

/// The states of a recorded run: time and (q, v) per control cycle.
struct Recording {
  std::vector<double> time;
  std::vector<Eigen::VectorXd> q, v;
};

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what); }

/// Reads the `time`, `q_*` and `v_*` columns of a stride-sim log (nq and nv of them, in file order).
Recording readRecording(const std::string& path, int nq, int nv) {
  std::ifstream in(path);
  if (!in) fail(path + ": cannot open the file for reading");
  std::string line;
  if (!std::getline(in, line)) fail(path + ":1: expected a header line (time,q_...,v_...), found an empty file");
  std::vector<int> q_col, v_col;
  int time_col = -1, col = 0;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ','); ++col) {
    if (name == "time") time_col = col;
    else if (name.rfind("q_", 0) == 0 && static_cast<int>(q_col.size()) < nq) q_col.push_back(col);
    else if (name.rfind("v_", 0) == 0 && static_cast<int>(v_col.size()) < nv) v_col.push_back(col);
  }
  if (time_col < 0 || static_cast<int>(q_col.size()) != nq || static_cast<int>(v_col.size()) != nv)
    fail(path + ":1: expected a column 'time', " + std::to_string(nq) + " columns q_* and " + std::to_string(nv) +
         " columns v_* (the robot's nq and nv), found " + std::to_string(q_col.size()) + " and " +
         std::to_string(v_col.size()) + (time_col < 0 ? " and no 'time'" : ""));
  Recording r;
  std::vector<double> row;
  for (int ln = 2; std::getline(in, line); ++ln) {
    if (line.empty()) continue;
    row.clear();
    std::stringstream fields(line);
    // Only the columns up to the last one read are parsed: a log's later columns hold text (statuses).
    const int need = std::max({time_col, q_col.back(), v_col.back()}) + 1;
    for (std::string f; static_cast<int>(row.size()) < need && std::getline(fields, f, ',');) {
      try {
        row.push_back(std::stod(f));
      } catch (const std::exception&) {
        fail(path + ":" + std::to_string(ln) + ": column " + std::to_string(row.size() + 1) + ": expected a number, found '" + f + "'");
      }
    }
    if (static_cast<int>(row.size()) < need)
      fail(path + ":" + std::to_string(ln) + ": expected at least " + std::to_string(need) + " columns, found " +
           std::to_string(row.size()));
    r.time.push_back(row[static_cast<std::size_t>(time_col)]);
    Eigen::VectorXd q(nq), v(nv);
    for (int i = 0; i < nq; ++i) q[i] = row[static_cast<std::size_t>(q_col[static_cast<std::size_t>(i)])];
    for (int i = 0; i < nv; ++i) v[i] = row[static_cast<std::size_t>(v_col[static_cast<std::size_t>(i)])];
    r.q.push_back(q);
    r.v.push_back(v);
  }
  if (r.time.empty()) fail(path + ": expected at least one recorded cycle after the header, found none");
  return r;
}

/// One replayed cycle: the phase times [ms] (model, assembly, solve, post, total) and the solver's report.
struct Cycle {
  double ms[5] = {0, 0, 0, 0, 0};
  int iterations = 0;
  const char* status = "";
};
constexpr const char* kPhases[5] = {"model", "assembly", "solve", "post", "total"};

std::vector<Cycle> replay(const stride::sim::Scenario& sc, const std::string& hierarchy, const Recording& rec) {
  Controller controller(hierarchy);
  std::vector<Cycle> out(rec.time.size());
  RobotState state = controller.initialState();
  std::size_t next_set = 0;
  for (std::size_t k = 0; k < rec.time.size(); ++k) {
    const double t = rec.time[k];
    while (next_set < sc.timeline.size() && sc.timeline[next_set].time <= t + 1e-9)
      stride::sim::applyTimelineEntry(controller, sc, sc.timeline[next_set++]);
    state.q = rec.q[k];
    state.v = rec.v[k];
    const CycleResult& r = controller.update(state, t);
    const auto& tm = r.timing;
    const double ms[5] = {tm.model, tm.assembly, tm.solve, tm.post, tm.total};
    for (int p = 0; p < 5; ++p) out[k].ms[p] = ms[p] * 1e3;
    out[k].iterations = r.iterations;
    out[k].status = stride::hqp::toString(r.solver_status);
  }
  return out;
}

double percentile(std::vector<double> x, double p) {
  std::sort(x.begin(), x.end());
  return x[std::min(x.size() - 1, static_cast<std::size_t>(p * static_cast<double>(x.size() - 1) + 0.5))];
}

/// One row per cycle: its recorded time, each phase's fastest replay, the active-set changes and the status.
void writeCycles(const std::string& path, const Recording& rec, const std::vector<Cycle>& cycles) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot be written");
  std::fprintf(f, "cycle,time,model_ms,assembly_ms,solve_ms,post_ms,total_ms,changes,status\n");
  for (std::size_t k = 0; k < cycles.size(); ++k) {
    const Cycle& c = cycles[k];
    std::fprintf(f, "%zu,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d,%s\n", k, rec.time[k], c.ms[0], c.ms[1], c.ms[2], c.ms[3],
                 c.ms[4], c.iterations, c.status);
  }
  if (std::fclose(f) != 0) throw std::runtime_error(path + ": write failed");
}

int usage() {
  std::fprintf(stderr,
               "usage: stride-bench-cycle [SCENARIO.xml LOG.csv] [--hierarchy FILE] [--repeat K] [--top N] [--csv OUT.csv]\n"
               "  Replays the recorded states of LOG.csv (a stride-sim log) through the controller of SCENARIO.xml\n"
               "  K times (default 5) and prints the cycle per phase: median, p99, max of each cycle's fastest\n"
               "  replay, the active-set changes, and the N slowest cycles (default 5). Without files: the\n"
               "  recording shipped with it. --csv writes every cycle (time, phases in ms, changes, status).\n"
               "  Exit status: 0, 1 error or the replays differ, 2 usage.\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  std::string hierarchy, csv;
  int repeat = 5, top = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--hierarchy") hierarchy = value();
      else if (a == "--repeat") repeat = std::stoi(value());
      else if (a == "--top") top = std::stoi(value());
      else if (a == "--csv") csv = value();
      else if (a.rfind("--benchmark_", 0) == 0) continue;  // `./stride bench ARGS` hands every program the same
      else if (a == "-h" || a == "--help") return usage();
      else if (!a.empty() && a[0] == '-') throw std::invalid_argument("unknown option " + a);
      else files.push_back(a);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "stride-bench-cycle: %s\n", e.what());
      return usage();
    }
  }
  if (files.empty()) files = {STRIDE_BENCH_CYCLE_SCENARIO, STRIDE_BENCH_CYCLE_RECORDING};
  if (files.size() != 2 || repeat < 1 || top < 0) return usage();
  spdlog::set_level(spdlog::level::warn);
  try {
    const stride::sim::Scenario sc = stride::sim::loadScenario(files[0]);
    if (hierarchy.empty()) hierarchy = sc.hierarchy;
    const RobotState s0 = Controller(hierarchy).initialState();
    const Recording rec = readRecording(files[1], static_cast<int>(s0.q.size()), static_cast<int>(s0.v.size()));
    std::vector<Cycle> best;
    for (int r = 0; r < repeat; ++r) {
      const std::vector<Cycle> run = replay(sc, hierarchy, rec);
      if (best.empty()) {
        best = run;
        continue;
      }
      for (std::size_t k = 0; k < run.size(); ++k) {
        if (run[k].iterations != best[k].iterations) {
          std::fprintf(stderr, "stride-bench-cycle: replay %d differs at cycle %zu (t = %.3f s): %d active-set changes, %d before\n",
                       r + 1, k, rec.time[k], run[k].iterations, best[k].iterations);
          return 1;
        }
        for (int p = 0; p < 5; ++p) best[k].ms[p] = std::min(best[k].ms[p], run[k].ms[p]);
      }
    }
    if (!csv.empty()) writeCycles(csv, rec, best);
    std::printf("%s: %zu cycles of %s, hierarchy %s, fastest of %d replays per cycle\n", files[1].c_str(), best.size(),
                files[0].c_str(), hierarchy.c_str(), repeat);
    std::printf("%-9s %10s %10s %10s %10s   [ms]\n", "phase", "mean", "median", "p99", "max");
    for (int p = 0; p < 5; ++p) {
      std::vector<double> x(best.size());
      for (std::size_t k = 0; k < best.size(); ++k) x[k] = best[k].ms[p];
      const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
      std::printf("%-9s %10.4f %10.4f %10.4f %10.4f\n", kPhases[p], mean, percentile(x, 0.5), percentile(x, 0.99),
                  *std::max_element(x.begin(), x.end()));
    }
    std::vector<double> it(best.size());
    for (std::size_t k = 0; k < best.size(); ++k) it[k] = best[k].iterations;
    std::printf("%-9s %10.2f %10.0f %10.0f %10.0f   [active-set changes]\n", "changes",
                std::accumulate(it.begin(), it.end(), 0.0) / static_cast<double>(it.size()), percentile(it, 0.5),
                percentile(it, 0.99), *std::max_element(it.begin(), it.end()));
    std::vector<std::size_t> order(best.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return best[a].ms[4] > best[b].ms[4]; });
    std::printf("slowest cycles:\n");
    for (int i = 0; i < std::min<int>(top, static_cast<int>(order.size())); ++i) {
      const Cycle& c = best[order[static_cast<std::size_t>(i)]];
      std::printf("  cycle %5zu  t = %7.3f s  total %8.4f ms  solve %8.4f ms  %4d changes  %s\n", order[static_cast<std::size_t>(i)],
                  rec.time[order[static_cast<std::size_t>(i)]], c.ms[4], c.ms[2], c.iterations, c.status);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stride-bench-cycle: %s\n", e.what());
    return 1;
  }
  return 0;
}
