// One control period of the host on tests/scenario/fixtures/hrp2_stand_pd.xml (HRP-2 standing, toy terms): Controller::update
// at the engine's state, then the engine advanced by T = 5 ms with the command held; and the impact solve of
// the ideal engine (eq. 23-24 with both soles in contact).
#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/sim/engine.hpp>
#include <stride/sim/impact.hpp>

#include <benchmark/benchmark.h>
#include <spdlog/spdlog.h>

namespace {

using namespace stride;

void hostPeriod(benchmark::State& st, sim::EngineKind kind) {
  spdlog::set_level(spdlog::level::warn);
  core::Controller controller(std::string(STRIDE_FIXTURE_DIR) + "/hrp2_stand_pd.xml");
  const auto& robot = controller.component<core::RobotModel>("robot");
  sim::EngineSetup setup;
  setup.urdf = robot.model().source;
  setup.model = &robot.model();
  setup.feet = {"r_sole", "l_sole"};
  auto engine = kind == sim::EngineKind::Ode ? sim::makeOdeEngine(setup) : sim::makeIdealEngine(setup);
  core::RobotState state = controller.initialState();
  engine->reset(state.q, state.v);
  Eigen::VectorXd qdd(robot.model().nv), tau = Eigen::VectorXd::Zero(robot.model().nj);
  double t = 0;
  for (auto _ : st) {
    engine->state(state.q, state.v);
    controller.update(state, t);
    qdd = controller.value("qdd");
    if (kind == sim::EngineKind::Ode) tau = controller.output("dynamics.tau");
    engine->advance(qdd, tau, 0.005);
    t += 0.005;
    if (t > 2.0) {  // stay near the standing posture: restart every 2 s of simulated time
      st.PauseTiming();
      state = controller.initialState();
      engine->reset(state.q, state.v);
      t = 0;
      st.ResumeTiming();
    }
  }
}

void BM_HostPeriodOde(benchmark::State& st) { hostPeriod(st, sim::EngineKind::Ode); }
void BM_HostPeriodIdeal(benchmark::State& st) { hostPeriod(st, sim::EngineKind::Ideal); }

void BM_IdealImpactTwoFeet(benchmark::State& st) {
  core::Controller controller(std::string(STRIDE_FIXTURE_DIR) + "/hrp2_stand_pd.xml");
  const Model& model = controller.component<core::RobotModel>("robot").model();
  Data data(model);
  const core::RobotState s = controller.initialState();
  sim::ImpactSolver impact(model, 2);
  const std::vector<FrameIndex> feet{model.frameId("r_sole"), model.frameId("l_sole")};
  const FrameIndex torso = model.frameId("torso");
  const Eigen::Vector3d r_d(0, 15, 0);
  for (auto _ : st) {
    impact.solve(model, data, s.q, s.v, feet, torso, r_d);
    benchmark::DoNotOptimize(impact.velocity().data());
  }
}

}  // namespace

BENCHMARK(BM_HostPeriodOde)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HostPeriodIdeal)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_IdealImpactTwoFeet)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
