// The host loop: controller at the control period, engine in between (zero-order hold), timeline and
// pushes, per-cycle log, summary and figures.
#include <stride/sim/host.hpp>

#include "support.hpp"

#include <stride/sim/impact.hpp>
#include <stride/sim/timeline.hpp>

#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/model/center_of_mass.hpp>
#include <stride/model/kinematics.hpp>

#include "obstacles.hpp"
#include "perturbed_sensing.hpp"
#include "recovery.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>

#ifndef STRIDE_SIM_PYTHON
#define STRIDE_SIM_PYTHON ""
#endif
#ifndef STRIDE_SIM_PLOT_SCRIPT
#define STRIDE_SIM_PLOT_SCRIPT ""
#endif

namespace stride::sim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr double kFallComHeight = 0.5;           // m
constexpr double kFallTilt = 30.0 * M_PI / 180;  // rad
constexpr double kStepMinAirTime = 0.05;         // s: a touch-down after at least this long in the air is a step
constexpr double kCopMargin = 1e-3;              // m: CoP on the support boundary counts as inside
constexpr double kViolationTolerance = 1e-6;     // ‖v_k‖² above this: the level was not met in that cycle
constexpr double kSurvivalAfterPush = 4.0;       // s a run must last after the last pulse to count as survived

Stats stats(std::vector<double> x) {
  Stats s;
  if (x.empty()) return s;
  std::sort(x.begin(), x.end());
  s.mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  auto pct = [&](double p) { return x[std::min(x.size() - 1, static_cast<std::size_t>(std::floor(p * static_cast<double>(x.size() - 1) + 0.5)))]; };
  s.p50 = pct(0.5);
  s.p99 = pct(0.99);
  s.max = x.back();
  return s;
}

std::string json(double x) {
  if (!std::isfinite(x)) return "null";
  char b[64];
  std::snprintf(b, sizeof b, "%.9g", x);
  return b;
}
std::string json(const Eigen::Vector3d& v) {
  std::string s("[");
  s.append(json(v.x())).append(", ").append(json(v.y())).append(", ").append(json(v.z())).append("]");
  return s;
}
std::string json(const Stats& s) {
  return "{\"mean\": " + json(s.mean) + ", \"p50\": " + json(s.p50) + ", \"p99\": " + json(s.p99) + ", \"max\": " + json(s.max) + "}";
}
std::string jsonString(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string survivalDefinition(const ScenarioOutputs& o) {
  char b[512];
  std::snprintf(b, sizeof b,
                "no fall until the end of the run, the run lasting at least %.3g s after the end of the last pulse, and "
                "settled again: for a whole %.3g s after the pulse the capture point within %.3g m of the hull of both "
                "soles (each where it last stood) and the horizontal CoM speed below its largest value over the %.3g s "
                "before the push + %.3g m/s",
                kSurvivalAfterPush, o.recovery_window, o.recovery_capture_margin, o.recovery_window, o.recovery_speed_margin);
  return b;
}

std::string recoveryJson(const detail::RecoveryReport& r) {
  return "{\"push_time_s\": " + json(r.push_time) + ", \"pulse_end_s\": " + json(r.push_end) +
         ", \"settled\": " + (r.settled ? "true" : "false") +
         ", \"settle_time_s\": " + (r.settled ? json(r.settle_time) : "null") +
         ", \"steps_to_recover\": " + std::to_string(r.steps_to_recover) +
         ", \"max_capture_point_error_m\": " + json(r.max_capture_point_error) +
         ", \"speed_band_mps\": " + json(r.speed_band) + ", \"peak_cycle_ms\": " + json(r.peak_cycle_ms) + "}";
}

std::string perturbationJson(const Perturbation& p) {
  return "{\"mass\": " + json(p.mass) + ", \"com_m\": " + json(p.com) +
         ", \"friction\": " + (p.friction ? json(*p.friction) : "null") + ", \"q_noise\": " + json(p.q_noise) +
         ", \"v_noise\": " + json(p.v_noise) + ", \"latency_periods\": " + std::to_string(p.latency) +
         ", \"seed\": " + std::to_string(p.seed) + "}";
}

Eigen::Vector3d targetOf(const core::Controller& c, const std::string& object, const std::string& parameter) {
  const core::ParamValue& v = c.parameter(object, parameter);
  if (const auto* p = std::get_if<Eigen::Vector3d>(&v)) return *p;
  if (const auto* p = std::get_if<Eigen::VectorXd>(&v); p && p->size() >= 3) return p->head<3>();
  throw std::runtime_error("target " + object + "." + parameter + " is not a 3-vector");
}

/// The first landing after a push and the plan of that same step just before the push.
struct PushLanding {
  bool seen = false;
  double time = 0;  ///< cycle at which the touch-down was seen [s]
  int foot = -1;    ///< index into the scenario's feet
  Eigen::Vector2d landed = Eigen::Vector2d::Zero();
  Eigen::Vector2d planned = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  double shift = std::numeric_limits<double>::quiet_NaN();  ///< |landed − planned| [m]
};

/// One hand target while it stays in place: the error at its last cycle and the least error.
struct TargetSpan {
  double from = 0;  ///< first cycle with this target [s]
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double error_at_end = 0, min_error = std::numeric_limits<double>::infinity(), min_error_time = 0;
};

/// |mean of the last `window_cycles` samples − the first sample| (NaN without samples): a walk that sways
/// around a place does not count, a walk away from it does.
double windowDrift(const std::vector<Eigen::Vector2d>& xy, double window_cycles) {
  if (xy.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t window = std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(window_cycles)), 1, xy.size());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t i = xy.size() - window; i < xy.size(); ++i) mean += xy[i];
  return (mean / static_cast<double>(window) - xy.front()).norm();
}

double tiltOf(const Eigen::Matrix3d& R) { return std::acos(std::clamp(R(2, 2), -1.0, 1.0)); }

}  // namespace

RunSummary runScenario(const Scenario& sc, const RunOptions& opt) {
  const EngineKind engine_kind = opt.engine.value_or(sc.engine);
  const double duration = opt.duration.value_or(sc.duration);
  const double period = opt.control_period.value_or(sc.control_period);
  const double h = sc.sim_step;
  if (std::abs(period / h - std::round(period / h)) > 1e-9 || period < h)
    throw std::invalid_argument("control period " + std::to_string(period) + " s is not a whole multiple of the step " +
                                std::to_string(h) + " s");
  const fs::path out = opt.out_dir.empty() ? fs::path("out") / sc.name : fs::path(opt.out_dir);
  fs::create_directories(out);

  spdlog::info("scenario {} ({}): hierarchy {}, engine {}, {} s, control period {} ms", sc.name, sc.file, sc.hierarchy,
               toString(engine_kind), duration, period * 1e3);
  core::Controller controller(sc.hierarchy);
  const auto& robot = controller.component<core::RobotModel>(sc.robot);
  const Model& model = robot.model();
  Data data(model);

  // Frames used by the outputs, checked before anything runs.
  auto frameOrFail = [&](const std::string& f, const char* what) {
    if (!model.hasFrame(f)) throw ScenarioError(sc.file + ": <outputs>: " + what + " '" + f + "' is not a frame of " + model.name);
    return model.frameId(f);
  };
  std::vector<FrameIndex> feet;
  for (const auto& f : sc.outputs.feet) feet.push_back(frameOrFail(f, "foot"));
  const FrameIndex hand = frameOrFail(sc.outputs.hand_frame, "hand");
  const FrameIndex torso = frameOrFail(sc.outputs.torso_frame, "torso");
  for (const auto& p : sc.pushes) frameOrFail(p.body, "push body");
  std::string target_object, target_param;
  if (!sc.outputs.target.empty()) {
    target_object = sc.outputs.target.substr(0, sc.outputs.target.find('.'));
    target_param = sc.outputs.target.substr(sc.outputs.target.find('.') + 1);
    try {
      (void)targetOf(controller, target_object, target_param);
    } catch (const std::exception& e) {
      throw ScenarioError(sc.file + ": <outputs target=\"" + sc.outputs.target + "\">: " + e.what());
    }
  }
  const auto soles = detail::readSoles(robot.descriptionFile(), sc.outputs.feet);

  // Initial state: the robot's (description default) or a named posture.
  core::RobotState state = controller.initialState();
  if (!sc.posture.empty()) {
    bool found = false;
    std::string names;
    for (const auto& p : robot.postures()) {
      names += " " + p.name;
      if (p.name == sc.posture) {
        state.q = p.q;
        found = true;
      }
    }
    if (!found) throw ScenarioError(sc.file + ": <initial posture=\"" + sc.posture + "\">: unknown posture; the description has:" + names);
    state.v.setZero(model.nv);
  }

  EngineSetup setup;
  setup.urdf = model.source;
  setup.model = &model;
  setup.feet = sc.outputs.feet;
  setup.step = h;
  setup.perturbation = opt.perturbation;
  if (opt.perturbation.any())
    spdlog::info("perturbed: mass ±{:.3g}, CoM ±{:.3g} m, friction {}, q noise {:.3g}, v noise {:.3g}, latency {} periods, seed {}",
                 opt.perturbation.mass, opt.perturbation.com,
                 opt.perturbation.friction ? std::to_string(*opt.perturbation.friction) : std::string("(engine's)"),
                 opt.perturbation.q_noise, opt.perturbation.v_noise, opt.perturbation.latency, opt.perturbation.seed);
  std::unique_ptr<Engine> engine = engine_kind == EngineKind::Ode ? makeOdeEngine(setup) : makeIdealEngine(setup);
  for (const auto& p : sc.pushes) engine->addPush(p);
  for (const auto& o : sc.obstacles) engine->addObstacle(o);
  engine->reset(state.q, state.v);
  std::vector<geometry::Shape> obstacle_shapes;
  for (const auto& o : sc.obstacles) obstacle_shapes.push_back(toShape(o));
  std::vector<SimGeometry> robot_geometry;

  std::ofstream dump;
  if (opt.dump_problems) {
    dump.open(out / "problems.lexls");
    controller.setProblemDump(&dump);
  }

  const long cycles = std::lround(duration / period);
  const int nj = model.nj;
  const auto levels = controller.levels();
  Eigen::VectorXd qdd = Eigen::VectorXd::Zero(model.nv), tau = Eigen::VectorXd::Zero(nj);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> log_file(std::fopen((out / "log.csv").c_str(), "w"), &std::fclose);
  if (!log_file) throw std::runtime_error("cannot write " + (out / "log.csv").string());
  std::FILE* log = log_file.get();

  std::vector<int> signal_sizes;  // <outputs signals>: columns per signal
  // Header.
  {
    std::ostringstream hd;
    hd << "time";
    const char* base_q[] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
    const char* base_v[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    for (auto* b : base_q) hd << ",q_base_" << b;
    for (const auto& j : model.joints) hd << ",q_" << j.name;
    for (auto* b : base_v) hd << ",v_base_" << b;
    for (const auto& j : model.joints) hd << ",v_" << j.name;
    const char* base_a[] = {"ax", "ay", "az", "dwx", "dwy", "dwz"};  // p̈ and ω̇
    for (auto* b : base_a) hd << ",qdd_base_" << b;
    for (const auto& j : model.joints) hd << ",qdd_" << j.name;
    for (const auto& j : model.joints) hd << ",tau_" << j.name;
    hd << ",com_x,com_y,com_z,comv_x,comv_y,comv_z,cop_x,cop_y,plan_cop_x,plan_cop_y";
    for (const auto& f : sc.outputs.feet) hd << "," << f << "_x," << f << "_y," << f << "_z," << f << "_yaw," << f << "_contact";
    hd << ",support_x,support_y,hand_x,hand_y,hand_z,target_x,target_y,target_z,hand_error,torso_tilt";
    hd << ",status,solver_status,iterations";
    if (!sc.obstacles.empty()) hd << ",obstacle_distance";
    for (const auto& l : levels) hd << ",viol_" << l.name;
    for (const auto& f : sc.outputs.feet) hd << "," << f << "_roll," << f << "_pitch," << f << "_fz," << f << "_cop_x," << f << "_cop_y";
    hd << ",ms_model,ms_assembly,ms_solve,ms_post,ms_total,ms_sim";
    for (const auto& name : sc.outputs.signals) {
      int n = 0;
      try {
        n = static_cast<int>(controller.signal(name).size());
      } catch (const std::exception& e) {
        throw ScenarioError(sc.file + ": <outputs signals>: '" + name + "': " + e.what());
      }
      for (int i = 0; i < n; ++i) hd << "," << name << "_" << i;
      signal_sizes.push_back(n);
    }
    hd << "\n";
    std::fputs(hd.str().c_str(), log);
  }
  // Optional controller vectors: a signal or an output of that name (0: absent, 1: signal, 2: output).
  auto optionalSignal = [&](const std::string& name) -> int {
    if (name.empty()) return 0;
    try {
      (void)controller.signal(name);
      return 1;
    } catch (const std::exception&) {
    }
    try {
      (void)controller.output(name);
      return 2;
    } catch (const std::exception& e) {
      spdlog::warn("'{}' named in <outputs> is neither a signal nor an output of the controller ({}); not logged", name, e.what());
      return 0;
    }
  };
  auto readNamed = [&](const std::string& name, int kind) {
    return kind == 1 ? controller.signal(name) : controller.output(name);
  };

  RunSummary sum;
  std::vector<double> cycle_ms, solve_ms, model_ms, assembly_ms, post_ms;
  double slowest_ms = -1.0;
  std::vector<int> iterations;
  cycle_ms.reserve(static_cast<std::size_t>(cycles));
  for (auto* v : {&solve_ms, &model_ms, &assembly_ms, &post_ms}) v->reserve(static_cast<std::size_t>(cycles));
  iterations.reserve(static_cast<std::size_t>(cycles));
  std::size_t next_set = 0;
  double last_target_change = 0.0;
  std::vector<TargetSpan> targets;
  std::vector<Eigen::Vector2d> base_xy, com_xy;  // floating-base origin and CoM per cycle (*_drift_m)
  base_xy.reserve(static_cast<std::size_t>(cycles));
  com_xy.reserve(static_cast<std::size_t>(cycles));
  Eigen::Vector3d target = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  std::vector<double> air_time(feet.size(), 0.0);
  std::vector<bool> was_in_contact(feet.size(), true), contact(feet.size(), false);
  std::vector<std::array<double, 4>> footsteps;  // x, y, yaw, foot index
  long cop_cycles = 0, cop_inside = 0;
  long status_count[3] = {0, 0, 0};
  long solver_count[4] = {0, 0, 0, 0};  // per hqp::SolveStatus
  long held_cycles = 0;                 // Solved with rows held by the anti-cycling rule
  std::vector<long> violated_cycles(levels.size(), 0);  // per level: cycles with ‖v_k‖² > kViolationTolerance
  int have_plan_cop = 0, have_footsteps = 0, have_plan = 0;
  bool checked_signals = false, checked_tau = false;
  // Planned footsteps (signal of x, y pairs, the first pair the next touch-down): written to
  // footsteps_plan.csv whenever they change; the plan at each push is compared with the next landing.
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> plan_file(nullptr, &std::fclose);
  std::FILE* plan_log = nullptr;
  Eigen::VectorXd last_plan;
  // Landing shift of each push (docs/sim.md): the plan of the last cycle before the push (t < push time),
  // as (x, y, foot) triples (foot: index into `feet`; -1 = unknown, then the first pair is the next
  // landing whatever the foot), and the first landing seen later than one control period after the push.
  std::vector<std::array<double, 3>> plan_now, plan_before;  // this cycle's and the previous cycle's
  plan_now.reserve(16);
  plan_before.reserve(16);
  std::vector<std::vector<std::array<double, 3>>> plan_at_push(sc.pushes.size());
  std::vector<bool> plan_taken(sc.pushes.size(), false);
  std::vector<PushLanding> landings(sc.pushes.size());
  std::vector<int> plan_foot;  // plan foot index -> index into feet
  for (const auto& f : sc.outputs.plan_feet)
    plan_foot.push_back(static_cast<int>(std::find(sc.outputs.feet.begin(), sc.outputs.feet.end(), f) - sc.outputs.feet.begin()));
  std::size_t next_push = 0;
  Eigen::Vector2d feet_start = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> last_contact(feet.size(), Eigen::Vector2d::Zero());
  std::vector<Eigen::Vector2d> corners, hull;
  // Recovery from the last push (the one that starts last): the support is both soles where each last stood.
  std::optional<detail::RecoveryMonitor> recovery;
  if (!sc.pushes.empty()) {
    const Push& last = sc.pushes.back();
    recovery.emplace(last.time, last.time + last.duration, sc.outputs.recovery_window, sc.outputs.recovery_speed_margin,
                     sc.outputs.recovery_capture_margin);
  }
  std::vector<std::vector<Eigen::Vector2d>> stood(feet.size());  // per foot: sole corners where it last stood
  std::vector<Eigen::Vector2d> stood_corners, stood_hull;
  detail::Sensing sensing(opt.perturbation);
  detail::CommandDelay delay(opt.perturbation.latency);
  detail::SensingFaults sensing_faults(opt.faults, model, opt.perturbation.seed);
  const bool noisy = opt.perturbation.q_noise > 0 || opt.perturbation.v_noise > 0;
  const bool altered = noisy || sensing_faults.any();  // the controller reads `measured`, not the state
  bool have_tau = false;
  core::RobotState measured = state;
  const auto wall_start = Clock::now();
  auto second_start = wall_start;
  double second_solve = 0, second_solve_max = 0;
  int second_iter_max = 0;
  long second_cycles = 0;

  long k = 0;
  for (; k < cycles; ++k) {
    const double t = static_cast<double>(k) * period;
    while (next_set < sc.timeline.size() && sc.timeline[next_set].time <= t + 1e-9) {
      applyTimelineEntry(controller, sc, sc.timeline[next_set]);
      if (sc.timeline[next_set].object == target_object) last_target_change = t;
      ++next_set;
    }
    engine->state(state.q, state.v);
    double obstacle_distance = std::numeric_limits<double>::infinity();
    if (!sc.obstacles.empty()) {
      // Measured on the simulated geometry at the state this cycle's command is computed for.
      engine->robotGeometry(robot_geometry);
      std::string link;
      obstacle_distance = robotObstacleDistance(robot_geometry, obstacle_shapes, link);
      if (obstacle_distance < sum.min_obstacle_distance) {
        sum.min_obstacle_distance = obstacle_distance;
        sum.min_obstacle_distance_time = t;
        sum.min_obstacle_distance_link = link;
      }
    }
    if (noisy) {
      sensing.read(state.q, state.v, model.nq != model.nv, measured.q, measured.v);
    } else if (altered) {
      measured.q = state.q;
      measured.v = state.v;
    }
    if (sensing_faults.any())
      sensing_faults.apply(t, measured.q, measured.v, [t](const SensingFault& f, const std::string& joint, bool starts) {
        spdlog::warn("t = {:.3f} s: injected fault {} on joint {} {}", t, toString(f.kind), joint, starts ? "starts" : "ends");
      });
    const core::CycleResult& r = controller.update(altered ? measured : state, t);
    if (!checked_signals) {
      have_plan_cop = optionalSignal(sc.outputs.planned_cop);
      have_footsteps = optionalSignal(sc.outputs.footsteps);
      have_plan = optionalSignal(sc.outputs.footstep_plan);
      if (have_footsteps || have_plan) {
        plan_file.reset(std::fopen((out / "footsteps_plan.csv").c_str(), "w"));
        plan_log = plan_file.get();
      }
      checked_signals = true;
    }
    qdd = controller.value(sc.acceleration);
    // The ode engine is driven by τ; on the ideal engine τ is logged and checked against the limits only.
    if (!checked_tau) {
      try {
        (void)controller.output(sc.torque_output);
        have_tau = true;
      } catch (const std::exception& e) {
        if (engine_kind == EngineKind::Ode)
          throw ScenarioError(sc.file + ": <controller torque_output=\"" + sc.torque_output +
                              "\">: the ode engine needs the joint torques from the controller: " + e.what());
      }
      checked_tau = true;
    }
    if (have_tau) tau = controller.output(sc.torque_output);
    const bool finite_command = qdd.allFinite() && tau.allFinite();
    if (!finite_command) ++sum.non_finite_commands;
    for (int j = 0; j < nj; ++j)
      if (const double limit = model.joints[static_cast<std::size_t>(j)].effort_limit; limit > 0 && std::isfinite(limit))
        sum.max_torque_ratio = std::max(sum.max_torque_ratio, std::abs(tau[j]) / limit);
    if (r.over_budget) {
      ++sum.over_budget_cycles;
      spdlog::warn("t = {:.3f} s: the cycle took {:.3f} ms, over its cycle budget; command {}", t, r.timing.total * 1e3,
                   core::toString(r.status));
    }
    ++status_count[static_cast<int>(r.status)];
    ++solver_count[static_cast<int>(r.solver_status)];
    if (r.held_wrong_sign > 0) ++held_cycles;
    // Every cycle the solver did not finish is reported with its reason (a cap is a guard, not an exit).
    if (r.solver_status != hqp::SolveStatus::Solved)
      spdlog::warn("t = {:.3f} s: {} after {} iterations, command {}: {}", t, hqp::toString(r.solver_status),
                   r.iterations, core::toString(r.status), r.message);

    // Measurements at this cycle's state.
    jacobianCenterOfMass(model, data, state.q);
    const Eigen::Vector3d com = data.com;
    const Eigen::Vector3d comv = data.com_jacobian * state.v;
    forwardKinematics(model, data, state.q);
    for (auto f : feet) updateFramePlacement(model, data, f);
    updateFramePlacement(model, data, hand);
    updateFramePlacement(model, data, torso);
    const Eigen::Vector3d hand_pos = data.frame_translation[hand];
    if (!target_object.empty()) target = targetOf(controller, target_object, target_param);
    const double hand_error = target_object.empty() ? std::numeric_limits<double>::quiet_NaN() : (hand_pos - target).norm();
    const double tilt = tiltOf(data.frame_translation.empty() ? Eigen::Matrix3d::Identity() : data.frame_rotation[torso]);
    // A copy: the log row is written after the engine advanced, and must show the contacts of this state.
    contact = engine->feetInContact();
    Eigen::Vector2d cop;
    const bool have_cop = engine_kind == EngineKind::Ode ? engine->measuredCop(cop)
                                                         : groundReactionCop(model, data, state.q, state.v, qdd, cop);
    if (!have_cop) cop.setConstant(std::numeric_limits<double>::quiet_NaN());
    Eigen::Vector2d plan_cop = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    if (have_plan_cop) {
      auto s = readNamed(sc.outputs.planned_cop, have_plan_cop);
      if (s.size() >= 2) plan_cop = s.head<2>();
    }

    if (have_footsteps || have_plan) {
      const auto plan = have_plan ? readNamed(sc.outputs.footstep_plan, have_plan) : readNamed(sc.outputs.footsteps, have_footsteps);
      if (plan_log && (plan.size() != last_plan.size() || plan != last_plan)) {
        std::fprintf(plan_log, "%.6f", t);
        for (int i = 0; i < plan.size(); ++i) std::fprintf(plan_log, ",%.9g", plan[i]);
        std::fputc('\n', plan_log);
        last_plan = plan;
      }
    }
    plan_before.swap(plan_now);
    plan_now.clear();
    if (have_plan) {
      const auto plan = readNamed(sc.outputs.footstep_plan, have_plan);
      for (int i = 0; i + 2 < plan.size(); i += 3) {
        const long f = std::lround(plan[i + 2]);
        const int foot = f >= 0 && f < static_cast<long>(plan_foot.size()) ? plan_foot[static_cast<std::size_t>(f)] : -1;
        if (std::isfinite(plan[i]) && std::isfinite(plan[i + 1])) plan_now.push_back({plan[i], plan[i + 1], static_cast<double>(foot)});
      }
    } else if (have_footsteps) {
      const auto plan = readNamed(sc.outputs.footsteps, have_footsteps);
      if (plan.size() >= 2) plan_now.push_back({plan[0], plan[1], -1.0});
    }
    // The push is applied during the period that starts at the first cycle with t >= its time; the plan
    // "just before the push" is the one of the last cycle with t < its time (this cycle's, for a push at 0).
    while (next_push < sc.pushes.size() && sc.pushes[next_push].time <= t + 1e-9) {
      plan_at_push[next_push] = k > 0 ? plan_before : plan_now;
      plan_taken[next_push] = true;
      ++next_push;
    }

    // Support polygon of the feet in contact; steps = touch-downs after a flight.
    corners.clear();
    Eigen::Vector2d support = Eigen::Vector2d::Zero();
    int in_contact = 0;
    bool touchdown = false;
    for (std::size_t i = 0; i < feet.size(); ++i) {
      const Eigen::Matrix3d& R = data.frame_rotation[feet[i]];
      const Eigen::Vector3d& p = data.frame_translation[feet[i]];
      if (k > 0 && contact[i]) {
        if (!was_in_contact[i] && air_time[i] >= kStepMinAirTime) {
          ++sum.steps_taken;
          touchdown = true;
          footsteps.push_back({p.x(), p.y(), std::atan2(R(1, 0), R(0, 0)), static_cast<double>(i)});
          // First landing after a push: how far from where the plan at the push put it. The contact
          // flags seen at t are those at the end of the period before, and the push is applied in the
          // period that starts at the first cycle with t >= its time, so a touch-down seen at t happened
          // during (t - T, t]. One that happens in the push's own period cannot have been adapted (and
          // the plan at the push already treats that foot as landed): the first landing counted is seen
          // later than one period after the push.
          for (std::size_t j = 0; j < sc.pushes.size(); ++j) {
            PushLanding& L = landings[j];
            if (!plan_taken[j] || L.seen || sc.pushes[j].time + period >= t - 1e-9) continue;
            L.seen = true;
            L.time = t;
            L.foot = static_cast<int>(i);
            L.landed = p.head<2>();
            for (const auto& step : plan_at_push[j])
              if (step[2] < 0 || static_cast<std::size_t>(step[2]) == i) {
                L.planned = Eigen::Vector2d(step[0], step[1]);
                break;
              }
            L.shift = (L.landed - L.planned).norm();  // NaN when the plan had no step of this foot
          }
        }
        air_time[i] = 0;
      } else if (k > 0) {
        air_time[i] += period;
      }
      if (k > 0) was_in_contact[i] = contact[i];
      if (k == 0 || contact[i]) {
        last_contact[i] = p.head<2>();
        support += p.head<2>();
        ++in_contact;
        stood[i].clear();
        if (soles[i].known)
          for (double x : {soles[i].x_min, soles[i].x_max})
            for (double y : {soles[i].y_min, soles[i].y_max}) {
              corners.push_back((p + R * Eigen::Vector3d(x, y, 0)).head<2>());
              stood[i].push_back(corners.back());
            }
      }
    }
    base_xy.push_back(state.q.head<2>());
    com_xy.push_back(com.head<2>());
    if (k == 0) {
      for (const auto& c : last_contact) feet_start += c;
      feet_start /= static_cast<double>(feet.size());
    }
    if (in_contact) support /= in_contact;
    else support.setConstant(std::numeric_limits<double>::quiet_NaN());
    const Eigen::Vector2d cop_for_support = have_cop ? cop : plan_cop;
    if (k > 0 && cop_for_support.allFinite() && !corners.empty()) {
      detail::convexHull(corners, hull);
      ++cop_cycles;
      if (detail::insideConvex(hull, cop_for_support, kCopMargin)) ++cop_inside;
    }
    if (recovery) {
      stood_hull.clear();  // the support counts only from the push on
      if (t >= recovery->report().push_time) {
        stood_corners.clear();
        for (const auto& c : stood) stood_corners.insert(stood_corners.end(), c.begin(), c.end());
        if (!stood_corners.empty()) detail::convexHull(stood_corners, stood_hull);
      }
      const double omega = std::sqrt(9.81 / std::max(com.z(), 1e-3));
      recovery->cycle(t, com.head<2>() + comv.head<2>() / omega, comv.head<2>().norm(), stood_hull, touchdown,
                      r.timing.total * 1e3);
    }
    if (!target_object.empty()) {
      if (targets.empty() || targets.back().target != target) {
        targets.emplace_back();
        targets.back().from = t;
        targets.back().target = target;
      }
      TargetSpan& span = targets.back();
      span.error_at_end = hand_error;
      if (hand_error < span.min_error) {
        span.min_error = hand_error;
        span.min_error_time = t;
      }
      sum.final_hand_error = hand_error;
      if (t - last_target_change >= sc.outputs.settle_time && t >= sc.outputs.settle_time)
        sum.max_hand_error_after_settle = std::max(sum.max_hand_error_after_settle, hand_error);
    }

    // Advance the engine over one control period with the command held (the one computed `latency`
    // periods ago when the run is perturbed so).
    delay.apply(qdd, tau);
    const auto sim_start = Clock::now();
    bool diverged = false;
    if (!finite_command) {
      // Never handed to the engine: the run stops after this cycle's row (stride-sim exits non-zero).
      sum.stop_reason = "non_finite_command";
      spdlog::error("t = {:.3f} s: the controller's command is not finite (status {}: {}); stopping", t,
                    core::toString(r.status), r.message);
    } else {
      try {
        engine->advance(qdd, tau, period);
      } catch (const std::exception& e) {
        spdlog::error("t = {:.3f} s: the simulation diverged: {}", t, e.what());
        diverged = true;
      }
    }
    const double ms_sim = std::chrono::duration<double, std::milli>(Clock::now() - sim_start).count();

    // Log row.
    std::fprintf(log, "%.6f", t);
    for (int i = 0; i < model.nq; ++i) std::fprintf(log, ",%.9g", state.q[i]);
    for (int i = 0; i < model.nv; ++i) std::fprintf(log, ",%.9g", state.v[i]);
    for (int i = 0; i < model.nv; ++i) std::fprintf(log, ",%.9g", qdd[i]);
    for (int i = 0; i < nj; ++i) std::fprintf(log, ",%.9g", tau[i]);
    std::fprintf(log, ",%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", com.x(), com.y(), com.z(), comv.x(), comv.y(),
                 comv.z(), cop.x(), cop.y(), plan_cop.x(), plan_cop.y());
    for (std::size_t i = 0; i < feet.size(); ++i) {
      const Eigen::Matrix3d& R = data.frame_rotation[feet[i]];
      const Eigen::Vector3d& p = data.frame_translation[feet[i]];
      std::fprintf(log, ",%.9g,%.9g,%.9g,%.9g,%d", p.x(), p.y(), p.z(), std::atan2(R(1, 0), R(0, 0)),
                   k == 0 ? 1 : static_cast<int>(contact[i]));
    }
    std::fprintf(log, ",%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g", support.x(), support.y(), hand_pos.x(),
                 hand_pos.y(), hand_pos.z(), target.x(), target.y(), target.z(), hand_error, tilt);
    std::fprintf(log, ",%s,%s,%d", core::toString(r.status), hqp::toString(r.solver_status), r.iterations);
    if (!sc.obstacles.empty()) std::fprintf(log, ",%.9g", obstacle_distance);
    const int solver_levels = controller.hierarchy().levelCount();
    for (int l = 0; l < static_cast<int>(levels.size()); ++l) {
      const double viol = l < solver_levels ? controller.solver().violationNormSq(l) : 0.0;
      std::fprintf(log, ",%.9g", viol);
      if (viol > kViolationTolerance) ++violated_cycles[static_cast<std::size_t>(l)];
    }
    // Sole tilt (R = Rz(yaw) Ry(pitch) Rx(roll)) and the measured wrench of each foot (NaN when not measured).
    for (std::size_t i = 0; i < feet.size(); ++i) {
      const Eigen::Matrix3d& R = data.frame_rotation[feet[i]];
      Eigen::Vector3d force;
      Eigen::Vector2d foot_cop;
      if (!engine->measuredFootWrench(i, force, foot_cop)) {
        force.setConstant(std::numeric_limits<double>::quiet_NaN());
        foot_cop.setConstant(std::numeric_limits<double>::quiet_NaN());
      }
      std::fprintf(log, ",%.9g,%.9g,%.9g,%.9g,%.9g", std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
                   force.z(), foot_cop.x(), foot_cop.y());
    }
    std::fprintf(log, ",%.6f,%.6f,%.6f,%.6f,%.6f,%.6f", r.timing.model * 1e3, r.timing.assembly * 1e3,
                 r.timing.solve * 1e3, r.timing.post * 1e3, r.timing.total * 1e3, ms_sim);
    for (std::size_t i = 0; i < sc.outputs.signals.size(); ++i) {
      const auto value = controller.signal(sc.outputs.signals[i]);
      for (int j = 0; j < signal_sizes[i]; ++j) std::fprintf(log, ",%.9g", j < value.size() ? value[j] : std::nan(""));
    }
    std::fputc('\n', log);

    if (r.timing.total * 1e3 > slowest_ms) {
      slowest_ms = r.timing.total * 1e3;
      sum.slowest_cycle = r.index;
      sum.slowest_cycle_time = r.time;
      sum.slowest_cycle_iterations = r.iterations;
      sum.slowest_cycle_solver_status = hqp::toString(r.solver_status);
    }
    cycle_ms.push_back(r.timing.total * 1e3);
    solve_ms.push_back(r.timing.solve * 1e3);
    model_ms.push_back(r.timing.model * 1e3);
    assembly_ms.push_back(r.timing.assembly * 1e3);
    post_ms.push_back(r.timing.post * 1e3);
    iterations.push_back(r.iterations);
    second_solve += r.timing.solve * 1e3;
    second_solve_max = std::max(second_solve_max, r.timing.solve * 1e3);
    second_iter_max = std::max(second_iter_max, r.iterations);
    ++second_cycles;

    // Fall: CoM low, torso tilted, a non-foot body on the ground, or a diverged simulation.
    if (!sum.stop_reason.empty()) {
      ++k;
      break;
    }
    const char* reason = nullptr;
    if (diverged) reason = "diverged";
    else if (com.z() < kFallComHeight) reason = "com_low";
    else if (tilt > kFallTilt) reason = "torso_tilt";
    else if (engine->nonFootContact()) reason = "non_foot_contact";
    if (reason) {
      sum.fell = true;
      sum.fall_reason = reason;
      sum.fall_time = t;
      if (std::string(reason) == "non_foot_contact") sum.fall_link = engine->nonFootContactLink();
      spdlog::warn("t = {:.3f} s: the robot fell ({}{}); stopping", t, reason,
                   sum.fall_link.empty() ? "" : ": " + sum.fall_link);
      ++k;
      break;
    }

    const double t_next = static_cast<double>(k + 1) * period;
    if (std::floor(t_next + 1e-9) > std::floor(t + 1e-9)) {
      const double wall = std::chrono::duration<double>(Clock::now() - second_start).count();
      spdlog::info("t = {:5.1f} s  real-time factor {:.2f}  solve mean {:.3f} ms max {:.3f} ms  iterations max {}  "
                   "solved/degraded/fallback {}/{}/{}",
                   t_next, second_cycles * period / std::max(wall, 1e-9), second_solve / std::max<long>(second_cycles, 1),
                   second_solve_max, second_iter_max, status_count[0], status_count[1], status_count[2]);
      second_start = Clock::now();
      second_solve = second_solve_max = 0;
      second_iter_max = 0;
      second_cycles = 0;
    }
  }
  log_file.reset();
  plan_file.reset();
  controller.setProblemDump(nullptr);
  const double wall_total = std::chrono::duration<double>(Clock::now() - wall_start).count();

  // Drift: the mid-point of the feet where each last stood (a foot in the air counts where it took off),
  // so it does not depend on the phase the run ends in.
  Eigen::Vector2d feet_end = Eigen::Vector2d::Zero();
  for (const auto& c : last_contact) feet_end += c;
  feet_end /= static_cast<double>(std::max<std::size_t>(feet.size(), 1));
  // Base and CoM drift: the start against the mean over the last drift_window of the run.
  const double base_drift = windowDrift(base_xy, sc.outputs.drift_window / period);
  const double com_drift = windowDrift(com_xy, sc.outputs.drift_window / period);
  sum.cycles = k;
  sum.simulated_time = static_cast<double>(k) * period;
  sum.cycle_ms = stats(cycle_ms);
  sum.solve_ms = stats(solve_ms);
  sum.model_ms = stats(model_ms);
  sum.assembly_ms = stats(assembly_ms);
  sum.post_ms = stats(post_ms);
  sum.iterations_max = iterations.empty() ? 0 : *std::max_element(iterations.begin(), iterations.end());
  sum.iterations_mean = iterations.empty() ? 0 : std::accumulate(iterations.begin(), iterations.end(), 0.0) / static_cast<double>(iterations.size());
  if (cop_cycles > 0) sum.cop_inside_support_ratio = static_cast<double>(cop_inside) / static_cast<double>(cop_cycles);
  sum.out_dir = out.string();
  double last_pulse_end = -std::numeric_limits<double>::infinity();
  for (const auto& p : sc.pushes) last_pulse_end = std::max(last_pulse_end, p.time + p.duration);
  sum.survived = !sum.fell && (!recovery || (sum.simulated_time >= last_pulse_end + kSurvivalAfterPush - 1e-9 &&
                                             recovery->report().settled));

  // summary.json
  {
    std::ofstream js(out / "summary.json");
    auto num = [](double x) { return json(x); };
    js << "{\n";
    js << "  \"scenario\": " << jsonString(sc.name) << ",\n  \"scenario_file\": " << jsonString(sc.file) << ",\n";
    js << "  \"hierarchy\": " << jsonString(sc.hierarchy) << ",\n  \"engine\": " << jsonString(toString(engine_kind)) << ",\n";
    js << "  \"control_period_s\": " << num(period) << ",\n  \"sim_step_s\": " << num(h) << ",\n";
    js << "  \"duration_s\": " << num(duration) << ",\n  \"simulated_s\": " << num(sum.simulated_time) << ",\n";
    js << "  \"cycles\": " << sum.cycles << ",\n";
    js << "  \"stop_reason\": " << (sum.stop_reason.empty() ? "null" : jsonString(sum.stop_reason)) << ",\n";
    js << "  \"faults\": [";
    for (std::size_t i = 0; i < opt.faults.size(); ++i) {
      const SensingFault& f = opt.faults[i];
      js << (i ? ", " : "") << "{\"kind\": " << jsonString(toString(f.kind)) << ", \"time_s\": " << num(f.time)
         << ", \"duration_s\": " << num(f.duration) << ", \"joint\": " << jsonString(f.joint) << "}";
    }
    js << "],\n";
    js << "  \"over_budget_cycles\": " << sum.over_budget_cycles << ",\n";
    js << "  \"command\": {\"non_finite_cycles\": " << sum.non_finite_commands
       << ", \"max_torque_ratio\": " << num(sum.max_torque_ratio) << "},\n";
    js << "  \"fell\": " << (sum.fell ? "true" : "false") << ",\n";
    js << "  \"fall_reason\": " << (sum.fell ? jsonString(sum.fall_reason) : "null") << ",\n";
    js << "  \"fall_time_s\": " << (sum.fell ? num(sum.fall_time) : "null") << ",\n";
    js << "  \"fall_link\": " << (sum.fall_link.empty() ? "null" : jsonString(sum.fall_link)) << ",\n";
    js << "  \"fall_definition\": \"CoM below 0.5 m, torso tilt above 30 deg, a non-foot body touching the ground, or a diverged simulation\",\n";
    js << "  \"survived\": " << (sum.survived ? "true" : "false") << ",\n";
    js << "  \"survival_definition\": " << jsonString(survivalDefinition(sc.outputs)) << ",\n";
    js << "  \"recovery\": " << (recovery ? recoveryJson(recovery->report()) : "null") << ",\n";
    js << "  \"perturbation\": " << perturbationJson(opt.perturbation) << ",\n";
    js << "  \"final_hand_error_m\": " << (sum.final_hand_error >= 0 ? num(sum.final_hand_error) : "null") << ",\n";
    js << "  \"max_hand_error_after_settle_m\": "
       << (sum.max_hand_error_after_settle >= 0 ? num(sum.max_hand_error_after_settle) : "null") << ",\n";
    js << "  \"settle_time_s\": " << num(sc.outputs.settle_time) << ",\n";
    js << "  \"targets\": [";
    for (std::size_t i = 0; i < targets.size(); ++i)
      js << (i ? ", " : "") << "{\"from_s\": " << num(targets[i].from) << ", \"target\": " << json(targets[i].target)
         << ", \"error_at_end_m\": " << num(targets[i].error_at_end) << ", \"min_error_m\": " << num(targets[i].min_error)
         << ", \"min_error_at_s\": " << num(targets[i].min_error_time) << "}";
    js << "],\n";
    js << "  \"steps_taken\": " << sum.steps_taken << ",\n";
    js << "  \"feet_drift_m\": " << num((feet_end - feet_start).norm()) << ",\n";
    js << "  \"base_drift_m\": " << num(base_drift) << ",\n  \"com_drift_m\": " << num(com_drift)
     << ",\n  \"drift_window_s\": " << num(sc.outputs.drift_window) << ",\n";
    js << "  \"footsteps\": [";
    for (std::size_t i = 0; i < footsteps.size(); ++i)
      js << (i ? ", " : "") << "{\"foot\": " << jsonString(sc.outputs.feet[static_cast<std::size_t>(footsteps[i][3])])
         << ", \"x\": " << num(footsteps[i][0]) << ", \"y\": " << num(footsteps[i][1]) << ", \"yaw\": " << num(footsteps[i][2]) << "}";
    js << "],\n  \"soles\": [";
    for (std::size_t i = 0; i < soles.size(); ++i)
      js << (i ? ", " : "") << "{\"frame\": " << jsonString(soles[i].frame) << ", \"x_min\": " << num(soles[i].x_min)
         << ", \"x_max\": " << num(soles[i].x_max) << ", \"y_min\": " << num(soles[i].y_min) << ", \"y_max\": " << num(soles[i].y_max) << "}";
    js << "],\n  \"pushes\": [";
    const auto reports = engine->pushReports();
    for (std::size_t i = 0; i < reports.size(); ++i) {
      js << (i ? ", " : "") << "{\"time_s\": " << num(reports[i].push.time) << ", \"body\": " << jsonString(reports[i].push.body)
         << ", \"impulse_Ns\": " << json(reports[i].push.impulse) << ", \"duration_s\": " << num(reports[i].push.duration)
         << ", \"delivered_Ns\": " << json(reports[i].delivered) << ", \"complete\": " << (reports[i].done ? "true" : "false")
         << ", \"landing_shift_m\": " << (i < landings.size() ? json(landings[i].shift) : "null");
      if (i < landings.size() && landings[i].seen)
        js << ", \"landing\": {\"foot\": " << jsonString(sc.outputs.feet[static_cast<std::size_t>(landings[i].foot)])
           << ", \"seen_at_s\": " << num(landings[i].time) << ", \"landed\": [" << num(landings[i].landed.x()) << ", "
           << num(landings[i].landed.y()) << "], \"planned_before_push\": [" << num(landings[i].planned.x()) << ", "
           << num(landings[i].planned.y()) << "]}";
      js << "}";
    }
    js << "],\n";
    js << "  \"cycle_ms\": " << json(sum.cycle_ms) << ",\n  \"solve_ms\": " << json(sum.solve_ms) << ",\n";
    js << "  \"phases_ms\": {\"model\": " << json(sum.model_ms) << ", \"assembly\": " << json(sum.assembly_ms)
       << ", \"solve\": " << json(sum.solve_ms) << ", \"post\": " << json(sum.post_ms) << "},\n";
    js << "  \"slowest_cycle\": {\"index\": " << sum.slowest_cycle << ", \"time_s\": " << num(sum.slowest_cycle_time)
       << ", \"ms\": " << num(sum.cycle_ms.max) << ", \"iterations\": " << sum.slowest_cycle_iterations
       << ", \"solver_status\": " << jsonString(sum.slowest_cycle_solver_status) << "},\n";
    js << "  \"iterations\": {\"mean\": " << num(sum.iterations_mean) << ", \"max\": " << sum.iterations_max << "},\n";
    js << "  \"violated_cycles\": {";
    for (std::size_t l = 0; l < levels.size(); ++l)
      js << (l ? ", " : "") << jsonString(levels[l].name) << ": " << violated_cycles[l];
    js << "},\n";
    js << "  \"status\": {\"solved\": " << status_count[0] << ", \"degraded\": " << status_count[1]
       << ", \"fallback\": " << status_count[2] << "},\n";
    js << "  \"solver_status\": {";
    for (int q = 0; q < 4; ++q)
      js << (q ? ", " : "") << jsonString(hqp::toString(static_cast<hqp::SolveStatus>(q))) << ": " << solver_count[q];
    js << "},\n  \"held_wrong_sign_cycles\": " << held_cycles << ",\n";
    js << "  \"cop_inside_support_ratio\": " << (sum.cop_inside_support_ratio >= 0 ? num(sum.cop_inside_support_ratio) : "null") << ",\n";
    if (!sc.obstacles.empty()) {
      js << "  \"min_obstacle_distance_m\": " << num(sum.min_obstacle_distance) << ",\n";
      js << "  \"min_obstacle_distance_time_s\": " << num(sum.min_obstacle_distance_time) << ",\n";
      js << "  \"min_obstacle_distance_link\": " << jsonString(sum.min_obstacle_distance_link) << ",\n";
      js << "  \"obstacle_contacts\": [";
      const auto touched = engine->obstacleContacts();
      for (std::size_t i = 0; i < touched.size(); ++i) js << (i ? ", " : "") << jsonString(touched[i]);
      js << "],\n  \"obstacle_contact_count\": " << touched.size() << ",\n";
      js << "  \"obstacles\": [";
      for (std::size_t i = 0; i < obstacle_shapes.size(); ++i) js << (i ? ", " : "") << obstacleJson(obstacle_shapes[i]);
      js << "],\n";
    } else {
      js << "  \"min_obstacle_distance_m\": null,\n";
    }
    js << "  \"cop_source\": " << jsonString(engine_kind == EngineKind::Ode ? "measured (ODE contact feedback, mean wrench over the control period)" : "ground reaction of the commanded motion (base rows of the dynamics)") << ",\n";
    js << "  \"real_time_factor\": " << num(sum.simulated_time / std::max(wall_total, 1e-9)) << ",\n";
    js << "  \"wall_s\": " << num(wall_total) << ",\n";
    js << "  \"cpu\": " << jsonString(cpuModel()) << "\n}\n";
  }
  spdlog::info("{} cycles, {:.2f} s simulated in {:.2f} s; cycle {:.3f} ms mean, {:.3f} ms p99; solve {:.3f} ms mean; "
               "fell: {}; steps: {}; wrote {}",
               sum.cycles, sum.simulated_time, wall_total, sum.cycle_ms.mean, sum.cycle_ms.p99, sum.solve_ms.mean,
               sum.fell ? sum.fall_reason : "no", sum.steps_taken, out.string());

  // Figures.
  if (opt.plots.value_or(sc.outputs.plots)) {
    const std::string python = !opt.python.empty() ? opt.python : STRIDE_SIM_PYTHON;
    const std::string script = STRIDE_SIM_PLOT_SCRIPT;
    if (python.empty() || script.empty()) {
      spdlog::warn("no Python interpreter with matplotlib was found at build time: no figures (run sim/host/plots/plot_run.py {})", out.string());
    } else {
      const std::string cmd = "\"" + python + "\" \"" + script + "\" \"" + out.string() + "\"";
      if (std::system(cmd.c_str()) != 0) spdlog::warn("the plot script failed: {}", cmd);
    }
  }
  return sum;
}

}  // namespace stride::sim
