#include "stride/walking/recoverable_impulse.hpp"

#include "stride/walking/point_mass.hpp"
#include "stride/walking/swing_foot.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace stride::walking {

namespace {

Eigen::Matrix2d rotation(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return (Eigen::Matrix2d() << c, -s, s, c).finished();
}

const char* statusText(const hqp::SolveInfo& info) { return hqp::toString(info.status); }

}  // namespace

// ---- nominal walk ------------------------------------------------------------------------------

struct NominalWalk::Loop {
  PreviewHorizon horizon;
  PointMassPreview preview;
  PreviewInput input;
  hqp::Hierarchy h;
  hqp::Solver solver;
  Eigen::VectorXd x;
  TouchdownFreeze freeze;
  std::map<int, Eigen::Vector2d> world;  // absolute footstep → world position, once on the ground
  int last_support = 0;
  Eigen::Vector2d last_next_step = Eigen::Vector2d::Zero();
  Eigen::Vector3d cx = Eigen::Vector3d::Zero(), cy = Eigen::Vector3d::Zero();  // (c, ċ, c̈) per axis

  explicit Loop(const WalkingModel& m)
      : preview(m.sampling.samples, m.preview), freeze(m.touchdown_freeze) {
    solver.settings().max_iterations = 1000;
  }
};

NominalWalk::NominalWalk(const WalkingModel& model)
    : model_(model), schedule_(model.timing, model.sampling), loop_(std::make_unique<Loop>(model)) {
  if (!(model.control_period > 0.0)) throw std::invalid_argument("NominalWalk: control_period must be > 0");
  if (!(model.mass > 0.0)) throw std::invalid_argument("NominalWalk: mass must be > 0");
  Loop& L = *loop_;
  schedule_.reserve(L.horizon);
  reservePreviewHierarchy(model.sampling.samples, model.preview.max_steps, L.h);
  L.solver.reserve(L.h);
  L.x.setZero(2 + 2 * model.sampling.samples + 2 * model.preview.max_steps);
  const GaitState g0 = schedule_.state(0.0);
  const Eigen::Vector2d first = g0.support_foot == Foot::Left ? model.left_sole : model.right_sole;
  L.world[0] = 0.5 * (model.left_sole + model.right_sole);
  L.world[1] = first;
  L.input.com_height = model.com_height;
  L.input.support_yaw = L.input.previous_support_yaw = model.yaw;
  L.input.step_yaw.resize(0);
  L.input.first_step_on_ground = rotation(model.yaw).transpose() * (first - L.world[0]);
  L.cx(0) = model.com.x();
  L.cy(0) = model.com.y();
}

NominalWalk::~NominalWalk() = default;

void NominalWalk::step() {
  Loop& L = *loop_;
  const double t = static_cast<double>(cycles_.size()) * model_.control_period;
  schedule_.horizon(t, L.horizon);
  const GaitState& g = L.horizon.now;
  if (g.support_step != L.last_support) {  // touchdown: the footstep lands where the last plan put it
    if (g.support_step >= 2)
      L.world[g.support_step] = L.world[L.last_support] + rotation(model_.yaw) * L.last_next_step;
    L.last_support = g.support_step;
  }
  PreviewInput& in = L.input;
  in.com_position = Eigen::Vector2d(L.cx(0), L.cy(0));
  in.com_velocity = Eigen::Vector2d(L.cx(1), L.cy(1));
  in.support_position = L.world[g.support_step];
  in.previous_support_position = L.world[std::max(g.support_step - 1, 0)];
  in.freeze_next_step = L.freeze.update(g, L.last_next_step);
  in.frozen_next_step = L.freeze.value();
  L.preview.update(L.horizon, in);
  PreviewObjectives objectives = model_.objectives;
  objectives.previous_acceleration = Eigen::Vector2d(L.cx(2), L.cy(2));
  buildPreviewHierarchy(L.preview, objectives, L.h);
  const hqp::SolveInfo info = L.solver.solve(L.h, L.x.head(L.h.n), false);
  if (info.status != hqp::SolveStatus::Solved)
    throw std::runtime_error("NominalWalk: the preview of the nominal walk at t = " + std::to_string(t) +
                             " s ended " + statusText(info) + ": " + L.solver.lastMessage());
  const Eigen::VectorXd v = L.x.head(L.h.n);
  if (L.preview.steps() >= 1) L.last_next_step = v.segment<2>(L.preview.stepColumn(1));

  WalkState s;
  s.time = t;
  s.gait = g;
  s.com_position = in.com_position;
  s.com_velocity = in.com_velocity;
  s.com_acceleration = v.head<2>();
  s.support = in.support_position;
  s.previous_support = in.previous_support_position;
  s.yaw = model_.yaw;
  s.first_step_on_ground = in.first_step_on_ground;
  s.frozen = in.freeze_next_step;
  s.frozen_next_step = in.frozen_next_step;
  s.planned_next_step = L.last_next_step;
  cycles_.push_back(s);

  // The first interval's CoP velocity, held until the next cycle (as a whole body tracking the preview).
  const double w = L.preview.omega(), T1 = L.horizon.samples[0].interval;
  const Eigen::VectorXd Z = L.preview.copWorld().evaluate(v);
  Eigen::Vector2d zdot;
  for (int a = 0; a < 2; ++a) {
    Eigen::Vector3d& c = a == 0 ? L.cx : L.cy;
    c(2) = v(a);
    zdot(a) = (Z(a) - (c(0) - c(2) / (w * w))) / T1;
    c = intervalStateMatrix(model_.control_period, w) * c + intervalInputVector(model_.control_period, w) * zdot(a);
  }
  cop_velocity_.push_back(zdot);
}

WalkState NominalWalk::standingState(double t) const {
  WalkState s;
  s.time = t;
  s.standing = true;
  s.gait = schedule_.state(0.0);
  s.com_position = model_.com;
  s.support = s.previous_support = 0.5 * (model_.left_sole + model_.right_sole);
  s.yaw = model_.yaw;
  const Eigen::Vector2d first = s.gait.support_foot == Foot::Left ? model_.left_sole : model_.right_sole;
  s.first_step_on_ground = rotation(model_.yaw).transpose() * (first - s.support);
  return s;
}

WalkState NominalWalk::at(double t) {
  if (!(t >= 0.0)) throw std::invalid_argument("NominalWalk::at: schedule time must be >= 0, got " + std::to_string(t));
  if (model_.on_demand) return standingState(t);
  const auto i = static_cast<std::size_t>(std::floor(t / model_.control_period + 1e-9));
  while (cycles_.size() <= i) step();
  const WalkState& c = cycles_[i];
  WalkState s = c;
  s.time = t;
  const double tau = t - c.time, w = pendulumFrequency(model_.preview.gravity, model_.com_height);
  for (int a = 0; a < 2; ++a) {
    const Eigen::Vector3d x0(c.com_position(a), c.com_velocity(a), c.com_acceleration(a));
    const Eigen::Vector3d x = intervalStateMatrix(tau, w) * x0 + intervalInputVector(tau, w) * cop_velocity_[i](a);
    s.com_position(a) = x(0);
    s.com_velocity(a) = x(1);
    s.com_acceleration(a) = x(2);
  }
  s.gait = schedule_.state(t);
  if (s.gait.support_step != c.gait.support_step) {  // a touchdown between the cycle and t
    s.previous_support = c.support;
    s.support = c.support + rotation(model_.yaw) * (c.frozen ? c.frozen_next_step : c.planned_next_step);
  }
  const bool near = s.gait.phase == Phase::Single && s.gait.step_remaining < model_.touchdown_freeze;
  s.frozen = near;
  if (near && !(c.frozen && c.gait.support_step == s.gait.support_step)) s.frozen_next_step = c.planned_next_step;
  if (!near) s.frozen_next_step.setZero();
  return s;
}

// ---- feasibility -------------------------------------------------------------------------------

RecoveryProblem::RecoveryProblem(const WalkingModel& model)
    : model_(model), schedule_(model.timing, model.sampling), preview_(model.sampling.samples, model.preview) {
  if (!(model.mass > 0.0)) throw std::invalid_argument("RecoveryProblem: mass must be > 0");
  schedule_.reserve(horizon_);
  reserveFeasibilityHierarchy(model.sampling.samples, model.preview.max_steps, h_);
  solver_.settings().max_iterations = 1000;
  solver_.reserve(h_);
  x_.setZero(2 + 2 * model.sampling.samples + 2 * model.preview.max_steps);
  input_.com_height = model.com_height;
  input_.support_yaw = input_.previous_support_yaw = model.yaw;
  input_.step_yaw.resize(0);
}

RecoveryProblem::~RecoveryProblem() = default;

void RecoveryProblem::updatePreview(const WalkState& s, const Eigen::Vector2d& com_velocity) {
  if (s.standing) schedule_.standingHorizon(s.time, horizon_);
  else schedule_.horizon(s.time, horizon_);
  input_.com_position = s.com_position;
  input_.com_velocity = com_velocity;
  input_.support_position = s.support;
  input_.previous_support_position = s.previous_support;
  input_.support_yaw = input_.previous_support_yaw = s.yaw;
  input_.first_step_on_ground = s.first_step_on_ground;
  input_.freeze_next_step = s.frozen;
  input_.frozen_next_step = s.frozen_next_step;
  preview_.update(horizon_, input_);
}

double RecoveryProblem::horizonLength(const WalkState& s) {
  if (s.standing) schedule_.standingHorizon(s.time, horizon_);
  else schedule_.horizon(s.time, horizon_);
  return horizon_.samples.back().time - s.time;
}

Feasibility RecoveryProblem::check(const WalkState& s, const Eigen::Vector2d& impulse, double pulse, bool warm) {
  if (!(pulse >= 0.0)) throw std::invalid_argument("RecoveryProblem::check: pulse must be >= 0 s");
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  if (pulse == 0.0) {
    updatePreview(s, s.com_velocity + impulse / model_.mass);
  } else {
    updatePreview(s, s.com_velocity);
    const double H = horizon_.samples.back().time - s.time;
    if (pulse > H)
      throw std::invalid_argument("RecoveryProblem::check: a pulse of " + std::to_string(pulse) +
                                  " s outlasts the preview horizon (" + std::to_string(H) + " s)");
    const double w = preview_.omega();
    target = -w * pushCapturePoint(impulse, pulse, H, model_.mass, w);
  }
  buildFeasibilityHierarchy(preview_, target, h_);
  const hqp::SolveInfo info = solver_.solve(h_, x_.head(h_.n), warm);
  if (info.status != hqp::SolveStatus::Solved)
    throw std::runtime_error(std::string("RecoveryProblem::check: the recovery level at t = ") +
                             std::to_string(s.time) + " s ended " + statusText(info) + ": " + solver_.lastMessage());
  Feasibility f;
  f.residual = std::sqrt(solver_.violationNormSq(1));
  f.feasible = f.residual <= kFeasibilityTolerance;
  f.iterations = info.iterations;
  return f;
}

void RecoveryProblem::setComHeight(double com_height) {
  if (!(com_height > 0.0)) throw std::invalid_argument("RecoveryProblem::setComHeight: c_z must be > 0");
  model_.com_height = input_.com_height = com_height;
}

void RecoveryProblem::setFirstSwing(Foot first_swing) {
  model_.timing.first_swing = first_swing;
  schedule_ = StepSchedule(model_.timing, model_.sampling);
}

WalkState advancedState(const StepSchedule& schedule, const WalkState& s, double advance) {
  WalkState a = s;
  a.time = s.time + advance;
  a.gait = schedule.state(a.time);
  return a;
}

WalkState RecoveryProblem::walkStart(const WalkState& standing, Foot swing) const {
  WalkState w = standing;
  w.standing = false;
  w.time = model_.timing.initial_double_support - model_.step_lead;
  w.gait = schedule_.state(w.time);  // schedule_ lifts `swing` first (setFirstSwing)
  const Foot support = opposite(swing);
  // Footstep 1 (the first support foot, on the ground): the soles keep the stance of the model's start.
  const Eigen::Vector2d offset = 0.5 * (model_.left_sole - model_.right_sole);
  const Eigen::Vector2d first = standing.support + (support == Foot::Left ? offset : Eigen::Vector2d(-offset));
  w.first_step_on_ground = rotation(standing.yaw).transpose() * (first - standing.support);
  return w;
}

Recovery RecoveryProblem::recover(const WalkState& s, const Eigen::Vector2d& impulse, double pulse, bool warm) {
  Recovery r;
  r.best = check(s, impulse, pulse, warm);
  r.checks = 1;
  r.feasible = r.best.feasible;
  if (s.standing) {
    if (r.feasible || !model_.on_demand) return r;
    const Foot first = model_.timing.first_swing;
    for (const Foot swing : {Foot::Left, Foot::Right}) {
      setFirstSwing(swing);
      const Feasibility f = check(walkStart(s, swing), impulse, pulse);
      ++r.checks;
      if (f.feasible) {
        r.best = f;
        r.feasible = true;
        break;
      }
    }
    setFirstSwing(first);
    return r;
  }
  const StepTimingAdaptation& a = model_.adaptation;
  const double room = s.gait.step_remaining - a.min_remaining;  // the most the touchdown may come earlier
  if (r.feasible || !a.enabled || s.gait.phase != Phase::Single || s.frozen || !(room > 0.0)) return r;
  for (int k = 1; k * a.resolution <= room + 1e-9; ++k) {
    const double advance = k * a.resolution;
    const Feasibility f = check(advancedState(schedule_, s, advance), impulse, pulse);
    ++r.checks;
    if (f.feasible || f.residual < r.best.residual) {
      r.best = f;
      r.advance = advance;
    }
    if (f.feasible) break;
  }
  r.feasible = r.best.feasible;
  return r;
}

Eigen::Vector2d pushCapturePoint(const Eigen::Vector2d& impulse, double pulse, double horizon, double mass,
                                 double omega) {
  const double wp = omega * pulse;
  // ξ_w(t + P) = J/(mω) · (e^{ωP} − 1)/(ωP); the impulse is its limit P → 0.
  const double growth = pulse > 0.0 ? std::expm1(wp) / wp : 1.0;
  return impulse / (mass * omega) * growth * std::exp(omega * (horizon - pulse));
}

RecoverableImpulse recoverableImpulse(RecoveryProblem& problem, const WalkState& s, const Eigen::Vector2d& direction,
                                      double pulse, double resolution, double max) {
  if (!(resolution > 0.0) || !(max > 0.0))
    throw std::invalid_argument("recoverableImpulse: resolution and max must be > 0");
  if (!(direction.norm() > 0.0)) throw std::invalid_argument("recoverableImpulse: direction must be nonzero");
  const Eigen::Vector2d d = direction.normalized();
  RecoverableImpulse r;
  const auto feasible = [&](double J) {
    const Recovery f = problem.recover(s, J * d, pulse);
    r.solves += f.checks;
    if (f.feasible) r.max_residual_feasible = std::max(r.max_residual_feasible, f.best.residual);
    return f.feasible;
  };
  if (!feasible(0.0)) {
    r.nominal_feasible = false;
    return r;
  }
  if (feasible(max)) {
    r.capped = true;
    r.jstar = max;
    return r;
  }
  double lo = 0.0, hi = max;  // feasible(lo), !feasible(hi): the feasible J form an interval (convexity)
  while (hi - lo > resolution) {
    const double mid = 0.5 * (lo + hi);
    (feasible(mid) ? lo : hi) = mid;
  }
  r.jstar = lo;
  return r;
}

}  // namespace stride::walking
