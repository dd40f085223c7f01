// HQP solver benchmarks.
//   Test01/{Cold,WarmFromGuess,WarmFromSolution}: the LexLS snapshot test_01.dat (88 variables, 5 levels).
//   Random/<percent>: random hierarchies of the paper's size scaled by percent/100 (at 100: 85 variables,
//     70 simple bounds, levels of 25 eq + 10 ineq, 3 eq, 2 eq, 90 eq: 120 equalities, 80 inequalities);
//     each benchmark iteration solves one of 32 problems, cold then warm after a small change of the
//     targets (the next control cycle). Counters: median / max time and iterations over all solves.
//   WalkingCycle/{Cold,WarmFromGuess}: the walking controller's cycle at t = 1.635 s with the hand target
//     (tests/hqp/oracle/regressions/walking_hand_t1.635.dat: 88 variables, 5 levels), the one that cycled.
//   ReferenceDenseQr: Householder QR of a dense 123×88 matrix (Eigen; 82 µs idle per the reference notes), to normalise the
//     times of a loaded machine (compare ratios, not absolute numbers, across runs).
#include <stride/hqp/lexls_io.hpp>
#include <stride/hqp/solver.hpp>

#include <benchmark/benchmark.h>

#include <Eigen/QR>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace stride::hqp;

std::string test01Path() {
  if (const char* dir = std::getenv("STRIDE_LEXLS_DATA")) return std::string(dir) + "/test_01.dat";
  return STRIDE_LEXLS_TEST01;
}

struct Statuses {
  std::vector<RowStatus> bounds;
  std::vector<std::vector<RowStatus>> levels;
  void save(const Hierarchy& h) {
    bounds = h.bounds.status;
    levels.clear();
    for (const GeneralLevel& l : h.levels) levels.push_back(l.status);
  }
  void restore(Hierarchy& h) const {  // copies into existing storage: no allocation
    std::copy(bounds.begin(), bounds.end(), h.bounds.status.begin());
    for (std::size_t k = 0; k < levels.size(); ++k)
      std::copy(levels[k].begin(), levels[k].end(), h.levels[k].status.begin());
  }
};

enum class Start { Cold, WarmFromGuess, WarmFromSolution };

void Test01(benchmark::State& state, Start start) {
  const std::string path = test01Path();
  if (!std::ifstream(path).good()) {
    state.SkipWithError(("LexLS data file not found: " + path).c_str());
    return;
  }
  LexlsExtras ex;
  Hierarchy h = readLexls(path, &ex);
  Solver solver;
  solver.reserve(h);
  Statuses initial;
  Eigen::VectorXd x0 = *ex.sol_guess;
  if (start == Start::WarmFromSolution) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
    solver.solve(h, x, false);
    x0 = x;
  }
  initial.save(h);
  Eigen::VectorXd x = x0;
  SolveInfo info;
  for (auto _ : state) {
    initial.restore(h);
    x = x0;
    info = solver.solve(h, x, start != Start::Cold);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["iterations"] = info.iterations;
  state.counters["factorizations"] = info.factorizations;
  state.counters["updates"] = info.updates;
  state.counters["block_solves"] = info.block_solves;
  state.counters["status_solved"] = info.status == SolveStatus::Solved ? 1 : 0;
}

/// Random hierarchy of the paper's size (scaled): bounded variables, a dense dynamics-like level with
/// equalities and inequalities, two small equality levels, a large objective level (partly identity rows).
Hierarchy paperSized(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  auto sz = [scale](int v) { return std::max(1, static_cast<int>(v * scale + 0.5)); };
  const int n = sz(85), nb = sz(70);
  Hierarchy h;
  h.n = n;
  h.has_bounds = true;
  h.bounds.reserve(nb);
  h.bounds.count = nb;
  for (int i = 0; i < nb; ++i) {
    h.bounds.index[i] = n - nb + i;
    h.bounds.lb[i] = -0.5 - 0.5 * std::abs(U(rng));
    h.bounds.ub[i] = 0.5 + 0.5 * std::abs(U(rng));
  }
  auto level = [&](int eq, int ineq, int cols) {
    GeneralLevel l;
    const int m = eq + ineq;
    l.reserve(m, n);
    l.rows = m;
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < cols; ++j) l.A(i, j) = U(rng);
      const double c = 2.0 * U(rng);
      if (i < eq) {
        l.lb[i] = l.ub[i] = c;
      } else {
        l.lb[i] = c - 0.2;
        l.ub[i] = c + 0.2;
      }
    }
    return l;
  };
  h.levels.push_back(level(sz(25), sz(10), sz(50)));
  h.levels.push_back(level(sz(3), 0, sz(40)));
  h.levels.push_back(level(sz(2), 0, n));
  GeneralLevel obj = level(sz(90), 0, 0);
  for (int i = 0; i < obj.rows; ++i) {
    if (i < sz(30)) {
      for (int j = 0; j < n; ++j) obj.A(i, j) = U(rng);  // dense tasks
    } else {
      obj.A(i, (i * 7) % n) = 1.0;  // regularising identity-like rows
      obj.A(i, (i * 7 + 1) % n) = -0.5;
    }
    obj.lb[i] = obj.ub[i] = 3.0 * U(rng);
  }
  h.levels.push_back(obj);
  return h;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * (v.size() - 1) + 0.5)];
}

void Random(benchmark::State& state) {
  const double scale = state.range(0) / 100.0;
  std::mt19937 rng(2014);
  constexpr int kProblems = 32;
  std::vector<Hierarchy> problems;
  for (int i = 0; i < kProblems; ++i) problems.push_back(paperSized(rng, scale));
  Solver solver;
  solver.reserve(problems[0]);
  std::vector<Eigen::VectorXd> xs(kProblems, Eigen::VectorXd::Zero(problems[0].n));
  std::vector<double> t_cold, t_warm, it_cold, it_warm;
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int next = 0, solved = 0, total = 0;
  for (auto _ : state) {
    Hierarchy& h = problems[next];
    Eigen::VectorXd& x = xs[next];
    next = (next + 1) % kProblems;
    x.setZero();
    const SolveInfo cold = solver.solve(h, x, false);
    // Next cycle: the objective targets move a little; warm start from the previous solution.
    GeneralLevel& obj = h.levels.back();
    for (int i = 0; i < obj.rows; ++i) obj.lb[i] = obj.ub[i] = obj.lb[i] + 0.02 * U(rng);
    const SolveInfo warm = solver.solve(h, x, true);
    t_cold.push_back(cold.time_s * 1e6);
    t_warm.push_back(warm.time_s * 1e6);
    it_cold.push_back(cold.iterations);
    it_warm.push_back(warm.iterations);
    solved += (cold.status == SolveStatus::Solved) + (warm.status == SolveStatus::Solved);
    total += 2;
  }
  state.counters["cold_median_us"] = percentile(t_cold, 0.5);
  state.counters["cold_max_us"] = percentile(t_cold, 1.0);
  state.counters["warm_median_us"] = percentile(t_warm, 0.5);
  state.counters["warm_max_us"] = percentile(t_warm, 1.0);
  state.counters["cold_iter_median"] = percentile(it_cold, 0.5);
  state.counters["cold_iter_max"] = percentile(it_cold, 1.0);
  state.counters["warm_iter_median"] = percentile(it_warm, 0.5);
  state.counters["warm_iter_max"] = percentile(it_warm, 1.0);
  state.counters["solved_fraction"] = total ? static_cast<double>(solved) / total : 0.0;
  state.counters["n"] = problems[0].n;
}

void WalkingCycle(benchmark::State& state, bool warm) {
  LexlsExtras ex;
  Hierarchy h = readLexls(STRIDE_HQP_WALKING_CYCLE, &ex);
  Solver solver;
  solver.reserve(h);
  Statuses initial;
  initial.save(h);
  const Eigen::VectorXd x0 = *ex.sol_guess;
  Eigen::VectorXd x(h.n);
  SolveInfo info;
  for (auto _ : state) {
    initial.restore(h);
    x = warm ? x0 : Eigen::VectorXd::Zero(h.n);
    info = solver.solve(h, x, warm);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["iterations"] = info.iterations;
  state.counters["factorizations"] = info.factorizations;
  state.counters["updates"] = info.updates;
  state.counters["block_solves"] = info.block_solves;
  state.counters["solved"] = info.status == SolveStatus::Solved;
}

void ReferenceDenseQr(benchmark::State& state) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::MatrixXd A(123, 88);
  for (int j = 0; j < A.cols(); ++j)
    for (int i = 0; i < A.rows(); ++i) A(i, j) = U(rng);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(A.rows(), A.cols());
  for (auto _ : state) {
    qr.compute(A);
    benchmark::DoNotOptimize(qr.matrixQR().data());
  }
}

}  // namespace

BENCHMARK_CAPTURE(WalkingCycle, Cold, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(WalkingCycle, WarmFromGuess, true)->Unit(benchmark::kMicrosecond);
BENCHMARK(ReferenceDenseQr)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Test01, Cold, Start::Cold)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Test01, WarmFromGuess, Start::WarmFromGuess)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Test01, WarmFromSolution, Start::WarmFromSolution)->Unit(benchmark::kMicrosecond);
BENCHMARK(Random)->Arg(50)->Arg(100)->Arg(150)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
