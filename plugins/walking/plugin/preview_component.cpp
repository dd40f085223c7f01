#include "preview_component.hpp"


#include <stride/model/model.hpp>
#include <stride/walking/parameters.hpp>
#include <stride/walking/point_mass.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stride::walking::plugin {

using namespace stride::core;

namespace {

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace

PreviewComponent::Parameters PreviewComponent::declare(ParameterSchema& s) {
  return {
      .robot = s.component<RobotModel>("robot").value("robot").doc("the robot (CoM state and sole frames)"),
      .schedule = s.component<ScheduleComponent>("schedule").value("schedule").doc("the step_schedule component"),
      .com_height = s.real("com_height").value(0.0).min(0.0).unit("m")
                        .doc("c_z of the point-mass model; 0 = the CoM height measured at the first cycle"),
      .gravity = s.real("gravity").value(9.81).positive().unit("m/s^2").doc("|g| of the point-mass model"),
      .cop_half_length = s.real("cop_half_length").value(0.0686).positive().unit("m")
                             .doc("eq. 11: |x| bound of the CoP in single support, sole frame"),
      .cop_half_width = s.real("cop_half_width").value(0.029).positive().unit("m")
                            .doc("eq. 11: |y| bound of the CoP in single support, sole frame"),
      .cop_double_half_length = s.real("cop_double_half_length").value(0.0686).positive().unit("m")
                                    .doc("eq. 11: |x| bound in the initial double support (mid frame)"),
      .cop_double_half_width = s.real("cop_double_half_width").value(0.124).positive().unit("m")
                                   .doc("eq. 11: |y| bound in the initial double support (mid frame)"),
      .step_x_min = s.real("step_x_min").value(-0.2).unit("m")
                        .doc("eq. 12: lower bound of a step along the previous foot's x"),
      .step_x_max = s.real("step_x_max").value(0.2).unit("m")
                        .doc("eq. 12: upper bound of a step along the previous foot's x (>= step_x_min)"),
      .step_lateral_min = s.real("step_lateral_min").value(0.19).unit("m")
                              .doc("eq. 12: least lateral distance to the previous foot"),
      .step_lateral_max = s.real("step_lateral_max").value(0.30).unit("m")
                              .doc("eq. 12: largest lateral distance to the previous foot (>= step_lateral_min)"),
      .sole_center = s.vector("sole_center").value(Eigen::VectorXd(Eigen::VectorXd::Zero(2))).fixedSize(2).unit("m")
                         .doc("eq. 21: CoP-centering target in the left sole frame (y mirrored for the right sole)"),
      .max_steps = s.integer("max_steps").value(4).range(2, 8).doc("capacity of K, the footsteps in the horizon"),
      .step_height = s.real("step_height").value(0.07).positive().unit("m").live()
                         .doc("eq. 16: apex of the swing foot above the ground"),
      .ground_height = s.real("ground_height").value(0.0).unit("m").live()
                           .doc("eq. 16: height of the ground the swing foot lands on"),
      .touchdown_freeze = s.real("touchdown_freeze").value(0.05).positive().unit("s")
                              .doc("footstep adaptation frozen (and the swing cubic played feed-forward) this long "
                                   "before touchdown"),
      .heading_frame = s.string("heading_frame").value("")
                           .doc("extension: footstep headings turn toward this frame's yaw (e.g. torso), max_step_turn "
                                "per step; empty = the paper's fixed orientation"),
      .step_timing = s.choice("step_timing", stepTimingWords()).value("fixed")
                         .doc("extension: fixed (the paper) or adaptive — the current step lands earlier when only a "
                              "shorter step has a recovery"),
      .min_step_remaining = s.real("min_step_remaining").value(0.3).unit("s")
                                .doc("extension, adaptive timing: shortest time to touchdown an advance may leave "
                                     "(> touchdown_freeze)"),
      .timing_resolution = s.real("timing_resolution").value(0.1).positive().unit("s")
                               .doc("extension, adaptive timing: spacing of the advances tried (a multiple of the "
                                    "schedule's sampling_period under shrink_first_interval)"),
      .stand_margin = s.real("stand_margin").value(0.03).min(0.0).unit("m")
                          .doc("steps on demand: a step is demanded when the capture point leaves the standing CoP box "
                               "(standing has no recovery then); the robot stands again only with it this far inside "
                               "the box (below its half sizes)"),
      .stand_stagger = s.real("stand_stagger").value(0.05).min(0.0).unit("m")
                           .doc("steps on demand: the robot stands again only with its soles at most this far apart "
                                "along x"),
      .max_step_turn = s.real("max_step_turn").value(0.3).min(0.0).unit("rad")
                           .doc("extension: largest yaw change from one footstep to the next"),
      .external_force = s.choice("external_force", externalForceWords()).value("off")
                            .doc("extension: off (the paper) or estimated — the force a push still exerts, read "
                                 "from the motion the last command did not produce, fed to the preview"),
      .external_force_filter = s.real("external_force_filter").value(0.01).positive().unit("s").live()
                                   .doc("extension, estimated force: time constant of the estimate's filter"),
      .external_force_threshold = s.real("external_force_threshold").value(0.2).min(0.0).unit("m/s^2").live()
                                      .doc("extension, estimated force: estimates below this (per unit mass) count "
                                           "as tracking error; larger ones are shrunk by it"),
      .external_force_decay = s.real("external_force_decay").value(0.1).positive().unit("s").live()
                                  .doc("extension, estimated force: the preview expects the force to decay as "
                                       "e^(-t/decay); inf = held over the horizon"),
      .external_force_timing = s.boolean("external_force_timing").value(false).live()
                                   .doc("extension, estimated force with adaptive timing: the step-timing test also "
                                        "expects the force's remaining impulse (m a decay, over decay)")};
}

PreviewParameters PreviewComponent::previewParameters(SetupContext& ctx, const Parameters& p) {
  PreviewParameters pp;
  pp.gravity = *ctx.get(p.gravity);
  pp.cop.single_half_length = *ctx.get(p.cop_half_length);
  pp.cop.single_half_width = *ctx.get(p.cop_half_width);
  pp.cop.double_half_length = *ctx.get(p.cop_double_half_length);
  pp.cop.double_half_width = *ctx.get(p.cop_double_half_width);
  pp.footsteps.x_min = *ctx.get(p.step_x_min);
  pp.footsteps.x_max = *ctx.get(p.step_x_max);
  pp.footsteps.lateral_min = *ctx.get(p.step_lateral_min);
  pp.footsteps.lateral_max = *ctx.get(p.step_lateral_max);
  pp.sole_center = ctx.get(p.sole_center)->head<2>();
  pp.max_steps = *ctx.get(p.max_steps);
  if (pp.footsteps.x_min > pp.footsteps.x_max) ctx.fail(p.step_x_max, "must be >= step_x_min");
  if (pp.footsteps.lateral_min > pp.footsteps.lateral_max) ctx.fail(p.step_lateral_max, "must be >= step_lateral_min");
  return pp;
}

PreviewComponent::PreviewComponent(SetupContext& ctx, const Parameters& p)
    : PreviewComponent(ctx, p, previewParameters(ctx, p)) {}

PreviewComponent::PreviewComponent(SetupContext& ctx, const Parameters& p, const PreviewParameters& pp)
    : robot_(ctx.get(p.robot)),
      schedule_(ctx.get(p.schedule)),
      preview_{PointMassPreview(schedule_.schedule().sampling().samples, pp),
               PointMassPreview(schedule_.schedule().sampling().samples, pp)},
      com_height_(*ctx.get(p.com_height)),
      freeze_(*ctx.get(p.touchdown_freeze)),
      step_height_(ctx.get(p.step_height)),
      ground_height_(ctx.get(p.ground_height)),
      min_remaining_(*ctx.get(p.touchdown_freeze)),
      gravity_(*ctx.get(p.gravity)),
      standing_box_(pp.cop),
      stand_margin_(*ctx.get(p.stand_margin)),
      stand_stagger_(*ctx.get(p.stand_stagger)),
      max_step_turn_(*ctx.get(p.max_step_turn)) {
  checkStanding(ctx, p);
  useHeadingFrame(ctx, p);
  makeRecovery(ctx, p, pp);
  makeObserver(ctx, p);
  for (int i = 0; i < 2; ++i) sole_frame_[static_cast<std::size_t>(i)] = robot_.useFrame(schedule_.surface(i).frame);
  for (auto& h : horizon_) schedule_.schedule().reserve(h);
  schedule_.schedule().horizon(0.0, horizon_[0]);
  declareBlocksAndSignals(ctx, p);
}

void PreviewComponent::checkStanding(SetupContext& ctx, const Parameters& p) const {
  if (stand_margin_ >= std::min(standing_box_.double_half_length, standing_box_.double_half_width))
    ctx.fail(p.stand_margin, "must be below the standing CoP box's half sizes (cop_double_half_*)");
}

void PreviewComponent::useHeadingFrame(SetupContext& ctx, const Parameters& p) {
  const std::string& f = *ctx.get(p.heading_frame);
  if (f.empty()) return;
  if (!robot_.model().hasFrame(f)) ctx.fail(p.heading_frame, "'" + f + "' is not a frame of the robot");
  heading_frame_ = static_cast<int>(robot_.useFrame(f));
}

void PreviewComponent::makeRecovery(SetupContext& ctx, const Parameters& p, const PreviewParameters& pp) {
  StepTimingAdaptation a;
  a.enabled = adaptiveTimingNamed(*ctx.get(p.step_timing));
  a.min_remaining = *ctx.get(p.min_step_remaining);
  a.resolution = *ctx.get(p.timing_resolution);
  if (!(a.min_remaining > min_remaining_))
    ctx.fail(p.min_step_remaining, "(" + std::to_string(a.min_remaining) + " s) must exceed touchdown_freeze (" +
                                       std::to_string(min_remaining_) +
                                       " s): the timing is chosen before the landing point is frozen");
  if (!a.enabled) return;
  const PreviewSampling& sampling = schedule_.schedule().sampling();
  const double steps = a.resolution / sampling.period;
  if (sampling.policy == SamplingPolicy::ShrinkFirstInterval && std::abs(steps - std::round(steps)) > 1e-9)
    ctx.fail(p.timing_resolution, "(" + std::to_string(a.resolution) + " s) must be a multiple of the schedule's "
             "sampling_period (" + std::to_string(sampling.period) + " s) under shrink_first_interval");
  WalkingModel m;
  m.timing = schedule_.schedule().timing();
  m.sampling = sampling;
  m.preview = pp;
  m.com_height = com_height_ > 0.0 ? com_height_ : 1.0;  // measured ones are set at the first cycle
  m.mass = totalMass(robot_.model());
  m.touchdown_freeze = min_remaining_;
  m.adaptation = a;
  recovery_ = std::make_unique<RecoveryProblem>(m);
}

void PreviewComponent::makeObserver(SetupContext& ctx, const Parameters& p) {
  if (!externalForceEstimatedNamed(*ctx.get(p.external_force))) return;
  external_filter_ = ctx.get(p.external_force_filter);
  external_threshold_ = ctx.get(p.external_force_threshold);
  external_decay_ = ctx.get(p.external_force_decay);
  external_timing_ = ctx.get(p.external_force_timing);
  observer_ = std::make_unique<ExternalForceObserver>(ExternalForceObserverParameters{*external_filter_, *external_threshold_});
  mass_ = totalMass(robot_.model());
  // World xy, per unit mass: the estimate the preview was given this cycle.
  external_signal_ = ctx.declareSignal("external_acceleration", 2, "m/s^2");
  const int nv = robot_.model().nv;
  last_v_.setZero(nv);
  last_qdd_.setZero(nv);
  unexplained_.setZero(nv);
}

void PreviewComponent::observeExternalForce(const CycleInput& in) {
  if (!observer_) return;
  observer_->setParameters({*external_filter_, *external_threshold_});  // live
  if (has_previous_) {  // the generalized acceleration the last command did not produce, at the CoM
    const RobotState& s = robot_.state();
    unexplained_ = (s.v - last_v_) / in.dt - last_qdd_;
    observer_->update(in.dt, (robot_.data().com_jacobian.topRows<2>() * unexplained_));
  }
  input_.external_acceleration = observer_->estimate();
  input_.external_decay = *external_decay_;
  external_signal_.value() = observer_->estimate();
}

void PreviewComponent::declareBlocksAndSignals(SetupContext& ctx, const Parameters& p) {
  const int N = preview_[0].samples(), kmax = *ctx.get(p.max_steps);
  if (horizon_[0].steps > kmax) ctx.fail(p.max_steps, "is below the footsteps of the horizon");
  const int nmax = 2 + 2 * N + 2 * kmax;
  com_acc_ = ctx.declareVariable("com_acc", 2, 2);
  cop_ = ctx.declareVariable("cop", 2 * N, 2 * N);
  footsteps_ = ctx.declareVariable("footsteps", 2 * kmax, 2 * horizon_[0].steps);
  reserveSwingFootRows(swing_, nmax);
  last_solution_.setZero(nmax);
  guess_.setZero(nmax);
  input_.step_yaw.resize(0);
  planned_cop_ = ctx.declareSignal("planned_cop", 2, "m");
  next_footstep_ = ctx.declareSignal("next_footstep", 2, "m");
  capture_point_ = ctx.declareSignal("capture_point", 2, "m");
  support_signal_ = ctx.declareSignal("support", 2, "m");
  // Every planned footstep, in landing order: world x, y [m] and the surface that lands there (0 left,
  // 1 right), 3K values (K changes with the phase). Lets a host tell which planned step a landing was.
  planned_footsteps_ = ctx.declareSignal("planned_footsteps", 3 * kmax, "m, m, surface");
  touchdown_advance_ = ctx.declareSignal("touchdown_advance", 2, "s");
}

Eigen::Vector2d PreviewComponent::solePosition(Foot f) const {
  return robot_.data().frame_translation[sole_frame_[static_cast<std::size_t>(surfaceOf(f))]].head<2>();
}

double PreviewComponent::soleYaw(Foot f) const {
  return yawOf(robot_.data().frame_rotation[sole_frame_[static_cast<std::size_t>(surfaceOf(f))]]);
}

void PreviewComponent::trackSupport(const GaitState& g) {
  if (g.support_step == support_step_) return;
  const Eigen::Vector2d previous = support_position_;
  const double previous_yaw = support_yaw_;
  if (g.support_step == 0) {  // standing start: the mid frame, footstep 1 on the ground
    const Eigen::Vector2d first = solePosition(g.support_foot), other = solePosition(opposite(g.support_foot));
    support_position_ = 0.5 * (first + other);
    support_yaw_ = soleYaw(g.support_foot);
    const double c = std::cos(support_yaw_), s = std::sin(support_yaw_);
    const Eigen::Vector2d d = first - support_position_;
    input_.first_step_on_ground = Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  } else {  // a touchdown (or the first single support): the support sole as measured now
    support_position_ = solePosition(g.support_foot);
    support_yaw_ = soleYaw(g.support_foot);
  }
  if (support_step_ < 0) {
    input_.previous_support_position = support_position_;
    input_.previous_support_yaw = support_yaw_;
  } else {
    input_.previous_support_position = previous;
    input_.previous_support_yaw = previous_yaw;
  }
  support_step_ = g.support_step;
}

void PreviewComponent::adaptTiming() {
  cycle_advance_ = 0.0;
  const GaitState& g = horizon_[cur_].now;
  if (g.phase != Phase::Single) return;  // in a double support an advance cuts the CoP's transfer short
  WalkState s;
  s.time = schedule_.scheduleTime();
  s.gait = g;
  s.com_position = com_.head<2>();
  s.com_velocity = com_velocity_.head<2>();
  s.support = support_position_;
  s.previous_support = input_.previous_support_position;
  s.yaw = support_yaw_;
  s.first_step_on_ground = input_.first_step_on_ground;
  // external_force_timing: an estimated force still acting is the model's pulse, its remaining impulse
  // m a τ over τ.
  const double pulse = observer_ && *external_timing_ ? std::min(*external_decay_, 0.5) : 0.0;
  const Eigen::Vector2d impulse = pulse > 0.0 ? Eigen::Vector2d(mass_ * pulse * input_.external_acceleration)
                                              : Eigen::Vector2d::Zero();
  const Recovery r = recovery_->recover(s, impulse, impulse.isZero() ? 0.0 : pulse, /*warm=*/true);
  if (r.advance <= 0.0) return;
  schedule_.advance(r.advance);
  horizon_[cur_] = schedule_.horizon();
  cycle_advance_ = r.advance;
}

void PreviewComponent::changeGait(double time) {
  const GaitState& g = horizon_[cur_].now;
  const double w = pendulumFrequency(gravity_, com_height_);
  const Eigen::Vector2d xi = com_.head<2>() + com_velocity_.head<2>() / w;
  const Eigen::Vector2d l = solePosition(Foot::Left), r = solePosition(Foot::Right);
  const double yaw = soleYaw(g.support_foot), c = std::cos(yaw), sn = std::sin(yaw);
  const auto local = [&](const Eigen::Vector2d& v) { return Eigen::Vector2d(c * v.x() + sn * v.y(), -sn * v.x() + c * v.y()); };
  const Eigen::Vector2d offset = local(xi - 0.5 * (l + r));  // capture point in the mid frame
  const auto inside = [&](double margin) {
    return std::abs(offset.x()) <= standing_box_.double_half_length - margin &&
           std::abs(offset.y()) <= standing_box_.double_half_width - margin;
  };
  if (schedule_.standing()) {
    if (inside(0.0)) return;
    schedule_.demandStep(time, offset.y() >= 0.0 ? Foot::Left : Foot::Right);
    if (recovery_) recovery_->setFirstSwing(schedule_.schedule().timing().first_swing);
    support_step_ = -1;  // a new walk: footstep 0 is the mid frame of the soles as they stand now
  } else {
    if (g.phase != Phase::Double || g.support_step < 2) return;
    if (std::abs(local(l - r).x()) > stand_stagger_ || !inside(stand_margin_)) return;
    schedule_.stand();
  }
  horizon_[cur_] = schedule_.horizon();
}

void PreviewComponent::update(const CycleInput& in) {
  if (cycle_ > 0) cur_ = 1 - cur_;
  horizon_[cur_] = schedule_.horizon();  // same capacities: no allocation
  const stride::Data& d = robot_.data();
  const RobotState& s = robot_.state();
  com_ = d.com;
  com_velocity_.noalias() = d.com_jacobian * s.v;
  if (com_height_ <= 0.0) {
    com_height_ = com_.z();
    if (recovery_) recovery_->setComHeight(com_height_);
  }
  observeExternalForce(in);
  if (schedule_.onDemand()) changeGait(in.time);
  trackSupport(horizon_[cur_].now);
  if (recovery_) adaptTiming();  // keeps the support step: an advance never passes the touchdown
  shift_ = cycle_ > 0 ? StepSchedule::shift(horizon_[1 - cur_], horizon_[cur_]) : HorizonShift{};
  const GaitState& g = horizon_[cur_].now;
  input_.com_position = com_.head<2>();
  input_.com_velocity = com_velocity_.head<2>();
  input_.com_height = com_height_;
  input_.support_position = support_position_;
  input_.support_yaw = support_yaw_;
  input_.freeze_next_step = freeze_.update(g, last_next_step_);
  input_.frozen_next_step = freeze_.value();
  if (heading_frame_ >= 0) {  // extension: predetermined headings (step_heading.hpp); off = step_yaw empty
    const double reference = yawOf(d.frame_rotation[static_cast<std::size_t>(heading_frame_)]);
    const double frozen = input_.step_yaw.size() > 0 ? input_.step_yaw(0) : support_yaw_;
    stepHeadings(horizon_[cur_], support_yaw_, reference, max_step_turn_, input_.freeze_next_step, frozen,
                 input_.step_yaw);
  }
  PointMassPreview& p = preview_[cur_];
  p.update(horizon_[cur_], input_);
  footsteps_.resize(2 * p.steps());
  // Swing foot (eq. 16, 20): from the measured state of the swinging sole.
  if (g.phase == Phase::Single) {
    const FrameIndex f = sole_frame_[static_cast<std::size_t>(surfaceOf(g.swing_foot))];
    swing_velocity_.noalias() = d.frame_jacobian[f].topRows<3>() * s.v;
    const double c = std::cos(support_yaw_), sn = std::sin(support_yaw_);
    const Eigen::Vector2d& z = freeze_.value();
    const Eigen::Vector2d frozen_target = support_position_ + Eigen::Vector2d(c * z.x() - sn * z.y(), sn * z.x() + c * z.y());
    SwingFootParameters sp;
    sp.step_height = *step_height_;
    sp.min_remaining = min_remaining_;
    swingFootRows(g, p, d.frame_translation[f], swing_velocity_, *ground_height_, sp, freeze_.frozen(), frozen_target,
                  swing_, &frozen_cubic_);
  } else {
    swing_.active = false;
    swing_.acceleration.rows = 0;
    swing_.jerk.rows = 0;
  }
  ++cycle_;
}

void PreviewComponent::shiftGuess(const VariableRef& block, const Eigen::Ref<const Eigen::VectorXd>& previous,
                                  Eigen::Ref<Eigen::VectorXd> guess) const {
  if (!has_previous_) {
    PluginObject::shiftGuess(block, previous, guess);
    return;
  }
  const PointMassPreview& now = preview_[cur_];
  const int n = now.variables(), N = now.samples();
  if (guess_cycle_ != cycle_) {
    const PointMassPreview& before = preview_[1 - cur_];
    previewGuess(before, horizon_[1 - cur_], last_solution_.head(before.variables()), last_time_, now,
                 horizon_[cur_], guess_.head(n));
    guess_cycle_ = cycle_;
  }
  if (block == com_acc_) guess = guess_.head<2>();
  else if (block == cop_) guess = guess_.segment(2, 2 * N);
  else if (block == footsteps_) guess = guess_.segment(2 + 2 * N, guess.size());
  else PluginObject::shiftGuess(block, previous, guess);
}

void PreviewComponent::afterSolve(const CycleInput& in, const Solution& solution) {
  const PointMassPreview& p = preview_[cur_];
  const int N = p.samples(), K = p.steps(), n = p.variables();
  last_solution_.head<2>() = solution.value(com_acc_);
  last_solution_.segment(2, 2 * N) = solution.value(cop_);
  if (K > 0) last_solution_.segment(2 + 2 * N, 2 * K) = solution.value(footsteps_);
  last_time_ = in.time;
  has_previous_ = true;
  if (observer_) {
    last_v_ = robot_.state().v;
    last_qdd_ = solution.value(robot_.qdd());
  }
  if (K >= 1) last_next_step_ = last_solution_.segment<2>(p.stepColumn(1));
  const auto v = last_solution_.head(n);
  const AffineRows& z = p.copWorld();
  planned_cop_.value().noalias() = z.A.topLeftCorner(2, n) * v;
  planned_cop_.value() += z.b.head<2>();
  if (K >= 1) {
    next_footstep_.value().noalias() = p.footstepMatrix(1) * v;
    next_footstep_.value() += p.footstepOffset(1);
  } else {
    next_footstep_.value() = support_position_;
  }
  planned_footsteps_.resize(3 * K);
  for (int j = 1; j <= K; ++j) {
    auto f = planned_footsteps_.value().segment<3>(3 * (j - 1));
    f.head<2>().noalias() = p.footstepMatrix(j) * v;
    f.head<2>() += p.footstepOffset(j);
    f(2) = surfaceOf(horizon_[cur_].step_foot[static_cast<std::size_t>(j - 1)]);
  }
  capture_point_.value() = com_.head<2>() + com_velocity_.head<2>() / p.omega();
  touchdown_advance_.value() << cycle_advance_, schedule_.advanced();
  support_signal_.value() = support_position_;
}

void writePreviewRows(const PreviewComponent& p, const AffineRows& r, int first, int count, Rows& rows, int dst,
                      double scale) {
  const int N = p.preview().samples(), K = p.preview().steps();
  rows.A(p.comAcc()).middleRows(dst, count) = scale * r.A.block(first, 0, count, 2);
  rows.A(p.cop()).middleRows(dst, count) = scale * r.A.block(first, 2, count, 2 * N);
  if (K > 0) rows.A(p.footsteps()).middleRows(dst, count) = scale * r.A.block(first, 2 + 2 * N, count, 2 * K);
}

}  // namespace stride::walking::plugin
