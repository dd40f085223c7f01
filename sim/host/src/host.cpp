// The host loop: controller at the control period, engine in between (zero-order hold), timeline and
// pushes. Each cycle feeds the trackers (host_trackers) and writes one log row from the column registry
// (host_columns); the summary and the figures come at the end.
#include <stride/sim/host.hpp>

#include "ground_fault_log.hpp"
#include "host_columns.hpp"
#include "host_setup.hpp"
#include "host_trackers.hpp"
#include "live_control.hpp"
#include "live_describe.hpp"
#include "run_reloads.hpp"
#include "perturbed_sensing.hpp"
#include "run_log.hpp"
#include "sensed_state.hpp"
#include "summary_json.hpp"

#include <stride/sim/timeline.hpp>

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>

namespace stride::sim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// Applies the timeline entries due at t; tells the hand tracker when the target's object changes.
void playTimeline(core::Controller& c, const Scenario& sc, std::size_t& next, double t, detail::HostTrackers& trackers) {
  for (; next < sc.timeline.size() && sc.timeline[next].time <= t + 1e-9; ++next) {
    applyTimelineEntry(c, sc, sc.timeline[next]);
    if (sc.timeline[next].object == trackers.target.object) trackers.hand.targetChanged(t);
  }
}

/// Advances the engine one control period with the command held, timing it into v.ms_sim; false when the
/// simulation diverged. A non-finite command is never handed to the engine: the run stops after this
/// cycle's row (stride-sim exits non-zero).
bool advance(Engine& engine, detail::CycleValues& v, double period, bool finite, const core::CycleResult& r, RunSummary& sum) {
  const auto start = Clock::now();
  bool ok = true;
  if (!finite) {
    sum.stop_reason = "non_finite_command";
    spdlog::error("t = {:.3f} s: the controller's command is not finite (status {}: {}); stopping", v.t,
                  core::toString(r.status), r.message);
  } else {
    try {
      engine.advance(v.qdd, v.tau, period);
    } catch (const std::exception& e) {
      spdlog::error("t = {:.3f} s: the simulation diverged: {}", v.t, e.what());
      ok = false;
    }
  }
  v.ms_sim = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return ok;
}

/// `--dump-problems`: every cycle's problem to <out>/problems.lexls while alive.
class ProblemDump {
 public:
  ProblemDump(core::Controller& c, bool on, const fs::path& out) : c_(c) {
    if (!on) return;
    file_.open(out / "problems.lexls");
    c_.setProblemDump(&file_);
  }
  ~ProblemDump() { c_.setProblemDump(nullptr); }
  ProblemDump(const ProblemDump&) = delete;
  ProblemDump& operator=(const ProblemDump&) = delete;

 private:
  core::Controller& c_;
  std::ofstream file_;
};

void reportRun(const RunSummary& sum, double wall) {
  spdlog::info("{} cycles, {:.2f} s simulated in {:.2f} s; cycle {:.3f} ms mean, {:.3f} ms p99; solve {:.3f} ms mean; "
               "fell: {}; steps: {}; wrote {}",
               sum.cycles, sum.simulated_time, wall, sum.cycle_ms.mean, sum.cycle_ms.p99, sum.solve_ms.mean,
               sum.fell ? sum.fall_reason : "no", sum.steps_taken, sum.out_dir);
}

}  // namespace

RunSummary runScenario(const Scenario& sc, const RunOptions& opt) {
  const EngineKind engine_kind = opt.engine.value_or(sc.engine);
  const double duration = opt.duration.value_or(sc.duration), period = detail::controlPeriod(sc, opt);
  const fs::path out = opt.out_dir.empty() ? fs::path("out") / sc.name : fs::path(opt.out_dir);
  fs::create_directories(out);
  spdlog::info("scenario {} ({}): hierarchy {}, engine {}, {} s, control period {} ms", sc.name, sc.file, sc.hierarchy,
               toString(engine_kind), duration, period * 1e3);
  // A live run keeps the text it started from (its saved scenario reruns that, whatever the file becomes).
  const bool from_text = opt.live || !sc.hierarchy_as.empty();
  const std::string start_text = from_text ? detail::readHierarchyText(sc.hierarchy) : std::string();
  core::ConfigDocument start_doc = from_text ? detail::scenarioDocument(sc, start_text) : core::ConfigDocument{};
  const std::vector<core::IncludedFile> start_included = start_doc.included;  // what the session's record copies
  core::Controller controller = from_text ? core::Controller(std::move(start_doc)) : core::Controller(sc.hierarchy);
  const auto& robot = controller.component<core::RobotModel>(sc.robot);
  const Model model = robot.model();  // the host's copy: a reloaded hierarchy brings its own (the same robot)
  Data data(model);
  const long cycles = std::lround(duration / period);
  detail::HostTrackers trackers(sc, controller, robot, model, data, engine_kind, period, cycles, out);
  detail::CycleValues v(model, detail::initialState(sc, controller, robot));
  std::unique_ptr<Engine> engine = detail::makeEngine(sc, opt, engine_kind, model, v.state);
  const core::NamedVector* tau_output = trackers.mirrors.mirror(detail::torqueOutput(sc, controller, engine_kind));
  ProblemDump dump(controller, opt.dump_problems, out);
  core::ColumnRegistry columns;
  detail::declareHostColumns(columns, v, trackers.columnSources(sc, model, data, controller, *engine));
  detail::writeUnfinishedSummary(out / "summary.json", sc, engine_kind);
  detail::RunLog log(columns, out, sc, engine_kind, period, duration, opt);
  std::optional<detail::LiveControl> live;
  auto describe = [&] {
    opt.live->channel->setDescription(detail::describeSession(
        {sc, engine_kind, period, *opt.live, columns, trackers.support, trackers.obstacles}, controller));
  };
  if (opt.live) {
    live.emplace(*opt.live, columns, out);
    live->record().setStart(start_text, detail::hierarchyFile(sc), start_included);
    describe();
    live->onSet([&](const std::string& object) {
      if (object == trackers.target.object) trackers.hand.targetChanged(v.t);
    });
    if (opt.live->ready) opt.live->ready(model.source);
  }
  detail::RunReloads reloads(sc, model, engine_kind, period, trackers.mirrors, live ? &*live : nullptr, out,
                             opt.live ? std::function<void()>(describe) : std::function<void()>());
  detail::SensedState sensed(opt.perturbation, opt.faults, model, v.state);
  detail::GroundFaultLog ground_faults(opt.ground_faults);
  detail::CommandDelay delay(opt.perturbation.latency);
  detail::Progress progress(period);
  RunSummary sum;
  std::size_t next_set = 0;
  const auto wall_start = Clock::now();
  long k = 0;
  for (; k < cycles; ++k) {
    v.k = k;
    v.t = static_cast<double>(k) * period;
    playTimeline(controller, sc, next_set, v.t, trackers);
    if (live) live->boundary(controller, *engine, model, k, v.t, opt.cancel);
    reloads.boundary(controller, k, v.t);
    ground_faults.cycle(v.t);
    engine->state(v.state.q, v.state.v);
    trackers.velocity.cycle(model, v.state.v, v.t);
    trackers.obstacles.cycle(v.t, *engine);  // at the state this cycle's command is computed for
    const core::RobotState& seen = sensed.read(v.t, v.state);
    const core::CycleResult& r = controller.update(seen, v.t);
    trackers.mirrors.refresh();
    v.qdd = controller.value(sc.acceleration);
    if (tau_output) v.tau = tau_output->data.head(tau_output->size);
    reloads.afterUpdate(seen, v.t, v.qdd, v.tau);  // while a reloaded hierarchy ramps in
    const bool finite = trackers.command.cycle(model, v.qdd, v.tau, v.t);
    trackers.cycle(v, r, *engine);
    delay.apply(v.qdd, v.tau);  // the command computed `latency` periods ago, when the run is so perturbed
    const bool diverged = !advance(*engine, v, period, finite, r, sum);
    trackers.violations.cycle(controller);
    log.writeRow();
    if (live) live->publish(k, v.t, false);
    if (opt.cancel && opt.cancel->load(std::memory_order_relaxed)) sum.stop_reason = "interrupted";
    if (!sum.stop_reason.empty() || trackers.fell(v, diverged, *engine)) {
      ++k;
      break;
    }
    progress.cycle(k, r, trackers.stats);
  }
  log.close();
  if (live) {
    live->publish(k - 1, static_cast<double>(k - 1) * period, true);
    if (!opt.live->save_scenario.empty())
      live->record().saveScenario(opt.live->save_scenario, sc, static_cast<double>(k) * period, engine_kind, period, *opt.live);
  }
  const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
  sum.cycles = k;
  sum.simulated_time = static_cast<double>(k) * period;
  sum.out_dir = out.string();
  trackers.summarize(sum);
  detail::writeSummaryJson(out / "summary.json", sum, trackers.summaryInputs(sc, opt, *engine, duration, wall));
  reportRun(sum, wall);
  detail::drawFigures(sc, opt, out);
  return sum;
}

}  // namespace stride::sim
