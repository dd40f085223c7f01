// Per-cycle cost of the walking preview at N = 16: step schedule, all preview maps, swing-foot rows,
// and (when the solver is built) the preview-only hierarchy solve, cold and warm.
#include "stride/walking/preview.hpp"
#include "stride/walking/step_schedule.hpp"
#include "stride/walking/swing_foot.hpp"

#include <benchmark/benchmark.h>

#ifdef STRIDE_BENCH_WITH_SOLVER
#include "preview_hierarchy.hpp"
#include "stride/hqp/solver.hpp"
#endif

namespace sw = stride::walking;

namespace {

struct Cycle {
  sw::StepSchedule schedule;
  sw::PreviewHorizon horizon;
  sw::PointMassPreview preview{16};
  sw::PreviewInput input;
  sw::SwingFootRows rows;
  Cycle() {
    schedule.reserve(horizon);
    sw::reserveSwingFootRows(rows, 2 + 32 + 8);
    input.com_velocity = Eigen::Vector2d(0.1, 0.05);
  }
};

void BM_ScheduleHorizon(benchmark::State& st) {
  Cycle c;
  double t = 0.3;
  for (auto _ : st) {
    c.schedule.horizon(t, c.horizon);
    benchmark::DoNotOptimize(c.horizon.steps);
    t += 0.005;
  }
}
BENCHMARK(BM_ScheduleHorizon);

void BM_PreviewUpdate(benchmark::State& st) {
  Cycle c;
  c.schedule.horizon(0.5, c.horizon);
  for (auto _ : st) {
    c.preview.update(c.horizon, c.input);
    benchmark::DoNotOptimize(c.preview.capturability().A.data());
  }
}
BENCHMARK(BM_PreviewUpdate);

void BM_SwingFootRows(benchmark::State& st) {
  Cycle c;
  c.schedule.horizon(0.5, c.horizon);
  c.preview.update(c.horizon, c.input);
  const Eigen::Vector3d s0(0.1, 0.1, 0.03), v0(0.2, 0.0, 0.1);
  for (auto _ : st) {
    sw::swingFootRows(c.horizon.now, c.preview, s0, v0, 0.0, sw::SwingFootParameters{}, false,
                      Eigen::Vector2d::Zero(), c.rows);
    benchmark::DoNotOptimize(c.rows.acceleration.b.data());
  }
}
BENCHMARK(BM_SwingFootRows);

#ifdef STRIDE_BENCH_WITH_SOLVER
void solveBench(benchmark::State& st, bool warm) {
  Cycle c;
  c.schedule.horizon(0.5, c.horizon);
  c.preview.update(c.horizon, c.input);
  stride::hqp::Hierarchy h;
  sw::testing::reservePreviewHierarchy(16, 4, h);
  sw::testing::PreviewObjectives obj;
  obj.com_velocity_reference = Eigen::Vector2d(0.3, 0.0);
  sw::testing::buildPreviewHierarchy(c.preview, obj, h);
  stride::hqp::Solver solver;
  solver.reserve(h);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(h.n);
  solver.solve(h, x, false);
  const Eigen::VectorXd x0 = x;
  for (auto _ : st) {
    if (!warm) x = x0;
    const auto info = solver.solve(h, x, warm);
    benchmark::DoNotOptimize(info.iterations);
  }
}
void BM_PreviewSolveCold(benchmark::State& st) { solveBench(st, false); }
void BM_PreviewSolveWarm(benchmark::State& st) { solveBench(st, true); }
BENCHMARK(BM_PreviewSolveCold);
BENCHMARK(BM_PreviewSolveWarm);
#endif

}  // namespace

BENCHMARK_MAIN();
