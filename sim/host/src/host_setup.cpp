#include "host_setup.hpp"

#include <stride/core/config.hpp>

#include <fstream>
#include <sstream>

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#ifndef STRIDE_SIM_PYTHON
#define STRIDE_SIM_PYTHON ""
#endif
#ifndef STRIDE_SIM_PLOT_SCRIPT
#define STRIDE_SIM_PLOT_SCRIPT ""
#endif

namespace stride::sim::detail {

std::string readHierarchyText(const std::string& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error(file + ": cannot read the hierarchy file");
  return text.str();
}

core::ConfigDocument hierarchyDocument(const std::string& text, const std::string& as,
                                       const std::vector<IncludeCopy>& copies) {
  std::vector<core::IncludedFile> texts;
  for (const IncludeCopy& c : copies) texts.push_back({c.file, readHierarchyText(c.copy)});
  return core::parseConfigString(text, as, texts);
}

const std::string& hierarchyFile(const Scenario& sc) { return sc.hierarchy_as.empty() ? sc.hierarchy : sc.hierarchy_as; }

core::ConfigDocument scenarioDocument(const Scenario& sc, const std::string& text) {
  return hierarchyDocument(text, hierarchyFile(sc), sc.hierarchy_includes);
}

double controlPeriod(const Scenario& sc, const RunOptions& opt) {
  const double period = opt.control_period.value_or(sc.control_period), h = sc.sim_step;
  if (std::abs(period / h - std::round(period / h)) > 1e-9 || period < h)
    throw std::invalid_argument("control period " + std::to_string(period) + " s is not a whole multiple of the step " +
                                std::to_string(h) + " s");
  return period;
}

HostFrames resolveFrames(const Scenario& sc, const Model& model) {
  auto frameOrFail = [&](const std::string& f, const char* what) {
    if (!model.hasFrame(f)) throw ScenarioError(sc.file + ": <outputs>: " + what + " '" + f + "' is not a frame of " + model.name);
    return model.frameId(f);
  };
  HostFrames frames;
  for (const auto& f : sc.outputs.feet) frames.feet.push_back(frameOrFail(f, "foot"));
  frames.hand = frameOrFail(sc.outputs.hand_frame, "hand");
  frames.torso = frameOrFail(sc.outputs.torso_frame, "torso");
  for (const auto& p : sc.pushes) frameOrFail(p.body, "push body");
  return frames;
}

Eigen::Vector3d TargetParameter::read(const core::Controller& c) const {
  const core::ParamValue& v = c.parameter(object, parameter);
  if (const auto* p = std::get_if<Eigen::Vector3d>(&v)) return *p;
  if (const auto* p = std::get_if<Eigen::VectorXd>(&v); p && p->size() >= 3) return p->head<3>();
  throw std::runtime_error("target " + object + "." + parameter + " is not a 3-vector");
}

TargetParameter resolveTarget(const Scenario& sc, const core::Controller& c) {
  TargetParameter target;
  const std::string& name = sc.outputs.target;
  if (name.empty()) return target;
  target.object = name.substr(0, name.find('.'));
  target.parameter = name.substr(name.find('.') + 1);
  try {
    (void)target.read(c);
  } catch (const std::exception& e) {
    throw ScenarioError(sc.file + ": <outputs target=\"" + name + "\">: " + e.what());
  }
  return target;
}

const core::NamedVector* optionalVector(const core::Controller& c, const std::string& name) {
  if (name.empty()) return nullptr;
  try {
    return &c.namedVector(name, false);
  } catch (const std::exception&) {
  }
  try {
    return &c.namedVector(name, true);
  } catch (const std::exception& e) {
    spdlog::warn("'{}' named in <outputs> is neither a signal nor an output of the controller ({}); not logged", name, e.what());
    return nullptr;
  }
}

const core::NamedVector* torqueOutput(const Scenario& sc, const core::Controller& c, EngineKind engine) {
  try {
    return &c.namedVector(sc.torque_output, true);
  } catch (const std::exception& e) {
    // The ode engine is driven by τ; on the ideal engine τ is logged and checked against the limits only.
    if (engine == EngineKind::Ode)
      throw ScenarioError(sc.file + ": <controller torque_output=\"" + sc.torque_output +
                          "\">: the ode engine needs the joint torques from the controller: " + e.what());
    return nullptr;
  }
}

core::RobotState initialState(const Scenario& sc, const core::Controller& c, const core::RobotModel& robot) {
  core::RobotState state = c.initialState();
  if (sc.posture.empty()) return state;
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
  state.v.setZero(robot.model().nv);
  return state;
}

std::unique_ptr<Engine> makeEngine(const Scenario& sc, const RunOptions& opt, EngineKind kind, const Model& model,
                                   const core::RobotState& state) {
  EngineSetup setup;
  setup.urdf = model.source;
  setup.model = &model;
  setup.feet = sc.outputs.feet;
  setup.step = sc.sim_step;
  setup.perturbation = opt.perturbation;
  const Perturbation& p = opt.perturbation;
  if (p.any())
    spdlog::info("perturbed: mass ±{:.3g}, CoM ±{:.3g} m, friction {}, q noise {:.3g}, v noise {:.3g}, latency {} periods, seed {}",
                 p.mass, p.com, p.friction ? std::to_string(*p.friction) : std::string("(engine's)"), p.q_noise, p.v_noise,
                 p.latency, p.seed);
  std::unique_ptr<Engine> engine = kind == EngineKind::Ode ? makeOdeEngine(setup) : makeIdealEngine(setup);
  for (const auto& push : sc.pushes) engine->addPush(push);
  for (const auto& o : sc.obstacles) engine->addObstacle(o);
  for (const auto& f : opt.ground_faults) engine->addGroundFault(f);
  engine->reset(state.q, state.v);
  return engine;
}

void drawFigures(const Scenario& sc, const RunOptions& opt, const std::filesystem::path& out) {
  if (!opt.plots.value_or(sc.outputs.plots)) return;
  const std::string python = !opt.python.empty() ? opt.python : STRIDE_SIM_PYTHON;
  const std::string script = STRIDE_SIM_PLOT_SCRIPT;
  if (python.empty() || script.empty()) {
    spdlog::warn("no figures: this build has no Python interpreter with matplotlib or no Python package (run "
                 "sim/host/plots/plot_run.py {} with the package of ./stride build)", out.string());
    return;
  }
  // The script reads log.stlog with the package's stride.log.
  const std::string cmd = "PYTHONPATH=\"" STRIDE_SIM_PYTHON_PACKAGE_DIR "${PYTHONPATH:+:$PYTHONPATH}\" \"" + python +
                          "\" \"" + script + "\" \"" + out.string() + "\"";
  if (std::system(cmd.c_str()) != 0) spdlog::warn("the plot script failed: {}", cmd);
}

}  // namespace stride::sim::detail
