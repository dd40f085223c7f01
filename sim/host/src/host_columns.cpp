#include "host_columns.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stride::sim::detail {
namespace {

using core::ColumnFormat;
using core::ColumnRegistry;
using core::ColumnSpec;
using Span = std::span<double>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// `count` elements of `x` from `first` as one quantity.
void addSegment(ColumnRegistry& log, std::string name, std::string unit, std::vector<std::string> columns,
                const Eigen::VectorXd& x, int first) {
  log.add(ColumnSpec{std::move(name), std::move(unit), std::move(columns)},
          [&x, first](Span out) { for (std::size_t i = 0; i < out.size(); ++i) out[i] = x[first + static_cast<int>(i)]; });
}
void addVector(ColumnRegistry& log, std::string name, std::string unit, std::vector<std::string> elements, const double* x) {
  auto columns = ColumnRegistry::suffixed(name, elements);
  log.add(ColumnSpec{std::move(name), std::move(unit), std::move(columns)},
          [x](Span out) { std::copy(x, x + out.size(), out.begin()); });
}

void declareState(ColumnRegistry& log, const CycleValues& v, const Model& model) {
  std::vector<std::string> joints;
  for (const auto& j : model.joints) joints.push_back(j.name);
  const int nq_base = model.nq - model.nj, nv_base = model.nv - model.nj;
  if (nq_base == 7) {  // floating base: p, then the quaternion (x y z w); v: linear, angular (world)
    addSegment(log, "base_position", "m", {"q_base_x", "q_base_y", "q_base_z"}, v.state.q, 0);
    addSegment(log, "base_orientation", "", {"q_base_qx", "q_base_qy", "q_base_qz", "q_base_qw"}, v.state.q, 3);
  }
  addSegment(log, "q", "rad", ColumnRegistry::suffixed("q", joints), v.state.q, nq_base);
  if (nv_base == 6) {
    addSegment(log, "base_velocity", "m/s", {"v_base_vx", "v_base_vy", "v_base_vz"}, v.state.v, 0);
    addSegment(log, "base_angular_velocity", "rad/s", {"v_base_wx", "v_base_wy", "v_base_wz"}, v.state.v, 3);
  }
  addSegment(log, "v", "rad/s", ColumnRegistry::suffixed("v", joints), v.state.v, nv_base);
  if (nv_base == 6) {  // p̈ and ω̇
    addSegment(log, "base_acceleration", "m/s^2", {"qdd_base_ax", "qdd_base_ay", "qdd_base_az"}, v.qdd, 0);
    addSegment(log, "base_angular_acceleration", "rad/s^2", {"qdd_base_dwx", "qdd_base_dwy", "qdd_base_dwz"}, v.qdd, 3);
  }
  addSegment(log, "qdd", "rad/s^2", ColumnRegistry::suffixed("qdd", joints), v.qdd, nv_base);
  addSegment(log, "tau", "N m", ColumnRegistry::suffixed("tau", joints), v.tau, 0);
}

void declareBalance(ColumnRegistry& log, const CycleValues& v, const ColumnSources& s) {
  const Measured& m = v.measured;
  addVector(log, "com", "m", {"x", "y", "z"}, m.com.data());
  addVector(log, "comv", "m/s", {"x", "y", "z"}, m.comv.data());
  addVector(log, "cop", "m", {"x", "y"}, m.cop.data());
  addVector(log, "plan_cop", "m", {"x", "y"}, m.plan_cop.data());
  for (std::size_t i = 0; i < s.frames.feet.size(); ++i) {
    const std::string& f = s.sc.outputs.feet[i];
    const FrameIndex frame = s.frames.feet[i];
    addVector(log, f, "m", {"x", "y", "z"}, s.data.frame_translation[frame].data());
    log.add(f + "_yaw", "rad", [&d = s.data, frame] { const auto& R = d.frame_rotation[frame]; return std::atan2(R(1, 0), R(0, 0)); });
    // Every foot counts as standing at the first cycle.
    log.add(f + "_contact", "", [&v, i] { return v.k == 0 ? 1.0 : static_cast<double>(v.measured.contact[i]); },
            ColumnFormat::Integer);
  }
  addVector(log, "support", "m", {"x", "y"}, s.support.center().data());
  addVector(log, "hand", "m", {"x", "y", "z"}, m.hand.data());
  addVector(log, "target", "m", {"x", "y", "z"}, m.target.data());
  log.add("hand_error", "m", [&m] { return m.hand_error; });
  log.add("torso_tilt", "rad", [&m] { return m.tilt; });
}

void declareController(ColumnRegistry& log, const ColumnSources& s) {
  const core::Controller& c = s.controller;
  log.addText("status", [&c] { return core::toString(c.lastResult().status); });
  log.addText("solver_status", [&c] { return hqp::toString(c.lastResult().solver_status); });
  log.add("iterations", "", [&c] { return static_cast<double>(c.lastResult().iterations); }, ColumnFormat::Integer);
  if (s.obstacles.any()) log.add("obstacle_distance", "m", [&o = s.obstacles] { return o.now(); });
  std::vector<std::string> levels;
  for (const auto& l : s.levels) levels.push_back(l.name);
  const LevelViolations& viol = s.violations;
  if (!levels.empty())
    log.add(ColumnSpec{"viol", "squared row units", ColumnRegistry::suffixed("viol", levels)},
            [&viol](Span out) { std::copy(viol.now().begin(), viol.now().end(), out.begin()); });
}

void declareFootWrenches(ColumnRegistry& log, const ColumnSources& s) {
  // Sole tilt (R = Rz(yaw) Ry(pitch) Rx(roll)) and the measured wrench of each foot (NaN when not measured).
  for (std::size_t i = 0; i < s.frames.feet.size(); ++i) {
    const std::string& f = s.sc.outputs.feet[i];
    const FrameIndex frame = s.frames.feet[i];
    log.add(ColumnSpec{f + "_tilt", "rad", {f + "_roll", f + "_pitch"}}, [&d = s.data, frame](Span out) {
      const Eigen::Matrix3d& R = d.frame_rotation[frame];
      out[0] = std::atan2(R(2, 1), R(2, 2));
      out[1] = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    });
    auto wrench = [&e = s.engine, i](Eigen::Vector3d& force, Eigen::Vector2d& cop) {
      if (e.measuredFootWrench(i, force, cop)) return;
      force.setConstant(kNaN);
      cop.setConstant(kNaN);
    };
    log.add(f + "_fz", "N", [wrench] { Eigen::Vector3d force; Eigen::Vector2d cop; wrench(force, cop); return force.z(); });
    log.add(ColumnSpec{f + "_cop", "m", {f + "_cop_x", f + "_cop_y"}}, [wrench](Span out) {
      Eigen::Vector3d force;
      Eigen::Vector2d cop;
      wrench(force, cop);
      out[0] = cop.x();
      out[1] = cop.y();
    });
  }
}

void declareTimings(ColumnRegistry& log, const CycleValues& v, const core::Controller& c) {
  log.add(ColumnSpec{"ms", "ms", ColumnRegistry::suffixed("ms", {"model", "assembly", "solve", "post", "total", "sim"}),
                     ColumnFormat::Fixed, true},
          [&v, &c](Span out) {
            const core::CycleTiming& t = c.lastResult().timing;
            out[0] = t.model * 1e3;
            out[1] = t.assembly * 1e3;
            out[2] = t.solve * 1e3;
            out[3] = t.post * 1e3;
            out[4] = t.total * 1e3;
            out[5] = v.ms_sim;
          });
}

// `<object.name>_<element>`, one column per element the signal can hold (its labels, or 0 … n−1).
std::vector<std::string> signalColumns(const std::string& name, const core::NamedVector& signal) {
  return ColumnRegistry::suffixed(name, core::elementNames(signal));
}

void declareSignals(ColumnRegistry& log, const ColumnSources& s) {
  // The controller's missing-contact flags that exist (ContactMismatchTracker warns about the others),
  // unless <outputs signals> logs them: before those, which stay the last columns.
  const auto& logged = s.sc.outputs.signals;
  for (const auto& name : s.sc.outputs.missing_contacts) {
    if (std::find(logged.begin(), logged.end(), name) != logged.end()) continue;
    const core::NamedVector* signal = nullptr;
    try {
      signal = &s.controller.namedVector(name);
    } catch (const std::exception&) {
      continue;
    }
    core::addSignal(log, *s.mirrors.mirror(signal), signalColumns(name, *signal));
  }
  for (const auto& name : s.sc.outputs.signals) {
    try {
      const core::NamedVector& signal = s.controller.namedVector(name);
      // A term's residual has no rows before the first cycle and as many as the term fills afterwards (the
      // columns it does not fill this cycle read NaN).
      core::addSignal(log, *s.mirrors.mirror(&signal), signalColumns(name, signal));
    } catch (const std::exception& e) {
      throw ScenarioError(s.sc.file + ": <outputs signals>: '" + name + "': " + e.what());
    }
  }
}

}  // namespace

void declareHostColumns(ColumnRegistry& log, const CycleValues& v, const ColumnSources& s) {
  log.add("time", "s", [&v] { return v.t; }, ColumnFormat::Fixed);
  declareState(log, v, s.model);
  declareBalance(log, v, s);
  declareController(log, s);
  declareFootWrenches(log, s);
  declareTimings(log, v, s.controller);
  declareSignals(log, s);
}

}  // namespace stride::sim::detail
