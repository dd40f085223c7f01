// Cost of writing the whole-body rows of one control cycle on HRP-2 (random state, fixed seed), after
// computeCycleTerms, and of the cycle terms plus the rows. Run:
//   build/bin/stride-bench-wholebody --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
// The model path can be given as STRIDE_HRP2_URDF.
#include <cstdlib>
#include <random>
#include <span>
#include <vector>

#include <benchmark/benchmark.h>

#include "stride/model/all.hpp"
#include "stride/wholebody/all.hpp"

namespace {

namespace wb = stride::wholebody;

struct Fixture {
  stride::Model model;
  stride::Data data;
  Eigen::VectorXd q, v;
  std::vector<stride::FrameIndex> frames;
  std::vector<wb::Contact> contacts;
  Eigen::MatrixXd A;   // one level-sized matrix that every term writes into
  Eigen::VectorXd lb, ub;
  Eigen::MatrixXd B;
  Eigen::VectorXd c, q_ref, kp, kd;

  static stride::Model load() {
    const char* env = std::getenv("STRIDE_HRP2_URDF");
    return stride::loadUrdf(env ? env : STRIDE_SOURCE_DIR "/robots/hrp2/hrp2.urdf");
  }
  Fixture()
      : model(load()), data(model), A(Eigen::MatrixXd::Zero(200, 100)), lb(Eigen::VectorXd::Zero(200)),
        ub(Eigen::VectorXd::Zero(200)), B(Eigen::MatrixXd::Ones(3, 2)), c(Eigen::VectorXd::Ones(3)) {
    std::mt19937 rng(2014);
    q = stride::randomConfiguration(model, rng);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    v.resize(model.nv);
    for (int i = 0; i < model.nv; ++i) v[i] = u(rng);
    for (const char* name : {"r_sole", "l_sole", "r_hand", "torso"}) frames.push_back(model.frameId(name));
    contacts = {wb::Contact{frames[0], {}}, wb::Contact{frames[1], {}}};
    q_ref = Eigen::VectorXd::Zero(model.nj);
    kp = Eigen::VectorXd::Constant(model.nj, 4.0);
    kd = Eigen::VectorXd::Constant(model.nj, 4.0);
    stride::computeCycleTerms(model, data, q, v, frames);
  }

  // Level 1 of the thesis plus the whole-body objectives; `support` contacts (1 = single support on r_sole).
  void writeRows(int support) {
    const Eigen::Index nv = model.nv, nj = model.nj;
    const auto m = static_cast<Eigen::Index>(support);
    const Eigen::Index wcol = nv, ccol = nv + 7 * m, ycol = ccol + 2;
    const std::span<const wb::Contact> active(contacts.data(), static_cast<std::size_t>(support));
    Eigen::Index r = 0;
    wb::jointAccelerationBounds(model, q, v, {0.1, 50.0}, lb.segment(0, nj), ub.segment(0, nj));
    wb::newtonEulerRows(model, data, active, A.block(r, 0, 6, nv), A.block(r, wcol, 6, 7 * m), lb.segment(r, 6));
    r += 6;
    wb::torqueLimitRows(model, data, active, A.block(r, 0, nj, nv), A.block(r, wcol, nj, 7 * m), lb.segment(r, nj),
                        ub.segment(r, nj));
    r += nj;
    for (Eigen::Index i = 0; i < m; ++i) {
      wb::contactMaintenanceRows(model, data, active[static_cast<std::size_t>(i)].frame, A.block(r, 0, 6, nv),
                                 lb.segment(r, 6));
      r += 6;
      wb::contactWrenchRows(active[static_cast<std::size_t>(i)].parameters, A.block(r, wcol + 7 * i, 6, 7),
                            lb.segment(r, 6), ub.segment(r, 6));
      r += 6;
    }
    wb::comHeightRow(model, data, v, {}, A.block(r, 0, 1, nv), lb.segment(r, 1));
    r += 1;
    wb::comCouplingRows(model, data, A.block(r, 0, 2, nv), A.block(r, ccol, 2, 2), lb.segment(r, 2));
    r += 2;
    if (support == 1) {
      wb::swingFootCouplingRows(model, data, frames[1], B, c, A.block(r, 0, 3, nv), A.block(r, ycol, 3, 2),
                                lb.segment(r, 3));
      r += 3;
      wb::frameOrientationTaskRows(model, data, frames[1], v, {}, A.block(r, 0, 3, nv), lb.segment(r, 3));
      r += 3;
    }
    wb::frameOrientationTaskRows(model, data, frames[3], v, {}, A.block(r, 0, 3, nv), lb.segment(r, 3));
    r += 3;
    wb::framePositionTaskRows(model, data, frames[2], v, {}, {25.0, 10.0, 0.5, wb::kInfinity}, A.block(r, 0, 3, nv),
                              lb.segment(r, 3));
    r += 3;
    wb::jointPDRows(model, q, v, q_ref, kp, kd, A.block(r, 0, nj, nv), lb.segment(r, nj));
    benchmark::DoNotOptimize(A.data());
    benchmark::DoNotOptimize(lb.data());
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_WholeBodyRows(benchmark::State& state) {
  Fixture& f = fixture();
  const int support = static_cast<int>(state.range(0));
  for (auto _ : state) f.writeRows(support);
}
BENCHMARK(BM_WholeBodyRows)->Arg(1)->Arg(2)->ArgName("contacts")->Unit(benchmark::kMicrosecond);

void BM_CycleTermsAndWholeBodyRows(benchmark::State& state) {
  Fixture& f = fixture();
  const int support = static_cast<int>(state.range(0));
  for (auto _ : state) {
    stride::computeCycleTerms(f.model, f.data, f.q, f.v, f.frames);
    f.writeRows(support);
  }
}
BENCHMARK(BM_CycleTermsAndWholeBodyRows)->Arg(1)->Arg(2)->ArgName("contacts")->Unit(benchmark::kMicrosecond);

void BM_TorqueLimitRows(benchmark::State& state) {
  Fixture& f = fixture();
  const Eigen::Index nv = f.model.nv, nj = f.model.nj;
  for (auto _ : state) {
    wb::torqueLimitRows(f.model, f.data, f.contacts, f.A.block(0, 0, nj, nv), f.A.block(0, nv, nj, 14),
                        f.lb.segment(0, nj), f.ub.segment(0, nj));
    benchmark::DoNotOptimize(f.A.data());
  }
}
BENCHMARK(BM_TorqueLimitRows)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
