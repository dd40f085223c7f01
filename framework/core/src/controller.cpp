// The control cycle and the run-time API of the Controller.
#include "controller_impl.hpp"

#include <stride/core/suggest.hpp>

#if __has_include(<stride/hqp/lexls_io.hpp>)
#include <stride/hqp/lexls_io.hpp>
#define STRIDE_CORE_HAVE_LEXLS_IO 1
#endif

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

namespace stride::core {
namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

/// The items of a list written "a, b, c" (as the messages write it).
std::vector<std::string> splitNames(const std::string& names) {
  std::vector<std::string> out;
  for (std::size_t start = 0; start < names.size();) {
    const std::size_t end = std::min(names.find(", ", start), names.size());
    out.push_back(names.substr(start, end - start));
    start = end + 2;
  }
  return out;
}

[[noreturn]] void unknownName(std::string_view what, std::string_view name, const std::string& names) {
  throw ConfigError(ConfigErrorKind::UnknownName, {},
                    "no " + std::string(what) + " named '" + std::string(name) + "'; defined: " + names +
                        didYouMean(name, splitNames(names)));
}

}  // namespace

const char* toString(CycleStatus s) {
  switch (s) {
    case CycleStatus::Solved: return "Solved";
    case CycleStatus::Degraded: return "Degraded";
    case CycleStatus::Fallback: return "Fallback";
  }
  return "?";
}

Controller::Controller(const std::string& xml_path, ControllerOptions options)
    : Controller(parseConfigFile(xml_path), std::move(options)) {}

Controller::Controller(ConfigDocument document, ControllerOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->doc = std::move(document);
  impl_->options = std::move(options);
  impl_->build();
}

Controller::~Controller() = default;

void Controller::swap(Controller& other) noexcept { impl_.swap(other.impl_); }

// ---- cycle --------------------------------------------------------------------------------------------------

bool Controller::Impl::updateComponents() {
  for (auto& c : components) {
    try {
      c->component->update(in);
    } catch (const std::exception& e) {
      message = "component '" + c->decl.name + "' (" + c->decl.where.str() + ") threw in update(): " + e.what();
      h.n = vars.layout();
      return false;
    }
  }
  h.n = vars.layout();
  return true;
}

// An inactive term computes nothing: its signals read NaN, not the values of its last active cycle.
void Controller::Impl::markNotComputed(const Slot& t) {
  for (int i : t.own_signals) {
    NamedVector& v = signals[static_cast<std::size_t>(i)];
    v.data.head(v.size).setConstant(std::numeric_limits<double>::quiet_NaN());
  }
}

bool Controller::Impl::assembleRows() {
  const int n = h.n;
  h.bounds.count = 0;
  for (auto& level : levels) {
    int row = 0;
    hqp::GeneralLevel* g = level.simple_bounds ? nullptr : &h.levels[static_cast<std::size_t>(level.h_index)];
    for (Slot* t : level.terms) {
      t->previous_rows = t->rows;
      t->rows = 0;
      t->first_row = level.simple_bounds ? h.bounds.count : row;
      t->assembly_time = 0.0;
      if (!t->active) {
        markNotComputed(*t);
        continue;
      }
      const Clock::time_point start = measure_terms ? Clock::now() : Clock::time_point{};
      int m = 0;
      try {
        m = t->term->rowCount(in);
        if (m < 0 || m > t->max_rows) {
          message = "term '" + t->decl.name + "' (" + t->decl.where.str() + ") returned " + std::to_string(m) +
                    " rows, outside the [0, " + std::to_string(t->max_rows) + "] it declared with declareRows/declareBounds";
          return false;
        }
        t->rows = m;
        if (warm) t->term->shiftActiveSet(std::span<hqp::RowStatus>(t->status), t->previous_rows, m);
        const double w = t->weight * level.weight;
        if (t->bounds) {
          Bounds b(t->bound_col.data(), t->bound_lb.data(), t->bound_ub.data(), m);
          t->term->fillBounds(in, b);
          for (int i = 0; i < m; ++i)
            if (t->bound_col[static_cast<std::size_t>(i)] < 0 || t->bound_col[static_cast<std::size_t>(i)] >= n) {
              message = "term '" + t->decl.name + "' (" + t->decl.where.str() + ") set a bound on column " +
                        std::to_string(t->bound_col[static_cast<std::size_t>(i)]) + ", outside [0, " + std::to_string(n) + ")";
              return false;
            }
          if (g == nullptr) {
            auto& B = h.bounds;
            for (int i = 0; i < m; ++i) {
              const auto k = static_cast<std::size_t>(B.count + i);
              B.index[k] = t->bound_col[static_cast<std::size_t>(i)];
              B.lb[static_cast<Eigen::Index>(k)] = t->bound_lb[i];
              B.ub[static_cast<Eigen::Index>(k)] = t->bound_ub[i];
              B.status[k] = t->status[static_cast<std::size_t>(i)];
            }
            B.count += m;
          } else {
            g->A.block(row, 0, m, n).setZero();
            for (int i = 0; i < m; ++i) {
              g->A(row + i, t->bound_col[static_cast<std::size_t>(i)]) = w;
              g->lb[row + i] = w * t->bound_lb[i];
              g->ub[row + i] = w * t->bound_ub[i];
            }
            t->row_scale.head(m).setConstant(w);
          }
        } else {
          g->A.block(row, 0, m, n).setZero();
          g->lb.segment(row, m).setZero();
          g->ub.segment(row, m).setZero();
          g->weight.segment(row, m).setOnes();
          Rows r(g->A, g->lb, g->ub, g->weight, row, m);
          t->term->fillRows(in, r);
          // Weights are applied to the rows themselves (lb ≤ A x ≤ ub ⇔ w lb ≤ w A x ≤ w ub for w > 0), so the
          // solver's weight vector stays 1 and there is no ambiguity about what the bounds refer to.
          for (int i = 0; i < m; ++i) {
            const double wi = w * g->weight[row + i];
            t->row_scale[i] = wi;
            if (wi != 1.0) {
              g->A.row(row + i).head(n) *= wi;
              g->lb[row + i] *= wi;
              g->ub[row + i] *= wi;
            }
          }
          g->weight.segment(row, m).setOnes();
        }
      } catch (const std::exception& e) {
        message = "term '" + t->decl.name + "' (" + t->decl.where.str() + ") threw while filling its rows: " + e.what();
        return false;
      }
      if (measure_terms) t->assembly_time = seconds(start, Clock::now());
      if (g != nullptr) {
        for (int i = 0; i < m; ++i) g->status[static_cast<std::size_t>(row + i)] = t->status[static_cast<std::size_t>(i)];
        row += m;
      }
    }
    if (g != nullptr) g->rows = row;
  }
  return true;
}

void Controller::Impl::buildGuess() {
  for (int b = 0; b < vars.count(); ++b) {
    const VariableRef ref(&vars, b);
    const auto ub = static_cast<std::size_t>(b);
    auto out = guess.segment(ref.offset(), ref.size());
    if (!have_prev) {
      out.setZero();
      continue;
    }
    var_owner[ub]->object->shiftGuess(ref, prev_block[ub].head(prev_size[ub]), out);
  }
}

void Controller::Impl::applyPolicy(const hqp::SolveInfo& info, bool assembled) {
  const int n = h.n;
  bool accept = false;
  const bool finite = assembled && x.head(n).allFinite();
  // Stopped at the iteration cap or the time budget with a usable point: its working set is progress.
  const bool limited = finite && (info.status == hqp::SolveStatus::IterationLimit ||
                                  info.status == hqp::SolveStatus::TimeLimit);
  if (assembled) {
    if (info.status == hqp::SolveStatus::Solved && finite) {
      result.status = CycleStatus::Solved;
      accept = true;
    } else if (limited) {
      bool critical_ok = true;
      const int count = std::min(critical_levels, static_cast<int>(levels.size()));
      for (int k = 0; k < count; ++k) {
        const LevelInfo& l = levels[static_cast<std::size_t>(k)];
        const int hl = l.simple_bounds ? 0 : l.h_index + (h.has_bounds ? 1 : 0);
        critical_ok = critical_ok && solver.violationNormSq(hl) <= tolerance;
      }
      // The solver's own reason (the row it dropped most often, the rows it held), without allocation.
      std::snprintf(limit_message, sizeof(limit_message), "solver: %s; %s", solver.lastMessage(),
                    critical_ok ? "the critical levels are satisfied, its point is used"
                                : "a critical level is violated; the next cycle continues from its working set");
      result.message = limit_message;
      if (critical_ok) {
        result.status = CycleStatus::Degraded;
        accept = true;
      }
    } else if (!finite) {
      result.message = "solver returned a non-finite x";
    } else if (info.status == hqp::SolveStatus::InvalidInput) {
      describeInvalidRows(solver.lastMessage());
      result.message = fault_message;
    } else {
      message = "solver: " + info.message;
      result.message = message.c_str();
    }
  } else {
    result.message = message.c_str();
  }
  if (accept) {
    command.head(n) = x.head(n);
    warm = true;
    return;
  }
  // Fallback: never send an unchecked solver output. A solve stopped at a limit keeps its working set for
  // the next cycle: restarting cold would repeat the changes it already made (after a push, a cold start
  // needs more of them than the whole warm solve), so a 1 ms budget would never catch up.
  result.status = CycleStatus::Fallback;
  warm = limited;
  const bool use_last = !safe_policy && have_prev;
  for (int b = 0; b < vars.count(); ++b) {
    const VariableRef ref(&vars, b);
    auto out = command.segment(ref.offset(), ref.size());
    try {
      if (use_last) out = guess.segment(ref.offset(), ref.size());
      else var_owner[static_cast<std::size_t>(b)]->object->safeValue(ref, in, out);
    } catch (const std::exception&) {
      out.setZero();
    }
    if (!out.allFinite()) out.setZero();
  }
  if (!limited)
    for (auto& level : levels)
      for (Slot* t : level.terms) std::fill(t->status.begin(), t->status.end(), hqp::RowStatus::Inactive);
}

namespace {
/// A bound pair the solver refuses: NaN, or infinite on the side where it would exclude every value.
bool invalidBounds(double lo, double up) { return std::isnan(lo) || std::isnan(up) || lo == INFINITY || up == -INFINITY || lo > up; }
}  // namespace

void Controller::Impl::describeInvalidRows(const char* solver_message) {
  const int n = h.n;
  for (const auto& level : levels)
    for (const Slot* t : level.terms) {
      const char* name = t->decl.name.c_str();
      if (t->bounds && level.simple_bounds) {
        for (int i = 0; i < t->rows; ++i)
          if (invalidBounds(t->bound_lb[i], t->bound_ub[i])) {
            std::snprintf(fault_message, sizeof(fault_message), "term '%s' (level '%s') wrote an invalid bound %d: [%g, %g]",
                          name, level.name.c_str(), i, t->bound_lb[i], t->bound_ub[i]);
            return;
          }
        continue;
      }
      const auto& g = h.levels[static_cast<std::size_t>(level.h_index)];
      for (int i = 0; i < t->rows; ++i) {
        const int row = t->first_row + i;
        if (invalidBounds(g.lb[row], g.ub[row])) {
          std::snprintf(fault_message, sizeof(fault_message), "term '%s' (level '%s') wrote invalid bounds in its row %d: [%g, %g]",
                        name, level.name.c_str(), i, g.lb[row], g.ub[row]);
          return;
        }
        for (int j = 0; j < n; ++j)
          if (!std::isfinite(g.A(row, j))) {
            std::snprintf(fault_message, sizeof(fault_message),
                          "term '%s' (level '%s') wrote a non-finite coefficient in its row %d, column %d: %g", name,
                          level.name.c_str(), i, j, g.A(row, j));
            return;
          }
      }
    }
  std::snprintf(fault_message, sizeof(fault_message), "solver: %s", solver_message);
}

bool Controller::Impl::acceptState(const RobotState& state) {
  const auto bad = [](const Eigen::VectorXd& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i])) return i;
    return Eigen::Index{-1};
  };
  const Eigen::Index iq = bad(state.q), iv = iq < 0 ? bad(state.v) : -1;
  if (iq < 0 && iv < 0) {
    state_copy.q = state.q;  // same sizes every cycle: no allocation after the first
    state_copy.v = state.v;
    return true;
  }
  std::snprintf(fault_message, sizeof(fault_message),
                "the state handed to the controller is not finite (%s[%ld] = %g): refused, no plugin saw it",
                iq >= 0 ? "q" : "v", static_cast<long>(iq >= 0 ? iq : iv), iq >= 0 ? state.q[iq] : state.v[iv]);
  return false;
}

void Controller::Impl::postSolve() {
  const int n = h.n;
  // Active set back into the terms (hot start of the next cycle).
  if (warm) {
    for (auto& level : levels)
      for (Slot* t : level.terms) {
        for (int i = 0; i < t->rows; ++i) {
          const auto k = static_cast<std::size_t>(t->first_row + i);
          t->status[static_cast<std::size_t>(i)] =
              level.simple_bounds ? h.bounds.status[k] : h.levels[static_cast<std::size_t>(level.h_index)].status[k];
        }
      }
  }
  // Residuals of every term, in the term's own units (weights divided out).
  for (auto& level : levels)
    for (Slot* t : level.terms) {
      NamedVector& r = signals[static_cast<std::size_t>(t->residual_signal)];
      const int m = t->rows;
      r.size = m;
      if (m == 0) continue;
      auto res = r.data.head(m);
      if (t->bounds && level.simple_bounds) {
        for (int i = 0; i < m; ++i) {
          const double v = command[t->bound_col[static_cast<std::size_t>(i)]];
          res[i] = v - std::clamp(v, t->bound_lb[i], t->bound_ub[i]);
        }
      } else {
        const auto& g = h.levels[static_cast<std::size_t>(level.h_index)];
        res.noalias() = g.A.block(t->first_row, 0, m, n) * command.head(n);
        for (int i = 0; i < m; ++i) {
          const double a = res[i];
          const double lo = g.lb[t->first_row + i], hi = g.ub[t->first_row + i];
          const double w = t->row_scale[i];
          res[i] = w > 0.0 ? (a - std::clamp(a, std::min(lo, hi), std::max(lo, hi))) / w : 0.0;
        }
      }
    }
  const Solution sol(&command);
  for (auto& c : components) {
    try {
      c->object->afterSolve(in, sol);
    } catch (const std::exception& e) {
      message = "component '" + c->decl.name + "' threw in afterSolve(): " + e.what();
      result.message = message.c_str();
      result.status = CycleStatus::Fallback;
    }
  }
  for (auto& t : terms) {
    try {
      t->object->afterSolve(in, sol);
    } catch (const std::exception& e) {
      message = "term '" + t->decl.name + "' threw in afterSolve(): " + e.what();
      result.message = message.c_str();
      result.status = CycleStatus::Fallback;
    }
  }
  // Last command per block, for the next hot start / "last" fallback.
  for (int b = 0; b < vars.count(); ++b) {
    const auto ub = static_cast<std::size_t>(b);
    prev_size[ub] = vars[b].size;
    prev_block[ub].head(vars[b].size) = command.segment(vars[b].offset, vars[b].size);
  }
  have_prev = true;
  if (logger) {
    logger->beginCycle(result.time);  // the measured instant (in.time is later under latency compensation)
    for (std::size_t i = 0; i < signals.size(); ++i)
      logger->record(static_cast<int>(i), signals[i].data.head(signals[i].size));
    logger->endCycle();
  }
}

const CycleResult& Controller::update(const RobotState& state, double time) {
  Impl& s = *impl_;
  const auto t0 = Clock::now();
  // A non-finite measurement would turn every plugin's rows and outputs non-finite: it is refused, and
  // the plugins see the last state accepted (the robot's initial one before any).
  const bool state_ok = s.acceptState(state);
  s.in.state = state_ok ? &state : &s.state_copy;
  s.in.time = time;
  s.in.dt = s.index == 0 ? 0.0 : time - s.last_time;
  s.in.index = s.index;
  // Latency compensation: the command reaches the robot `periods` control periods from now; plan it for the
  // state and time it will act at, predicted with the commands the robot executes until then.
  if (const int periods = s.doc.latency.periods; state_ok && periods > 0 && s.index > 0 &&
                                                 s.robot->predict(state, periods, s.in.dt, s.predicted)) {
    s.in.state = &s.predicted;
    s.in.time = time + periods * s.in.dt;
  }
  s.result = CycleResult{};
  s.result.index = s.index;
  s.result.time = time;

  // A refused first state: the components still update once (on the initial state) so that their
  // outputs are defined; nothing is solved.
  bool ok = (state_ok || s.index == 0) && s.updateComponents();
  ok = ok && state_ok;
  const auto t1 = Clock::now();
  if (ok) ok = s.assembleRows();
  s.buildGuess();  // also the command of the "last" fallback policy
  const auto t2 = Clock::now();

  hqp::SolveInfo info;
  info.status = hqp::SolveStatus::InvalidInput;
  if (ok) {
    const int n = s.h.n;
    s.x.head(n) = s.guess.head(n);
#ifdef STRIDE_CORE_HAVE_LEXLS_IO
    // The dump holds the problem as the solver received it: the hot-start active set (a cold start: none,
    // the statuses of lb = ub rows only), the x guess, then the solution found.
    if (s.dump) s.dumped = s.h;
#endif
    info = s.solver.solve(s.h, s.x.head(n), s.warm);
#ifdef STRIDE_CORE_HAVE_LEXLS_IO
    if (s.dump) {
      if (!s.warm) hqp::setColdStartStatuses(s.dumped);
      const Eigen::VectorXd g = s.guess.head(n), sol = s.x.head(n);
      *s.dump << "# stride cycle " << s.index << " t=" << time << " status=" << hqp::toString(info.status)
              << " iterations=" << info.iterations << (s.warm ? " warm" : " cold") << "\n";
      hqp::writeLexls(*s.dump, s.dumped, &g, &sol);
    }
#endif
  }
  const auto t3 = Clock::now();
  s.result.solver_status = info.status;
  s.result.iterations = info.iterations;
  s.result.held_wrong_sign = info.held_wrong_sign;
  s.result.variables = s.h.n;
  s.applyPolicy(info, ok);
  if (!state_ok) s.result.message = s.fault_message;
  s.postSolve();
  const auto t4 = Clock::now();

  s.result.timing = CycleTiming{seconds(t0, t1), seconds(t1, t2), seconds(t2, t3), seconds(t3, t4), seconds(t0, t4)};
  // Over budget: reported, not interrupted (a plugin cannot be stopped safely mid-hook); the host decides.
  if (s.cycle_budget > 0.0 && s.result.timing.total > s.cycle_budget) {
    s.result.over_budget = true;
    if (s.result.status == CycleStatus::Solved) {
      std::snprintf(s.fault_message, sizeof(s.fault_message), "the cycle took %.3f ms, over its budget of %.3f ms",
                    s.result.timing.total * 1e3, s.cycle_budget * 1e3);
      s.result.message = s.fault_message;
    }
  }
  s.last_time = time;
  ++s.index;
  if (s.result.status != CycleStatus::Solved && s.on_failure) s.on_failure(s.result);
  return s.result;
}

void Controller::assemble(const RobotState& state, double time) {
  Impl& s = *impl_;
  s.in.state = &state;
  s.in.time = time;
  s.in.dt = 0.0;
  s.in.index = s.index;
  if (!s.updateComponents() || !s.assembleRows())
    throw Error(Location{s.doc.file, 0, ""}, "cannot assemble the hierarchy: " + s.message);
}

// ---- queries ------------------------------------------------------------------------------------------------

RobotState Controller::initialState() const {
  if (!impl_->robot) throw Error(Location{impl_->doc.file, 0, "/stride"}, "the hierarchy has no <robot>");
  return impl_->robot->initialState();
}

const RobotInterface* Controller::robot() const { return impl_->robot; }

const Component& Controller::componentByName(std::string_view name) const {
  std::string names;
  for (const auto& c : impl_->components) {
    if (c->decl.name == name) return *c->component;
    names += (names.empty() ? "" : ", ") + c->decl.name;
  }
  unknownName("component", name, names.empty() ? "(none)" : names);
}

ConfigError Controller::wrongComponentType(std::string_view name, const std::type_info& requested) const {
  for (const auto& c : impl_->components)
    if (c->decl.name == name)
      return ConfigError(ConfigErrorKind::WrongComponentType, c->decl.where,
                         "component '" + c->decl.name + "' is of type '" + c->decl.type + "', which does not provide " +
                             requested.name());
  return ConfigError(ConfigErrorKind::UnknownName, {}, "no component named '" + std::string(name) + "'");
}

Eigen::Ref<const Eigen::VectorXd> Controller::value(std::string_view name) const {
  const int id = impl_->vars.find(std::string(name));
  if (id < 0) unknownName("variable block", name, impl_->vars.names());
  return impl_->command.segment(impl_->vars[id].offset, impl_->vars[id].size);
}

Eigen::Ref<const Eigen::VectorXd> Controller::command() const { return impl_->command.head(impl_->h.n); }

namespace {
const NamedVector& findSignal(const std::deque<NamedVector>& signals, std::string_view q, bool output) {
  std::string names;
  for (const auto& s : signals) {
    if (s.output != output) continue;
    const std::string full = s.owner + "." + s.name;
    if (full == q) return s;
    names += (names.empty() ? "" : ", ") + full;
  }
  unknownName(output ? "output" : "signal", q, names.empty() ? "(none)" : names);
}
}  // namespace

Eigen::Ref<const Eigen::VectorXd> Controller::output(std::string_view q) const {
  const NamedVector& s = findSignal(impl_->signals, q, true);
  return s.data.head(s.size);
}
Eigen::Ref<const Eigen::VectorXd> Controller::signal(std::string_view q) const {
  const NamedVector& s = findSignal(impl_->signals, q, false);
  return s.data.head(s.size);
}
const NamedVector& Controller::namedVector(std::string_view q, bool output) const {
  return findSignal(impl_->signals, q, output);
}

// ---- run-time changes ---------------------------------------------------------------------------------------

void Controller::setParameter(std::string_view object, std::string_view parameter, const ParamValue& value) {
  Slot* s = impl_->findObject(object);
  if (!s) unknownName("term or component", object, impl_->objectNames());
  const int i = s->params.schema().find(parameter);
  if (i < 0)
    throw ConfigError(ConfigErrorKind::UnknownParameter, {},
                      "'" + s->decl.name + "' (type " + s->decl.type + ") has no parameter '" + std::string(parameter) +
                          "'; expected one of: " + s->params.schema().names() +
                          didYouMean(parameter, splitNames(s->params.schema().names())));
  const ParameterSpec& spec = s->params.schema().specs()[static_cast<std::size_t>(i)];
  if (spec.type == ParamType::Component)
    throw ConfigError(ConfigErrorKind::InvalidValue, {},
                      "'" + s->decl.name + "." + spec.name + "' is a component reference; those are fixed at load time");
  if (!spec.live)
    throw ConfigError(ConfigErrorKind::InvalidValue, {},
                      "'" + s->decl.name + "." + spec.name + "' (type " + s->decl.type +
                          ") is read at load time; only parameters declared live() change between cycles "
                          "(stride-check --describe " + s->decl.type + " marks them)");
  ParamValue converted;
  try {
    converted = convertParamValue(spec, value);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(ConfigErrorKind::WrongType, {}, "'" + s->decl.name + "." + spec.name + "': " + e.what());
  } catch (const std::domain_error& e) {
    throw ConfigError(ConfigErrorKind::InvalidValue, {}, "'" + s->decl.name + "." + spec.name + "': " + e.what());
  }
  if (spec.type == ParamType::Frame && impl_->robot && !impl_->robot->hasFrame(std::get<std::string>(converted)))
    throw ConfigError(ConfigErrorKind::UnknownFrame, {},
                      "'" + s->decl.name + "." + spec.name + "': the robot has no frame '" +
                          std::get<std::string>(converted) + "'");
  const ParamValue old = s->params.at(i);
  s->params.set(i, converted);
  try {
    s->object->onParameterChanged(spec.name);
  } catch (const std::exception& e) {
    s->params.set(i, old);
    try {
      s->object->onParameterChanged(spec.name);
    } catch (...) {
    }
    throw ConfigError(ConfigErrorKind::InvalidValue, {},
                      "'" + s->decl.name + "' rejected " + spec.name + " = " + formatParamValue(converted) + ": " + e.what());
  }
}

void Controller::setParameterText(std::string_view object, std::string_view parameter, std::string_view text) {
  Slot* s = impl_->findObject(object);
  if (!s) unknownName("term or component", object, impl_->objectNames());
  const int i = s->params.schema().find(parameter);
  if (i < 0) return setParameter(object, parameter, 0.0);  // reports the unknown parameter
  const ParameterSpec& spec = s->params.schema().specs()[static_cast<std::size_t>(i)];
  ParamValue v;
  try {
    v = parseParamValue(spec, text);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(ConfigErrorKind::WrongType, {}, "'" + s->decl.name + "." + spec.name + "': " + e.what());
  } catch (const std::domain_error& e) {
    throw ConfigError(ConfigErrorKind::InvalidValue, {}, "'" + s->decl.name + "." + spec.name + "': " + e.what());
  }
  setParameter(object, parameter, v);
}

const ParamValue& Controller::parameter(std::string_view object, std::string_view parameter) const {
  Slot* s = impl_->findObject(object);
  if (!s) unknownName("term or component", object, impl_->objectNames());
  const int i = s->params.schema().find(parameter);
  if (i < 0)
    throw ConfigError(ConfigErrorKind::UnknownParameter, {},
                      "'" + s->decl.name + "' has no parameter '" + std::string(parameter) +
                          "'; expected one of: " + s->params.schema().names() +
                          didYouMean(parameter, splitNames(s->params.schema().names())));
  return s->params.at(i);
}

const ParameterSchema& Controller::schema(std::string_view object) const {
  Slot* s = impl_->findObject(object);
  if (!s) unknownName("term or component", object, impl_->objectNames());
  return s->params.schema();
}

const std::string& Controller::typeName(std::string_view object) const {
  Slot* s = impl_->findObject(object);
  if (!s) unknownName("term or component", object, impl_->objectNames());
  return s->decl.type;
}

void Controller::setActive(std::string_view term, bool active) {
  Slot* s = impl_->findTerm(term);
  if (!s) unknownName("term", term, impl_->objectNames());
  s->active = active;
}

bool Controller::active(std::string_view term) const {
  Slot* s = impl_->findTerm(term);
  if (!s) unknownName("term", term, impl_->objectNames());
  return s->active;
}

void Controller::setWeight(std::string_view term, double weight) {
  Slot* s = impl_->findTerm(term);
  if (!s) unknownName("term", term, impl_->objectNames());
  if (!(weight > 0.0) || !std::isfinite(weight))
    throw ConfigError(ConfigErrorKind::InvalidValue, {}, "weight of '" + s->decl.name + "' must be finite and > 0");
  s->weight = weight;
}

void Controller::setLevelWeight(std::string_view level, double weight) {
  std::string names;
  for (auto& l : impl_->levels) {
    names += (names.empty() ? "" : ", ") + l.name;
    if (l.name != level) continue;
    if (!(weight > 0.0) || !std::isfinite(weight))
      throw ConfigError(ConfigErrorKind::InvalidValue, {}, "weight of level '" + l.name + "' must be finite and > 0");
    l.weight = weight;
    return;
  }
  unknownName("level", level, names);
}

void Controller::measureTermTimes(bool on) { impl_->measure_terms = on; }

void Controller::onFailure(std::function<void(const CycleResult&)> callback) { impl_->on_failure = std::move(callback); }

void Controller::setLogger(Logger* logger) {
  impl_->logger = logger;
  if (logger)
    for (std::size_t i = 0; i < impl_->signals.size(); ++i) logger->declare(static_cast<int>(i), impl_->signals[i]);
}

void Controller::setProblemDump(std::ostream* out) {
#ifndef STRIDE_CORE_HAVE_LEXLS_IO
  if (out) throw Error({}, "this build has no LexLS writer (stride/hqp/lexls_io.hpp)");
#endif
  impl_->dump = out;
}

const hqp::Hierarchy& Controller::hierarchy() const { return impl_->h; }
const hqp::Solver& Controller::solver() const { return impl_->solver; }
const CycleResult& Controller::lastResult() const { return impl_->result; }

std::vector<LevelSummary> Controller::levels() const {
  std::vector<LevelSummary> out;
  for (const auto& l : impl_->levels) {
    LevelSummary s;
    s.name = l.name;
    s.weight = l.weight;
    if (l.simple_bounds) {
      s.bounds = impl_->h.bounds.count;
    } else {
      const auto& g = impl_->h.levels[static_cast<std::size_t>(l.h_index)];
      for (int i = 0; i < g.rows; ++i) (g.lb[i] == g.ub[i] ? s.equalities : s.inequalities)++;
    }
    for (const Slot* t : l.terms)
      s.terms.push_back({t->decl.name, t->decl.type, t->active, t->bounds, t->rows, t->max_rows, t->weight,
                         t->assembly_time});
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<VariableSummary> Controller::variables() const {
  std::vector<VariableSummary> out;
  for (int b = 0; b < impl_->vars.count(); ++b) {
    const auto& v = impl_->vars[b];
    out.push_back({v.name, v.owner, v.size, v.max_size, v.offset});
  }
  return out;
}

std::vector<std::string> Controller::componentOrder() const {
  std::vector<std::string> out;
  for (const auto& c : impl_->components) out.push_back(c->decl.name);
  return out;
}

std::vector<const NamedVector*> Controller::namedVectors() const {
  std::vector<const NamedVector*> out;
  for (const auto& s : impl_->signals) out.push_back(&s);
  return out;
}

}  // namespace stride::core
