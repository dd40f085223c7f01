#include "summary_json.hpp"

#include "fall_detector.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace stride::sim::detail {
namespace {

std::string json(double x) { return jsonNumber(x); }
std::string json(const Eigen::Vector3d& v) {
  std::string s("[");
  s.append(json(v.x())).append(", ").append(json(v.y())).append(", ").append(json(v.z())).append("]");
  return s;
}
std::string json(const Stats& s) {
  return "{\"mean\": " + json(s.mean) + ", \"p50\": " + json(s.p50) + ", \"p99\": " + json(s.p99) + ", \"max\": " + json(s.max) + "}";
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

std::string recoveryJson(const RecoveryReport* r) {
  if (!r) return "null";
  return "{\"push_time_s\": " + json(r->push_time) + ", \"pulse_end_s\": " + json(r->push_end) +
         ", \"settled\": " + (r->settled ? "true" : "false") +
         ", \"settle_time_s\": " + (r->settled ? json(r->settle_time) : "null") +
         ", \"steps_to_recover\": " + std::to_string(r->steps_to_recover) +
         ", \"max_capture_point_error_m\": " + json(r->max_capture_point_error) +
         ", \"speed_band_mps\": " + json(r->speed_band) + ", \"peak_cycle_ms\": " + json(r->peak_cycle_ms) + "}";
}

std::string perturbationJson(const Perturbation& p) {
  return "{\"mass\": " + json(p.mass) + ", \"com_m\": " + json(p.com) +
         ", \"friction\": " + (p.friction ? json(*p.friction) : "null") + ", \"q_noise\": " + json(p.q_noise) +
         ", \"v_noise\": " + json(p.v_noise) + ", \"latency_periods\": " + std::to_string(p.latency) +
         ", \"seed\": " + std::to_string(p.seed) + "}";
}

/// "contact_mismatch": the controller's missing-contact flags (null when none is checked).
void writeContactMismatch(std::ostream& js, const ContactMismatchTracker& m) {
  js << "  \"contact_mismatch\": ";
  if (!m.checked()) {
    js << "null,\n";
    return;
  }
  js << "{\"cycles\": " << m.cycles() << ", \"episodes\": " << m.episodes() << ", \"first_time_s\": "
     << (m.firstTime() < 0 ? "null" : json(m.firstTime())) << ", \"first_contact\": "
     << (m.firstContact().empty() ? "null" : jsonString(m.firstContact())) << ", \"contacts\": [";
  bool first = true;
  for (std::size_t i = 0; i < m.names().size(); ++i)
    if (m.everMissing()[i]) {
      js << (first ? "" : ", ") << jsonString(m.names()[i]);
      first = false;
    }
  js << "], \"signals\": [";
  for (std::size_t i = 0; i < m.names().size(); ++i) js << (i ? ", " : "") << jsonString(m.names()[i]);
  js << "]},\n";
}

void writeRun(std::ostream& js, const RunSummary& sum, const SummaryInputs& in) {
  auto num = [](double x) { return json(x); };
  const Scenario& sc = in.sc;
  js << "  \"scenario\": " << jsonString(sc.name) << ",\n  \"scenario_file\": " << jsonString(sc.file) << ",\n";
  js << "  \"hierarchy\": " << jsonString(sc.hierarchy) << ",\n  \"engine\": " << jsonString(toString(in.engine_kind)) << ",\n";
  js << "  \"control_period_s\": " << num(in.period) << ",\n  \"sim_step_s\": " << num(sc.sim_step) << ",\n";
  js << "  \"duration_s\": " << num(in.duration) << ",\n  \"simulated_s\": " << num(sum.simulated_time) << ",\n";
  js << "  \"cycles\": " << sum.cycles << ",\n";
  js << "  \"stop_reason\": " << (sum.stop_reason.empty() ? "null" : jsonString(sum.stop_reason)) << ",\n";
  js << "  \"faults\": [";
  for (std::size_t i = 0; i < in.opt.faults.size(); ++i) {
    const SensingFault& f = in.opt.faults[i];
    js << (i ? ", " : "") << "{\"kind\": " << jsonString(toString(f.kind)) << ", \"time_s\": " << num(f.time)
       << ", \"duration_s\": " << num(f.duration) << ", \"joint\": " << jsonString(f.joint) << "}";
  }
  for (std::size_t i = 0; i < in.opt.ground_faults.size(); ++i) {
    const GroundFault& f = in.opt.ground_faults[i];
    js << (i || !in.opt.faults.empty() ? ", " : "") << "{\"kind\": " << jsonString(kNoGroundFault)
       << ", \"time_s\": " << num(f.time) << ", \"duration_s\": " << num(f.duration) << ", \"frame\": "
       << jsonString(f.frame) << "}";
  }
  js << "],\n";
  writeContactMismatch(js, in.contact_mismatch);
  js << "  \"over_budget_cycles\": " << sum.over_budget_cycles << ",\n";
  js << "  \"command\": {\"non_finite_cycles\": " << sum.non_finite_commands
     << ", \"max_torque_ratio\": " << num(sum.max_torque_ratio)
     << ", \"max_torque_rate_Nm_s\": " << num(sum.max_torque_rate) << ", \"at_effort_cycles\": " << sum.at_effort_cycles
     << "},\n";
  js << "  \"joint_velocity\": {\"max_ratio\": " << num(sum.max_velocity_ratio) << ", \"joint\": "
     << (sum.max_velocity_joint.empty() ? "null" : jsonString(sum.max_velocity_joint))
     << ", \"time_s\": " << num(sum.max_velocity_time) << "},\n";
  js << "  \"fell\": " << (sum.fell ? "true" : "false") << ",\n";
  js << "  \"fall_reason\": " << (sum.fell ? jsonString(sum.fall_reason) : "null") << ",\n";
  js << "  \"fall_time_s\": " << (sum.fell ? num(sum.fall_time) : "null") << ",\n";
  js << "  \"fall_link\": " << (sum.fall_link.empty() ? "null" : jsonString(sum.fall_link)) << ",\n";
  js << "  \"fall_definition\": \"" << FallDetector::kDefinition << "\",\n";
  js << "  \"survived\": " << (sum.survived ? "true" : "false") << ",\n";
  js << "  \"survival_definition\": " << jsonString(survivalDefinition(sc.outputs)) << ",\n";
  js << "  \"recovery\": " << recoveryJson(in.recovery.report()) << ",\n";
  js << "  \"perturbation\": " << perturbationJson(in.opt.perturbation) << ",\n";
}

void writeHand(std::ostream& js, const RunSummary& sum, const SummaryInputs& in) {
  auto num = [](double x) { return json(x); };
  js << "  \"final_hand_error_m\": " << (sum.final_hand_error >= 0 ? num(sum.final_hand_error) : "null") << ",\n";
  js << "  \"max_hand_error_after_settle_m\": "
     << (sum.max_hand_error_after_settle >= 0 ? num(sum.max_hand_error_after_settle) : "null") << ",\n";
  js << "  \"settle_time_s\": " << num(in.sc.outputs.settle_time) << ",\n";
  js << "  \"targets\": [";
  const auto& targets = in.hand.targets();
  for (std::size_t i = 0; i < targets.size(); ++i)
    js << (i ? ", " : "") << "{\"from_s\": " << num(targets[i].from) << ", \"target\": " << json(targets[i].target)
       << ", \"error_at_end_m\": " << num(targets[i].error_at_end) << ", \"min_error_m\": " << num(targets[i].min_error)
       << ", \"min_error_at_s\": " << num(targets[i].min_error_time) << "}";
  js << "],\n";
}

void writeFeet(std::ostream& js, const RunSummary& sum, const SummaryInputs& in) {
  auto num = [](double x) { return json(x); };
  const auto& feet = in.sc.outputs.feet;
  js << "  \"steps_taken\": " << sum.steps_taken << ",\n";
  js << "  \"feet_drift_m\": " << num(in.support.feetDrift()) << ",\n";
  js << "  \"base_drift_m\": " << num(in.base_drift) << ",\n  \"com_drift_m\": " << num(in.com_drift)
     << ",\n  \"drift_window_s\": " << num(in.sc.outputs.drift_window) << ",\n";
  js << "  \"footsteps\": [";
  const auto& footsteps = in.support.footsteps();
  for (std::size_t i = 0; i < footsteps.size(); ++i)
    js << (i ? ", " : "") << "{\"foot\": " << jsonString(feet[static_cast<std::size_t>(footsteps[i][3])])
       << ", \"x\": " << num(footsteps[i][0]) << ", \"y\": " << num(footsteps[i][1]) << ", \"yaw\": " << num(footsteps[i][2]) << "}";
  js << "],\n  \"soles\": " << solesJson(in.support) << ",\n  \"pushes\": [";
  const auto reports = in.engine.pushReports();
  const auto& landings = in.landings.landings();
  for (std::size_t i = 0; i < reports.size(); ++i) {
    js << (i ? ", " : "") << "{\"time_s\": " << num(reports[i].push.time) << ", \"body\": " << jsonString(reports[i].push.body)
       << ", \"impulse_Ns\": " << json(reports[i].push.impulse) << ", \"duration_s\": " << num(reports[i].push.duration)
       << ", \"delivered_Ns\": " << json(reports[i].delivered) << ", \"complete\": " << (reports[i].done ? "true" : "false")
       << ", \"landing_shift_m\": " << (i < landings.size() ? json(landings[i].shift) : "null");
    if (i < landings.size() && landings[i].seen)
      js << ", \"landing\": {\"foot\": " << jsonString(feet[static_cast<std::size_t>(landings[i].foot)])
         << ", \"seen_at_s\": " << num(landings[i].time) << ", \"landed\": [" << num(landings[i].landed.x()) << ", "
         << num(landings[i].landed.y()) << "], \"planned_before_push\": [" << num(landings[i].planned.x()) << ", "
         << num(landings[i].planned.y()) << "]}";
    js << "}";
  }
  js << "],\n";
}

void writeSolver(std::ostream& js, const RunSummary& sum, const SummaryInputs& in) {
  auto num = [](double x) { return json(x); };
  js << "  \"cycle_ms\": " << json(sum.cycle_ms) << ",\n  \"solve_ms\": " << json(sum.solve_ms) << ",\n";
  js << "  \"phases_ms\": {\"model\": " << json(sum.model_ms) << ", \"assembly\": " << json(sum.assembly_ms)
     << ", \"solve\": " << json(sum.solve_ms) << ", \"post\": " << json(sum.post_ms) << "},\n";
  js << "  \"slowest_cycle\": {\"index\": " << sum.slowest_cycle << ", \"time_s\": " << num(sum.slowest_cycle_time)
     << ", \"ms\": " << num(sum.cycle_ms.max) << ", \"iterations\": " << sum.slowest_cycle_iterations
     << ", \"solver_status\": " << jsonString(sum.slowest_cycle_solver_status) << "},\n";
  js << "  \"iterations\": {\"mean\": " << num(sum.iterations_mean) << ", \"max\": " << sum.iterations_max
     << ", \"max_index\": " << sum.iterations_max_cycle << ", \"max_time_s\": " << num(sum.iterations_max_time)
     << "},\n";
  js << "  \"violated_cycles\": {";
  for (std::size_t l = 0; l < in.levels.size(); ++l)
    js << (l ? ", " : "") << jsonString(in.levels[l].name) << ": " << in.violations.violated()[l];
  js << "},\n";
  const long* status = in.stats.status();
  js << "  \"status\": {\"solved\": " << status[0] << ", \"degraded\": " << status[1] << ", \"fallback\": " << status[2] << "},\n";
  js << "  \"fallbacks\": [";  // the first ones, with the controller's reason
  const auto& fallbacks = in.stats.fallbacks();
  for (std::size_t i = 0; i < fallbacks.size(); ++i)
    js << (i ? ", " : "") << "{\"index\": " << fallbacks[i].index << ", \"time_s\": " << num(fallbacks[i].time)
       << ", \"reason\": " << jsonString(fallbacks[i].reason) << "}";
  js << "],\n";
  js << "  \"solver_status\": {";
  for (int q = 0; q < 4; ++q)
    js << (q ? ", " : "") << jsonString(hqp::toString(static_cast<hqp::SolveStatus>(q))) << ": " << in.stats.solverStatus()[q];
  js << "},\n  \"held_wrong_sign_cycles\": " << in.stats.heldCycles() << ",\n";
  js << "  \"cop_inside_support_ratio\": " << (sum.cop_inside_support_ratio >= 0 ? num(sum.cop_inside_support_ratio) : "null") << ",\n";
}

void writeObstacles(std::ostream& js, const RunSummary& sum, const SummaryInputs& in) {
  auto num = [](double x) { return json(x); };
  if (in.sc.obstacles.empty()) {
    js << "  \"min_obstacle_distance_m\": null,\n";
    return;
  }
  js << "  \"min_obstacle_distance_m\": " << num(sum.min_obstacle_distance) << ",\n";
  js << "  \"min_obstacle_distance_time_s\": " << num(sum.min_obstacle_distance_time) << ",\n";
  js << "  \"min_obstacle_distance_link\": " << jsonString(sum.min_obstacle_distance_link) << ",\n";
  js << "  \"start_obstacle_distance_m\": " << num(in.obstacles.start()) << ",\n";
  js << "  \"start_obstacle_distance_link\": " << jsonString(in.obstacles.startLink()) << ",\n";
  js << "  \"obstacle_contacts\": [";
  const auto touched = in.engine.obstacleContacts();
  for (std::size_t i = 0; i < touched.size(); ++i) js << (i ? ", " : "") << jsonString(touched[i]);
  js << "],\n  \"obstacle_contact_count\": " << touched.size() << ",\n";
  js << "  \"obstacles\": " << obstaclesJson(in.obstacles) << ",\n";
}

void writeSummary(const std::filesystem::path& path, const RunSummary& sum, const SummaryInputs& in) {
  std::ofstream js(path);
  if (!js) throw std::runtime_error("cannot write " + path.string());
  js << "{\n";
  writeRun(js, sum, in);
  writeHand(js, sum, in);
  writeFeet(js, sum, in);
  writeSolver(js, sum, in);
  writeObstacles(js, sum, in);
  js << "  \"cop_source\": "
     << jsonString(in.engine_kind == EngineKind::Ode ? "measured (ODE contact feedback, mean wrench over the control period)"
                                                     : "ground reaction of the commanded motion (base rows of the dynamics)")
     << ",\n";
  js << "  \"real_time_factor\": " << json(sum.simulated_time / std::max(in.wall_s, 1e-9)) << ",\n";
  js << "  \"wall_s\": " << json(in.wall_s) << ",\n";
  js << "  \"cpu\": " << jsonString(cpuModel()) << "\n}\n";
  if (!js.flush()) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

void writeSummaryJson(const std::filesystem::path& path, const RunSummary& sum, const SummaryInputs& in) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  writeSummary(temporary, sum, in);
  std::filesystem::rename(temporary, path);
}

std::string jsonNumber(double x) {
  if (!std::isfinite(x)) return "null";
  char b[64];
  std::snprintf(b, sizeof b, "%.9g", x);
  return b;
}

std::string jsonString(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (static_cast<unsigned char>(c) < 0x20) {  // a control character (a newline in a doc line)
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
      continue;
    }
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

namespace {

/// `[item, item, …]`, each item's JSON from `json`.
template <class Items, class Json>
std::string jsonArray(const Items& items, Json json) {
  std::string js = "[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    js += i ? ", " : "";
    js += json(items[i]);
  }
  return js + "]";
}

}  // namespace

std::string solesJson(const SupportTracker& support) {
  return jsonArray(support.soles(), [](const auto& sole) {
    return "{\"frame\": " + jsonString(sole.frame) + ", \"x_min\": " + json(sole.x_min) + ", \"x_max\": " + json(sole.x_max) +
           ", \"y_min\": " + json(sole.y_min) + ", \"y_max\": " + json(sole.y_max) + "}";
  });
}

std::string obstaclesJson(const ObstacleTracker& obstacles) {
  return jsonArray(obstacles.shapes(), [](const auto& shape) { return obstacleJson(shape); });
}

void writeUnfinishedSummary(const std::filesystem::path& path, const Scenario& sc, EngineKind engine) {
  std::ofstream js(path);
  if (!js) throw std::runtime_error("cannot write " + path.string());
  js << "{\n  \"scenario\": " << jsonString(sc.name) << ",\n  \"scenario_file\": " << jsonString(sc.file)
     << ",\n  \"engine\": " << jsonString(toString(engine)) << ",\n  \"stop_reason\": \"interrupted\",\n"
     << "  \"note\": \"the run has not finished (it is running, or it was killed): log.stlog holds its cycles up to "
        "its last complete chunk (stride-log info)\"\n}\n";
}

}  // namespace stride::sim::detail
