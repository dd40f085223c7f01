// stride-sim SCENARIO.xml [--engine ode|ideal] [--hierarchy FILE] [--out DIR] [--duration S] [--period S]
//            [--push T,BODY,JX,JY,JZ,DURATION]... [--set OBJECT.PARAMETER=VALUE]... [--perturb KEY=VALUE]...
//            [--fault KIND@T[+D][,JOINT[,Q_STD[,V_STD]]] | no_ground@T[+D],FRAME]... [--dump-problems] [--log-csv] [--plots|--no-plots]
//            [--python EXE] [--live [--speed X] [--port N] [--bind ADDRESS --token TOKEN] [--stream-hz N] [--ramp S]
//            [--paused] [--save-scenario FILE] [--viewer DIR]]
#include <stride/core/errors.hpp>
#include <stride/sim/host.hpp>
#include <stride/sim/overrides.hpp>

#include "live_session.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace {

std::atomic<bool> interrupted{false};  // set by SIGINT / SIGTERM: the run stops after the cycle's row
static_assert(std::atomic<bool>::is_always_lock_free);
extern "C" void onSignal(int) { interrupted.store(true); }

int usage(const char* message) {
  if (message) std::fprintf(stderr, "stride-sim: %s\n", message);
  std::fprintf(stderr,
               "usage: stride-sim SCENARIO.xml [--engine ode|ideal] [--hierarchy FILE] [--out DIR] [--duration S]\n"
               "                  [--period S] [--push T,BODY,JX,JY,JZ,DURATION]... [--set OBJECT.PARAMETER=VALUE]...\n"
               "                  [--perturb KEY=VALUE]... [--fault SPEC]... [--dump-problems] [--log-csv] [--log-bits N]\n"
               "                  [--plots | --no-plots] [--python EXE]\n"
               "                  [--live [--speed X] [--port N] [--bind ADDRESS --token TOKEN] [--stream-hz N] [--ramp S]\n"
               "                   [--paused] [--save-scenario FILE] [--viewer DIR]]\n"
               "Runs a scenario (configs/scenarios/*.xml) and writes DIR/log.stlog (one row per cycle; stride-log\n"
               "converts it), DIR/summary.json and figures (default DIR: out/<scenario name>). --log-csv also\n"
               "writes DIR/log.csv and DIR/log_columns.csv; --log-bits N keeps N significant bits of the general\n"
               "columns in log.stlog (default 53: all). --hierarchy runs it with another hierarchy file than the\n"
               "scenario's <controller hierarchy=...>. --push adds a push (impulse J N·s, world frame, on frame\n"
               "BODY at T s over DURATION s); --set a parameter change at t = 0 after the scenario's own;\n"
               "--perturb (ode engine) KEY = mass (fraction), com (m), friction, q_noise, v_noise (std), latency\n"
               "(control periods), seed; --fault KIND@T[+DURATION][,JOINT[,Q_STD[,V_STD]]] a fault of the state the\n"
               "controller reads: state_nan, state_inf, stuck, noisy; --fault no_ground@T[+DURATION],FRAME no ground\n"
               "under FRAME's foot (ode engine) (docs/sim.md, \"Faults\").\n"
               "Exit status: 0 ran (a fall is a result: see summary.json), 1 error, 2 usage, 3 stopped on a\n"
               "non-finite command, 130 stopped by SIGINT or SIGTERM (summary.json stop_reason).\n%s",
               stride::sim::tool::liveUsage());
  return 2;
}

void addFault(const stride::sim::FaultOption& fault, stride::sim::RunOptions& opt) {
  if (const auto* sensing = std::get_if<stride::sim::SensingFault>(&fault)) opt.faults.push_back(*sensing);
  else opt.ground_faults.push_back(std::get<stride::sim::GroundFault>(fault));
}

bool number(const char* text, double& x) {
  char* end = nullptr;
  x = std::strtod(text, &end);
  return end != text && *end == '\0' && x > 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string file, hierarchy;
  stride::sim::RunOptions opt;
  std::vector<stride::sim::Push> pushes;
  std::vector<stride::sim::TimelineEntry> overrides;
  stride::sim::tool::LiveCommandLine live;
  for (int i = 1; i < argc; ++i) {
    std::string live_error;
    if (const int taken = stride::sim::tool::parseLiveOption(argc, argv, i, live, live_error); taken != 0) {
      if (taken < 0) return usage(live_error.c_str());
      continue;
    }
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--engine") {
      const char* v = value();
      if (!v) return usage("--engine needs ode or ideal");
      try {
        opt.engine = stride::sim::engineKindFromString(v);
      } catch (const std::exception& e) {
        return usage(e.what());
      }
    } else if (a == "--hierarchy") {
      const char* v = value();
      if (!v) return usage("--hierarchy needs a hierarchy XML file");
      hierarchy = v;
    } else if (a == "--out") {
      const char* v = value();
      if (!v) return usage("--out needs a directory");
      opt.out_dir = v;
    } else if (a == "--duration" || a == "--period") {
      const char* v = value();
      double x = 0;
      if (!v || !number(v, x)) return usage((a + " needs a positive number of seconds").c_str());
      (a == "--duration" ? opt.duration : opt.control_period) = x;
    } else if (a == "--push" || a == "--set" || a == "--perturb" || a == "--fault") {
      const char* v = value();
      if (!v) return usage((a + " needs a value").c_str());
      try {
        if (a == "--push") pushes.push_back(stride::sim::parsePushOption(v));
        else if (a == "--set") overrides.push_back(stride::sim::parseSetOption(v));
        else if (a == "--fault") addFault(stride::sim::parseFaultOption(v), opt);
        else stride::sim::parsePerturbOption(v, opt.perturbation);
      } catch (const std::exception& e) {
        return usage(e.what());
      }
    } else if (a == "--log-csv") {
      opt.csv_log = true;
    } else if (a == "--log-bits") {
      const char* v = value();
      double bits = 0;
      if (!v || !number(v, bits) || bits != std::floor(bits) || bits > 53)
        return usage("--log-bits needs a whole number of significant bits, 1 to 53");
      opt.log_significant_bits = static_cast<int>(bits);
    } else if (a == "--dump-problems") {
      opt.dump_problems = true;
    } else if (a == "--plots") {
      opt.plots = true;
    } else if (a == "--no-plots") {
      opt.plots = false;
    } else if (a == "--python") {
      const char* v = value();
      if (!v) return usage("--python needs an interpreter");
      opt.python = v;
    } else if (a == "-h" || a == "--help") {
      usage(nullptr);
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      return usage(("unknown option " + a).c_str());
    } else if (file.empty()) {
      file = a;
    } else {
      return usage("only one scenario file");
    }
  }
  if (file.empty()) return usage("no scenario file");
  if (const std::string why = stride::sim::tool::checkLiveOptions(live); !why.empty()) return usage(why.c_str());
  if (!live.options.save_scenario.empty() && (!opt.faults.empty() || !opt.ground_faults.empty() || opt.perturbation.any()))
    return usage("--save-scenario writes a scenario file, which holds no --perturb or --fault: drop them");
  live.options.command_line_sets = overrides;
  live.options.command_line_pushes = pushes;
  try {
    stride::sim::Scenario scenario = stride::sim::loadScenario(file);
    if (!hierarchy.empty()) scenario.hierarchy = std::filesystem::absolute(hierarchy).string();
    for (const auto& p : pushes) stride::sim::addPush(scenario, p);
    for (const auto& e : overrides) stride::sim::addOverride(scenario, e);
    opt.cancel = &interrupted;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    const std::string stop = live.on ? stride::sim::tool::runLive(scenario, opt, live).stop_reason
                                     : stride::sim::runScenario(scenario, opt).stop_reason;
    if (stop == "interrupted") return 130;
    if (!stop.empty()) return 3;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
