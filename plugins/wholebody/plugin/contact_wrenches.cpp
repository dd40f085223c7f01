#include "contact_wrenches.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "terms.hpp"
#include "stride/wholebody/contact_check.hpp"
#include "stride/wholebody/newton_euler.hpp"
#include "stride/wholebody/torque_guard.hpp"
#include "stride/wholebody/torques.hpp"

namespace stride::wholebody::plugin {

// ---- contact_wrenches ---------------------------------------------------------------------------------------

ContactWrenches::Parameters ContactWrenches::declare(ParameterSchema& s) {
  return {.robot = s.component<core::RobotModel>("robot").value("robot").doc("the robot the contact wrenches act on"),
          .schedule = s.optionalComponent<stride::plugins::SupportState>("schedule").doc(
              "the component giving the support state (e.g. the step schedule); none: give surfaces"),
          .surfaces = s.string("surfaces").value("").live().doc(
              "without a schedule: fixed supports, 'both' (every surface of the robot description) or surface "
              "names, e.g. 'right_sole'"),
          .friction = s.real("friction").value(0.3).positive().live().doc(
              "Coulomb friction coefficient mu > 0 of the linearised cone (eq. 4)"),
          .torsional = s.real("torsional").value(0.1).min(0.0).unit("m").live().doc(
              "torsional coefficient gamma: |moment_z| <= gamma f_z (eq. 6)"),
          .effort_guard = s.boolean("effort_guard").value(true).live().doc(
              "clamp every |tau_j| of the output tau to the URDF's effort limit, counted in tau_effort_clamped"),
          .max_torque_rate = s.real("max_torque_rate").value(kInfinity).positive().infinite().unit("Nm/s").live().doc(
              "r > 0: limit every change of tau_j to r dt per cycle, counted in tau_rate_limited (inf = none)"),
          .missing_contact_speed = s.real("missing_contact_speed").value(0.2).positive().infinite().unit("m/s").live().doc(
              "a support whose sole corner moves faster than this is not where the schedule assumes (inf = never)"),
          .missing_contact_cycles = s.integer("missing_contact_cycles").value(2).min(1).live().doc(
              "consecutive cycles above missing_contact_speed before <surface>_missing is set")};
}

ContactWrenches::ContactWrenches(SetupContext& ctx, const Parameters& p)
    : robot_(ctx.get(p.robot)),
      friction_(ctx.get(p.friction)),
      torsional_(ctx.get(p.torsional)),
      effort_guard_(ctx.get(p.effort_guard)),
      max_torque_rate_(ctx.get(p.max_torque_rate)),
      missing_contact_speed_(ctx.get(p.missing_contact_speed)),
      missing_contact_cycles_(ctx.get(p.missing_contact_cycles)),
      surfaces_param_(ctx.get(p.surfaces)) {
  schedule_ = ctx.get(p.schedule);
  if (schedule_ && !surfaces_param_->empty())
    ctx.fail(p.surfaces, "give either schedule (the support state of '" + componentName(ctx, p.schedule) +
                             "') or surfaces (fixed supports), not both");
  if (!schedule_) {
    if (surfaces_param_->empty())
      ctx.fail("give the support state (schedule=\"schedule\", the step schedule) or fixed supports "
               "(surfaces=\"both\")");
    try {
      fixed_.load(robot_);
    } catch (const std::invalid_argument& e) {
      ctx.fail(e.what());
    }
    ctx.locatedAt(p.surfaces, [&] { fixed_.select(*surfaces_param_); });
    schedule_ = &fixed_;
  }
  const int S = schedule_->surfaceCount();
  if (S < 1) ctx.fail("the schedule has no contact surface");
  for (int i = 0; i < S; ++i) {
    const auto& surface = schedule_->surface(i);
    if (!(surface.x_min < surface.x_max) || !(surface.y_min < surface.y_max))
      ctx.fail("surface '" + surface.name + "' of the schedule has an empty rectangle");
    surfaces_.push_back(surface);
    frames_.push_back(robot_.useFrame(surface.frame));
  }
  contacts_.resize(static_cast<std::size_t>(S));
  support_surface_.assign(static_cast<std::size_t>(S), -1);
  previous_support_.assign(static_cast<std::size_t>(S), -1);
  current_support_.assign(static_cast<std::size_t>(S), -1);
  weight_ = stride::totalMass(robot_.model()) * std::abs(robot_.model().gravity.z());
  wrench_ = ctx.declareVariable("wrench", kWrenchVariables * S, 0);
  tau_ = ctx.declareOutput("tau", robot_.model().nj, "N m");
  effort_clamped_ = ctx.declareSignal("tau_effort_clamped", 1, "joints");
  rate_limited_ = ctx.declareSignal("tau_rate_limited", 1, "joints");
  previous_tau_.setZero(robot_.model().nj);
  for (const auto& surface : surfaces_) {
    force_.push_back(ctx.declareSignal(surface.name + "_force", 3, "N"));
    cop_.push_back(ctx.declareSignal(surface.name + "_cop", 3, "m"));
    sole_speed_.push_back(ctx.declareSignal(surface.name + "_sole_speed", 1, "m/s"));
    missing_.push_back(ctx.declareSignal(surface.name + "_missing", 1, "flag"));
  }
  moving_cycles_.assign(static_cast<std::size_t>(S), 0);
}

void ContactWrenches::onParameterChanged(std::string_view name) {
  if (name != "surfaces") return;
  if (schedule_ != &fixed_) throw std::invalid_argument("the supports come from the schedule");
  fixed_.select(*surfaces_param_);
}

void ContactWrenches::update(const core::CycleInput&) {
  previous_support_ = current_support_;  // same size: no allocation
  count_ = 0;
  for (int i = 0; i < surfaceCount(); ++i) {
    const auto ui = static_cast<std::size_t>(i);
    current_support_[ui] = -1;
    if (!schedule_->inSupport(i)) continue;
    Contact& c = contacts_[static_cast<std::size_t>(count_)];
    c.frame = frames_[ui];
    c.parameters.friction = *friction_;
    c.parameters.torsional = *torsional_;
    c.parameters.x_min = surfaces_[ui].x_min;
    c.parameters.x_max = surfaces_[ui].x_max;
    c.parameters.y_min = surfaces_[ui].y_min;
    c.parameters.y_max = surfaces_[ui].y_max;
    support_surface_[static_cast<std::size_t>(count_)] = i;
    current_support_[ui] = count_;
    ++count_;
  }
  wrench_.resize(kWrenchVariables * count_);
  checkContacts();
}

void ContactWrenches::checkContacts() {
  const MissingContactParameters parameters{.speed = *missing_contact_speed_, .cycles = *missing_contact_cycles_};
  const stride::Data& data = robot_.data();
  const Eigen::VectorXd& v = robot_.state().v;
  for (int i = 0; i < surfaceCount(); ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const bool in_support = current_support_[ui] >= 0;
    double speed = 0.0;
    if (in_support) {
      const auto f = static_cast<std::size_t>(frames_[ui]);
      Vector6 twist;
      twist.noalias() = data.frame_jacobian[f] * v;
      speed = soleCornerSpeed(twist, data.frame_rotation[f], contacts_[static_cast<std::size_t>(current_support_[ui])].parameters);
    }
    moving_cycles_[ui] = movingSupportCycles(moving_cycles_[ui], in_support, speed, parameters);
    sole_speed_[ui].value()[0] = speed;
    missing_[ui].value()[0] = contactMissing(moving_cycles_[ui], parameters) ? 1.0 : 0.0;
  }
}

void ContactWrenches::staticShare(int support, Eigen::Ref<Eigen::VectorXd> w) const {
  // Vertical share m g / M expressed along the sole normal; the four edges have the same normal component
  // 1/√(1+μ²) and opposite tangential parts, so equal coefficients give a purely normal force.
  const Matrix3& R = robot_.data().frame_rotation[static_cast<std::size_t>(contacts_[static_cast<std::size_t>(support)].frame)];
  const double normal = std::max(0.0, R(2, 2)) * weight_ / count_;
  const double mu = contacts_[static_cast<std::size_t>(support)].parameters.friction;
  w.head<kConeEdges>().setConstant(normal * std::sqrt(1.0 + mu * mu) / kConeEdges);
  w.tail<3>().setZero();
}

void ContactWrenches::shiftGuess(const core::VariableRef&, const Eigen::Ref<const Eigen::VectorXd>& previous,
                                 Eigen::Ref<Eigen::VectorXd> guess) const {
  for (int k = 0; k < count_; ++k) {
    const int before = previous_support_[static_cast<std::size_t>(support_surface_[static_cast<std::size_t>(k)])];
    auto w = guess.segment<kWrenchVariables>(kWrenchVariables * k);
    if (before >= 0 && kWrenchVariables * (before + 1) <= previous.size())
      w = previous.segment<kWrenchVariables>(kWrenchVariables * before);
    else
      staticShare(k, w);
  }
}

void ContactWrenches::safeValue(const core::VariableRef&, const core::CycleInput&,
                                Eigen::Ref<Eigen::VectorXd> out) const {
  for (int k = 0; k < count_; ++k) staticShare(k, out.segment<kWrenchVariables>(kWrenchVariables * k));
}

void ContactWrenches::afterSolve(const core::CycleInput& in, const core::Solution& solution) {
  const auto w = solution.value(wrench_);
  jointTorques(robot_.model(), robot_.data(), supports(), solution.value(robot_.qdd()), w, tau_.value());
  guardTorqueOutput(in);
  for (int i = 0; i < surfaceCount(); ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const int k = current_support_[ui];
    if (k < 0) {
      force_[ui].value().setZero();
      cop_[ui].value().setZero();
      continue;
    }
    const ContactReport r = evaluateContact(robot_.data(), contacts_[static_cast<std::size_t>(k)],
                                            w.segment<kWrenchVariables>(kWrenchVariables * k));
    force_[ui].value() = r.world_wrench.head<3>();
    if (r.has_cop) cop_[ui].value() = r.cop_world;
    else cop_[ui].value().setZero();
  }
}

void ContactWrenches::guardTorqueOutput(const core::CycleInput& in) {
  auto tau = tau_.value();
  const TorqueGuardParameters parameters{.effort_limits = *effort_guard_, .max_rate = *max_torque_rate_};
  const TorqueGuardReport report =
      guardTorques(robot_.model(), previous_tau_, parameters, have_previous_tau_ ? in.dt : 0.0, tau);
  previous_tau_ = tau;  // same size: no allocation
  have_previous_tau_ = true;
  effort_clamped_.value()[0] = report.effort_clamped;
  rate_limited_.value()[0] = report.rate_limited;
}

// ---- fixed_support ------------------------------------------------------------------------------------------

FixedSupport::Parameters FixedSupport::declare(ParameterSchema& s) {
  return {.robot = s.component<core::RobotModel>("robot").value("robot").doc(
              "the robot whose description lists the contact surfaces"),
          .surfaces = s.string("surfaces").value("both").live().doc(
              "surfaces in support: 'both' (every surface of the description) or their names, e.g. 'right_sole'")};
}

FixedSupport::FixedSupport(SetupContext& ctx, const Parameters& p) : selection_(ctx.get(p.surfaces)) {
  try {
    load(ctx.get(p.robot));
  } catch (const std::invalid_argument& e) {
    ctx.fail(e.what());
  }
  ctx.locatedAt(p.surfaces, [&] { select(*selection_); });
}

void FixedSupport::onParameterChanged(std::string_view name) {
  if (name == "surfaces") select(*selection_);
}

void FixedSupportSet::load(const core::RobotModel& robot) {
  const core::RobotDescription& description = robot.description();
  if (description.file.empty())
    throw std::invalid_argument("the robot has no description file (its <contacts> list the surfaces)");
  if (description.surfaces.empty())
    throw std::invalid_argument("the robot description '" + description.file + "' lists no <contacts><surface>");
  surfaces_.clear();
  for (const auto& s : description.surfaces) surfaces_.push_back({s.name, s.frame, s.x_min, s.x_max, s.y_min, s.y_max});
  support_.assign(surfaces_.size(), 1);
}

void FixedSupportSet::select(const std::string& text) {
  std::vector<char> support(surfaces_.size(), 0);
  std::istringstream in(text);
  int tokens = 0;
  for (std::string name; in >> name; ++tokens) {
    if (name == "both" || name == "all") {
      std::fill(support.begin(), support.end(), 1);
      continue;
    }
    bool found = false;
    for (std::size_t i = 0; i < surfaces_.size(); ++i)
      if (surfaces_[i].name == name) support[i] = 1, found = true;
    if (!found) {
      std::string names;
      for (const auto& s : surfaces_) names += " " + s.name;
      throw std::invalid_argument("no surface '" + name + "'; expected 'both' or some of:" + names);
    }
  }
  if (tokens == 0) throw std::invalid_argument("name at least one surface (or 'both')");
  support_ = std::move(support);
}

int FixedSupportSet::swingSurface() const {
  for (int i = 0; i < surfaceCount(); ++i)
    if (!inSupport(i)) return i;
  return -1;
}

void registerComponents(core::PluginRegistry& registry) {
  registry.addComponent<ContactWrenches>(
      "contact_wrenches",
      "contact wrench variables 'wrench' of the supports (eq. 3-5) and the joint torques 'tau' of the solution (eq. 1)");
  registry.addComponent<FixedSupport>(
      "fixed_support", "support state that stays fixed (standing): every surface of the robot description, or the named ones");
}

}  // namespace stride::wholebody::plugin
