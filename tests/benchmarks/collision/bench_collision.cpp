// Cost of the collision-avoidance family:
//  - one distance query per pair of kinds (random separated shapes of robot-link size);
//  - one Controller::update of configs/hrp2_walking.xml at the half-sitting state (double support), with
//    the self-collision term (20 rows: right arm against trunk and right leg) on or off, and with the
//    obstacle term on and a pole next to the right arm (56 rows, 14 of them near the pole).
// Counters: µs per cycle of the assembly (where the terms fill their rows) and of the solve.
#include <stride/core/controller.hpp>
#include <stride/geometry/distance.hpp>

#include <benchmark/benchmark.h>

#include <random>

namespace {

using namespace stride::geometry;

Shape shape(ShapeKind kind, const Eigen::Vector3d& at) {
  Shape s;
  s.kind = kind;
  s.sphere = {at, 0.05};
  s.capsule = {at, at + Eigen::Vector3d(0.02, 0.03, -0.2), 0.04};
  s.box.pose.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  s.box.pose.translation() = at;
  s.box.half = Eigen::Vector3d(0.15, 0.17, 0.13);
  return s;
}

void distanceBench(benchmark::State& state, ShapeKind a, ShapeKind b) {
  const Shape sa = shape(a, Eigen::Vector3d(0, 0, 0)), sb = shape(b, Eigen::Vector3d(0.45, 0.1, 0.05));
  for (auto _ : state) {
    Distance d = distance(sa, sb);
    benchmark::DoNotOptimize(d);
  }
}

void walkingCycle(benchmark::State& state, bool self_collision, bool pole) {
  stride::core::Controller c(std::string(STRIDE_BENCH_CONFIGS_DIR) + "/hrp2_walking.xml");
  c.setActive("self_collision", self_collision);
  if (pole) {
    c.setActive("obstacle_avoidance", true);
    c.setParameterText("collision", "obstacles", "capsule 0.05 -0.42 0  0.05 -0.42 1.6  0.05");
  }
  stride::core::RobotState s = c.initialState();
  double t = 0.0, assembly = 0.0, solve = 0.0;
  long n = 0;
  c.update(s, t);
  for (auto _ : state) {
    t += 0.005;
    if (t > 0.19) t = 0.0;  // stay in the initial double support (the state does not walk)
    const auto& r = c.update(s, t);
    if (r.status == stride::core::CycleStatus::Fallback) state.SkipWithError(r.message);
    assembly += r.timing.assembly;
    solve += r.timing.solve;
    ++n;
  }
  state.counters["assembly_us"] = 1e6 * assembly / static_cast<double>(n);
  state.counters["solve_us"] = 1e6 * solve / static_cast<double>(n);
}

}  // namespace

BENCHMARK_CAPTURE(distanceBench, sphere_sphere, ShapeKind::Sphere, ShapeKind::Sphere);
BENCHMARK_CAPTURE(distanceBench, capsule_capsule, ShapeKind::Capsule, ShapeKind::Capsule);
BENCHMARK_CAPTURE(distanceBench, sphere_box, ShapeKind::Sphere, ShapeKind::Box);
BENCHMARK_CAPTURE(distanceBench, capsule_box, ShapeKind::Capsule, ShapeKind::Box);
BENCHMARK_CAPTURE(distanceBench, box_box, ShapeKind::Box, ShapeKind::Box);
BENCHMARK_CAPTURE(walkingCycle, no_collision_terms, false, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(walkingCycle, self_collision, true, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(walkingCycle, self_collision_and_pole, true, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
