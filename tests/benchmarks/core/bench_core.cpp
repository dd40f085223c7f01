// Cost of one Controller::update and its parts (counters: model, assembly, solve, post, in µs per cycle).
//   toy:   5 variables, 3 bounds, 2 general levels (framework overhead around a tiny solve)
//   hrp2:  the HRP-2 model (36 variables): bounds on q̈, one equality level on q̈, model terms each cycle
#include <stride/core/controller.hpp>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>

using namespace stride::core;

namespace {

std::string writeXml(const std::string& name, const std::string& body) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << body;
  return p.string();
}

std::string toyXml() {
  return std::string("<stride>\n  <plugins><library file=\"") + STRIDE_BENCH_PLUGIN + "\"/></plugins>\n"
         "  <robot type=\"toy_robot\" dofs=\"3\"/>\n"
         "  <components><component name=\"blocks\" type=\"toy_blocks\" size=\"2\"/></components>\n"
         "  <hierarchy>\n"
         "    <level name=\"limits\"><term name=\"box\" type=\"toy_box\" variable=\"qdd\" lower=\"-1\" upper=\"1\"/></level>\n"
         "    <level name=\"hard\"><term name=\"sum\" type=\"toy_sum\" upper=\"0.5\"/>"
         "<term name=\"couple\" type=\"toy_coupling\" a=\"qdd\" b=\"y\"/></level>\n"
         "    <level name=\"goals\"><term name=\"g1\" type=\"toy_target\" variable=\"qdd\" target=\"2 -0.3 0.4\"/>"
         "<term name=\"g2\" type=\"toy_target\" variable=\"y\" target=\"0.7 0.6 0 0\" weight=\"0.5\"/></level>\n"
         "  </hierarchy>\n</stride>\n";
}

std::string hrp2Xml() {
  std::string target;
  for (int i = 0; i < 36; ++i) {
    if (i) target += ' ';
    target += i % 2 ? "60" : "-0.5";  // half of them beyond the bounds: active set of 18
  }
  return std::string("<stride>\n  <plugins><library file=\"") + STRIDE_BENCH_PLUGIN + "\"/></plugins>\n"
         "  <robot description=\"" STRIDE_BENCH_ROBOTS_DIR "/hrp2/hrp2.robot.xml\"/>\n"
         "  <hierarchy>\n"
         "    <level name=\"limits\"><term name=\"box\" type=\"toy_box\" variable=\"qdd\" lower=\"-50\" upper=\"50\"/></level>\n"
         "    <level name=\"goal\"><term name=\"g\" type=\"toy_target\" variable=\"qdd\" frame=\"r_hand\" target=\"" +
         target + "\"/></level>\n"
         "  </hierarchy>\n</stride>\n";
}

void runCycles(benchmark::State& state, const std::string& file) {
  Controller c(file);
  RobotState s = c.initialState();
  c.update(s, 0.0);
  double t = 0.0, model = 0, assembly = 0, solve = 0, post = 0;
  long n = 0;
  for (auto _ : state) {
    t += 0.005;
    const CycleResult& r = c.update(s, t);
    if (r.status != CycleStatus::Solved) state.SkipWithError(r.message);
    model += r.timing.model;
    assembly += r.timing.assembly;
    solve += r.timing.solve;
    post += r.timing.post;
    ++n;
  }
  const double us = 1e6 / static_cast<double>(n ? n : 1);
  state.counters["model_us"] = model * us;
  state.counters["assembly_us"] = assembly * us;
  state.counters["solve_us"] = solve * us;
  state.counters["post_us"] = post * us;
}

void BM_ToyCycle(benchmark::State& state) { runCycles(state, writeXml("stride_bench_toy.xml", toyXml())); }
void BM_Hrp2BoundsAndTarget(benchmark::State& state) { runCycles(state, writeXml("stride_bench_hrp2.xml", hrp2Xml())); }

}  // namespace

BENCHMARK(BM_ToyCycle)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Hrp2BoundsAndTarget)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
