// Cost of OdeWorld::step() on the HRP-2 model: standing on 8 sole-corner contacts under a joint PD, and in
// free flight without ground.

#include <stride/sim/ode_world.hpp>

#include "sim_test_support.hpp"

#include <benchmark/benchmark.h>
#include <spdlog/spdlog.h>

namespace {

void run(benchmark::State& state, bool ground) {
  spdlog::set_level(spdlog::level::warn);
  stride::sim::OdeSettings settings;
  settings.ground = ground;
  stride::sim::OdeWorld world = stride::sim::OdeWorld::fromUrdfFile(STRIDE_HRP2_URDF, settings);
  const Eigen::VectorXd q_ref = stride::sim::test::hrp2HalfSitting(world.jointNames());
  world.setState(q_ref, Eigen::VectorXd::Zero(world.nv()));
  Eigen::VectorXd q(world.nq()), v(world.nv()), tau(world.nj());
  // Stiff legs and chest; soft arms and head (their light links cannot take stiff explicit gains at 1 ms).
  Eigen::VectorXd kp(world.nj()), kd(world.nj());
  for (int i = 0; i < world.nj(); ++i) {
    const std::string& n = world.jointNames()[static_cast<std::size_t>(i)];
    const bool stiff = n.rfind("RLEG", 0) == 0 || n.rfind("LLEG", 0) == 0 || n.rfind("CHEST", 0) == 0;
    kp[i] = !ground ? 0.0 : stiff ? 2000.0 : 20.0;  // free flight: limp (a foot in the air is light)
    kd[i] = !ground ? 0.0 : stiff ? 40.0 : 0.05;
  }
  for (int k = 0; k < 200; ++k) {  // settle on the contacts
    world.getState(q, v);
    world.applyTorques(kp.cwiseProduct(q_ref.tail(world.nj()) - q.tail(world.nj())) - kd.cwiseProduct(v.tail(world.nj())));
    world.step();
  }
  for (auto _ : state) {
    world.getState(q, v);
    tau = kp.cwiseProduct(q_ref.tail(world.nj()) - q.tail(world.nj())) - kd.cwiseProduct(v.tail(world.nj()));
    world.applyTorques(tau);
    world.step();
  }
  state.counters["contact_points"] = static_cast<double>(world.footContacts().empty() ? 0 : world.footContacts()[0].points +
                                                                                              world.footContacts()[1].points);
}

void BM_OdeStepStanding(benchmark::State& state) { run(state, true); }
void BM_OdeStepFreeFlight(benchmark::State& state) { run(state, false); }

}  // namespace

BENCHMARK(BM_OdeStepStanding)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_OdeStepFreeFlight)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_MAIN();
