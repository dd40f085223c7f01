// Rigid-body algorithms on HRP-2 at a random state (fixed seed). Run:
//   build/bin/stride-bench-dynamics --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
// The model path can be given as STRIDE_HRP2_URDF.
#include <cstdlib>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "stride/model/all.hpp"

namespace {

struct Fixture {
  stride::Model model;
  stride::Data data;
  Eigen::VectorXd q, v, a;
  std::vector<stride::FrameIndex> frames;
  stride::Matrix6X J;

  static stride::Model load() {
    const char* env = std::getenv("STRIDE_HRP2_URDF");
    return stride::loadUrdf(env ? env : STRIDE_SOURCE_DIR "/robots/hrp2/hrp2.urdf");
  }
  Fixture() : model(load()), data(model), J(6, model.nv) {
    std::mt19937 rng(2014);
    q = stride::randomConfiguration(model, rng);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    v.resize(model.nv);
    a.resize(model.nv);
    for (int i = 0; i < model.nv; ++i) {
      v[i] = u(rng);
      a[i] = u(rng);
    }
    for (const char* name : {"r_sole", "l_sole", "r_hand", "torso", "gaze"}) frames.push_back(model.frameId(name));
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void rnea(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(stride::rnea(f.model, f.data, f.q, f.v, f.a).data());
}
void crba(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(stride::crba(f.model, f.data, f.q).data());
}
void nonlinear_effects(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(stride::nonLinearEffects(f.model, f.data, f.q, f.v).data());
}
void forward_kinematics(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    stride::forwardKinematics(f.model, f.data, f.q, f.v);
    benchmark::DoNotOptimize(f.data.frame_translation.data());
  }
}
// Jacobians of the 5 task frames (soles, right hand, torso, gaze) after one forward kinematics.
void frame_jacobians(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    stride::forwardKinematics(f.model, f.data, f.q);
    for (const stride::FrameIndex frame : f.frames) {
      stride::frameJacobian(f.model, f.data, frame, f.data.frame_jacobian[static_cast<std::size_t>(frame)]);
    }
    benchmark::DoNotOptimize(f.data.frame_jacobian.data());
  }
}
void com_jacobian(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(stride::jacobianCenterOfMass(f.model, f.data, f.q).data());
}
void cycle_terms(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) {
    stride::computeCycleTerms(f.model, f.data, f.q, f.v, f.frames);
    benchmark::DoNotOptimize(f.data.H.data());
  }
}
void forward_dynamics(benchmark::State& state) {
  Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(stride::forwardDynamics(f.model, f.data, f.q, f.v, f.a).data());
}

BENCHMARK(rnea);
BENCHMARK(crba);
BENCHMARK(nonlinear_effects);
BENCHMARK(forward_kinematics);
BENCHMARK(frame_jacobians);
BENCHMARK(com_jacobian);
BENCHMARK(cycle_terms);
BENCHMARK(forward_dynamics);

}  // namespace

BENCHMARK_MAIN();
