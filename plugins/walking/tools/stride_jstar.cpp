// stride-jstar: J*, the largest impulse from which the controller's own walking preview still has a
// feasible recovery (stride/walking/recoverable_impulse.hpp, docs/balance.md "The yardstick J*").
//
//   stride-jstar HIERARCHY.xml --start-time S --time T --direction DEG --pulse P [--resolution R] [--max JMAX]
//   stride-jstar HIERARCHY.xml --start-time S --cells IN.csv --out OUT.csv [--resolution R] [--max JMAX]
//
// Exit status: 0 success, 1 error (file:line or the parameter named on stderr), 2 usage.
#include "cells.hpp"
#include "walking_model_loader.hpp"

#include <stride/core/errors.hpp>
#include <stride/core/number_text.hpp>
#include <stride/walking/point_mass.hpp>
#include <stride/walking/recoverable_impulse.hpp>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace {

namespace sw = stride::walking;
namespace tools = stride::walking::tools;

constexpr int kExitError = 1;
constexpr int kExitUsage = 2;

constexpr const char* kUsage =
    "usage: stride-jstar HIERARCHY.xml --start-time S --time T --direction DEG --pulse P [--resolution R] [--max JMAX]\n"
    "       stride-jstar HIERARCHY.xml --start-time S --cells IN.csv --out OUT.csv [--resolution R] [--max JMAX]\n"
    "  J*: the largest impulse (N s) for which the hierarchy's walking preview (point mass, step timing, CoP and\n"
    "  footstep bounds, terminal capturability) still has a feasible recovery, by bisection on J.\n"
    "  S   scenario time at which the step schedule starts (its start_time); schedule time = T - S\n"
    "  T   scenario time of the push (s);  DEG  direction from +x towards +y (degrees, world)\n"
    "  P   pulse length (s): 0 = an impulse (velocity jump), > 0 = the force J/P during P\n"
    "  R   resolution of the bisection (N s, default 0.01);  JMAX  upper end of the search (N s, default 100)\n"
    "  IN.csv: header time_s,direction_deg,pulse_s (extra columns copied); OUT.csv adds jstar_Ns\n"
    "exit status: 0 success, 1 error, 2 usage\n";

struct Options {
  std::string hierarchy;
  std::optional<double> start_time, time, direction, pulse;
  std::string cells, out;
  double resolution = 0.01, max = 100.0;
};

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double number(const std::string& flag, const char* text) {
  const auto v = stride::core::finiteNumber(text);
  if (!v) throw UsageError(flag + " needs a number, got '" + text + "'");
  return *v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> const char* {
      if (i + 1 >= argc) throw UsageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--start-time") o.start_time = number(a, value());
    else if (a == "--time") o.time = number(a, value());
    else if (a == "--direction") o.direction = number(a, value());
    else if (a == "--pulse") o.pulse = number(a, value());
    else if (a == "--resolution") o.resolution = number(a, value());
    else if (a == "--max") o.max = number(a, value());
    else if (a == "--cells") o.cells = value();
    else if (a == "--out") o.out = value();
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a);
    else if (o.hierarchy.empty()) o.hierarchy = a;
    else throw UsageError("more than one hierarchy file ('" + o.hierarchy + "', '" + a + "')");
  }
  if (o.hierarchy.empty()) throw UsageError("no hierarchy file");
  if (!o.start_time) throw UsageError("--start-time is required");
  const bool single = o.time || o.direction || o.pulse, batch = !o.cells.empty() || !o.out.empty();
  if (single == batch) throw UsageError("give either --time, --direction and --pulse, or --cells and --out");
  if (single && !(o.time && o.direction && o.pulse)) throw UsageError("--time, --direction and --pulse go together");
  if (batch && (o.cells.empty() || o.out.empty())) throw UsageError("--cells and --out go together");
  if (!(o.resolution > 0.0)) throw UsageError("--resolution must be > 0");
  if (!(o.max > o.resolution)) throw UsageError("--max must be larger than --resolution");
  return o;
}

const char* phaseName(sw::Phase p) {
  switch (p) {
    case sw::Phase::InitialDouble: return "initial_double";
    case sw::Phase::Double: return "double";
    case sw::Phase::Single: return "single";
  }
  return "?";
}

/// One cell: the nominal state at schedule time T − S, then the bisection.
struct CellResult {
  sw::WalkState state;
  sw::RecoverableImpulse r;
};

CellResult solveCell(sw::NominalWalk& walk, sw::RecoveryProblem& problem, const Options& o, const tools::Cell& c) {
  if (!(c.pulse_s >= 0.0)) throw std::invalid_argument("pulse_s must be >= 0, got " + std::to_string(c.pulse_s));
  const double ts = std::max(0.0, c.time_s - *o.start_time);
  const double angle = c.direction_deg * std::numbers::pi / 180.0;
  CellResult out;
  out.state = walk.at(ts);
  out.r = sw::recoverableImpulse(problem, out.state, Eigen::Vector2d(std::cos(angle), std::sin(angle)), c.pulse_s,
                                 o.resolution, o.max);
  if (!out.r.nominal_feasible)
    spdlog::warn("t = {} s: the nominal state itself has no feasible recovery (J* = 0)", c.time_s);
  if (out.r.capped) spdlog::warn("t = {} s, {} deg: J = --max {} N s is still feasible", c.time_s, c.direction_deg, o.max);
  return out;
}

void printJson(const tools::LoadedModel& m, const Options& o, const tools::Cell& c, const CellResult& x) {
  const sw::WalkingModel& w = m.model;
  const sw::GaitState& g = x.state.gait;
  std::printf(
      "{\"time_s\": %.9g, \"direction_deg\": %.9g, \"pulse_s\": %.9g, \"jstar_Ns\": %.6f, "
      "\"resolution_Ns\": %.9g, \"max_Ns\": %.9g, \"capped\": %s, \"nominal_feasible\": %s, "
      "\"schedule_time_s\": %.9g, \"phase\": \"%s\", \"support_step\": %d, \"support_foot\": \"%s\", "
      "\"time_to_touchdown_s\": %.9g, \"next_step_frozen\": %s, "
      "\"com_m\": [%.6f, %.6f], \"com_velocity_mps\": [%.6f, %.6f], \"capture_point_m\": [%.6f, %.6f], "
      "\"support_m\": [%.6f, %.6f], \"mass_kg\": %.6f, \"com_height_m\": %.6f, \"omega_per_s\": %.6f, "
      "\"solves\": %d, \"hierarchy\": \"%s\", \"preview_component\": \"%s\"}\n",
      c.time_s, c.direction_deg, c.pulse_s, x.r.jstar, o.resolution, o.max, x.r.capped ? "true" : "false",
      x.r.nominal_feasible ? "true" : "false", x.state.time, phaseName(g.phase), g.support_step,
      g.support_foot == sw::Foot::Left ? "left" : "right", g.step_remaining, x.state.frozen ? "true" : "false",
      x.state.com_position.x(), x.state.com_position.y(), x.state.com_velocity.x(), x.state.com_velocity.y(),
      x.state.com_position.x() + x.state.com_velocity.x() / sw::pendulumFrequency(w.preview.gravity, w.com_height),
      x.state.com_position.y() + x.state.com_velocity.y() / sw::pendulumFrequency(w.preview.gravity, w.com_height),
      x.state.support.x(), x.state.support.y(), w.mass, w.com_height,
      sw::pendulumFrequency(w.preview.gravity, w.com_height), x.r.solves, tools::jsonEscape(o.hierarchy).c_str(),
      tools::jsonEscape(m.preview_component).c_str());
}

int run(const Options& o) {
  const tools::LoadedModel m = tools::loadWalkingModel(o.hierarchy);
  const sw::WalkingModel& w = m.model;
  spdlog::info("{}: m = {:.3f} kg, c_z = {:.4f} m, omega = {:.4f} 1/s, steps {} s (double support {} s), "
               "CoP box +-{} x +-{} m, touchdown freeze {} s",
               o.hierarchy, w.mass, w.com_height, sw::pendulumFrequency(w.preview.gravity, w.com_height),
               w.timing.step_duration, w.timing.double_support, w.preview.cop.single_half_length,
               w.preview.cop.single_half_width, w.touchdown_freeze);
  sw::NominalWalk walk(w);
  sw::RecoveryProblem problem(w);
  if (o.cells.empty()) {
    const tools::Cell c{*o.time, *o.direction, *o.pulse, {}};
    printJson(m, o, c, solveCell(walk, problem, o, c));
    return 0;
  }
  tools::CellTable table = tools::readCells(o.cells);
  std::vector<double> jstar;
  jstar.reserve(table.cells.size());
  for (std::size_t i = 0; i < table.cells.size(); ++i) {
    try {
      jstar.push_back(solveCell(walk, problem, o, table.cells[i]).r.jstar);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(o.cells + ":" + std::to_string(table.cells[i].line) + ": " + e.what());
    }
  }
  tools::writeCells(o.out, table, jstar);
  spdlog::info("{} cells written to {}", table.cells.size(), o.out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("stride-jstar"));
  spdlog::set_pattern("[%n] [%l] %v");
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const UsageError& e) {
    spdlog::error("{}", e.what());
    std::fputs(kUsage, stderr);
    return kExitUsage;
  }
  try {
    return run(o);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kExitError;
  }
}
