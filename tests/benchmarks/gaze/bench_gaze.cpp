// Cost of the gaze rows per control cycle on HRP-2 (nv = 36): gazeKinematics (error, rate, 2×nv Jacobian,
// bias) + gazeTaskRows, and the point-at-infinity variant, given the frame's Jacobian and bias (computed once
// per cycle by the robot component for every frame, not counted here).
#include "stride/gaze/gaze_row.hpp"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "stride/model/configuration.hpp"
#include "stride/model/cycle_terms.hpp"
#include "stride/model/urdf.hpp"

namespace {

struct Fixture {
  stride::Model model = stride::loadUrdf(STRIDE_HRP2_URDF);
  stride::Data data{model};
  stride::FrameIndex camera = model.frameId("gaze");
  Eigen::VectorXd v;
  Fixture() {
    std::mt19937 rng(1);
    const Eigen::VectorXd q = stride::randomConfiguration(model, rng);
    v = Eigen::VectorXd::Constant(model.nv, 0.3);
    const std::vector<stride::FrameIndex> frames{camera};
    stride::computeCycleTerms(model, data, q, v, frames);
  }
};

void GazeRow(benchmark::State& state) {
  static Fixture f;
  stride::gaze::GazeKinematics k(f.model.nv);
  stride::gaze::GazeTarget t;
  t.position = Eigen::Vector3d(1.5, 0.8, 1.2);
  t.velocity = Eigen::Vector3d(0.1, 0.0, 0.0);
  Eigen::MatrixXd A(2, f.model.nv);
  Eigen::VectorXd b(2);
  for (auto _ : state) {
    stride::gaze::gazeKinematics(f.model, f.data, f.camera, Eigen::Vector3d::UnitX(), t, f.v, k);
    stride::gaze::gazeTaskRows(k, {25.0, 10.0, 1.5}, A, b);
    benchmark::DoNotOptimize(A.data());
    benchmark::DoNotOptimize(b.data());
  }
}
BENCHMARK(GazeRow);

void AxisDirectionRow(benchmark::State& state) {
  static Fixture f;
  stride::gaze::GazeKinematics k(f.model.nv);
  Eigen::MatrixXd A(2, f.model.nv);
  Eigen::VectorXd b(2);
  for (auto _ : state) {
    stride::gaze::axisDirectionKinematics(f.model, f.data, f.camera, Eigen::Vector3d::UnitZ(),
                                          Eigen::Vector3d::UnitZ(), f.v, k);
    stride::gaze::gazeTaskRows(k, {25.0, 10.0}, A, b);
    benchmark::DoNotOptimize(A.data());
  }
}
BENCHMARK(AxisDirectionRow);

}  // namespace

BENCHMARK_MAIN();
