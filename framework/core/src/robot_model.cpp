#include <stride/core/robot_model.hpp>

#include <stride/core/config.hpp>
#include <stride/core/suggest.hpp>

#include <stride/model/configuration.hpp>
#include <stride/model/cycle_terms.hpp>
#include <stride/model/urdf.hpp>

#include <algorithm>
#include <stdexcept>

namespace stride::core {

RobotModel::Parameters RobotModel::declare(ParameterSchema& s) {
  return {.description = s.path("description").value("").doc("robot description file (URDF path, postures)"),
          .urdf = s.path("urdf").value("").doc("URDF file, when there is no description (or to override its URDF)"),
          .posture = s.string("posture").value("").doc("initial posture of the description (default: the one marked default)"),
          .damping = s.real("damping").value(20.0).min(0.0).unit("1/s").live()
                         .doc("safe-policy command: qdd = -damping * v")};
}

RobotModel::RobotModel(SetupContext& ctx, const Parameters& p)
    : damping_(ctx.get(p.damping)), name_(ctx.name()), where_(ctx.where()) {
  const std::string& description = *ctx.get(p.description);
  std::string urdf = *ctx.get(p.urdf);
  const std::string& posture = *ctx.get(p.posture);
  try {
    if (!description.empty()) description_ = readRobotDescription(description);
    if (urdf.empty()) urdf = description_.urdf;
    if (urdf.empty())
      ctx.fail(description.empty() ? "give description=\"robot.robot.xml\" or urdf=\"robot.urdf\""
                                   : "the robot description '" + description + "' has no <urdf file>: give urdf=\"...\"");
    model_ = std::make_unique<stride::Model>(stride::loadUrdf(urdf));
    checkAgainst(description_, *model_);
    for (const auto& d : description_.postures) postures_.push_back({d.name, postureConfiguration(d, *model_)});
    const DescriptionPosture* fallback = description_.defaultPosture();
    const std::string wanted = posture.empty() ? (fallback ? fallback->name : "") : posture;
    q0_ = stride::neutralConfiguration(*model_);
    if (!wanted.empty()) {
      auto it = std::find_if(postures_.begin(), postures_.end(), [&](const Posture& q) { return q.name == wanted; });
      if (it == postures_.end()) {
        std::vector<std::string> names;
        for (const auto& q : postures_) names.push_back(q.name);
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        ctx.fail(p.posture, "no posture '" + wanted + "' in the description; postures: " +
                                (list.empty() ? "(none)" : list) + didYouMean(wanted, names));
      }
      q0_ = it->q;
    }
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    ctx.fail(e.what());
  }
  data_ = std::make_unique<stride::Data>(*model_);
  qdd_ = ctx.declareVariable("qdd", model_->nv, model_->nv);
  commanded_.assign(LatencyDecl::max_periods, Eigen::VectorXd::Zero(model_->nv));
  step_.setZero(model_->nv);
  q_next_.setZero(model_->nq);
}

RobotModel::~RobotModel() = default;

stride::FrameIndex RobotModel::useFrame(const std::string& name) {
  if (!model_->hasFrame(name)) {
    std::string names;
    for (const auto& n : frameNames()) names += (names.empty() ? "" : ", ") + n;
    throw ConfigError(ConfigErrorKind::UnknownFrame, where_, "robot '" + name_ + "' has no frame '" + name + "'; frames: " + names +
                                                           didYouMean(name, frameNames()));
  }
  const stride::FrameIndex f = model_->frameId(name);
  if (std::find(frames_.begin(), frames_.end(), f) == frames_.end()) frames_.push_back(f);
  return f;
}

void RobotModel::update(const CycleInput& in) {
  const RobotState& s = *in.state;
  if (s.q.size() != model_->nq || s.v.size() != model_->nv)
    throw std::invalid_argument("robot state has q of size " + std::to_string(s.q.size()) + " and v of size " +
                                std::to_string(s.v.size()) + ", expected nq = " + std::to_string(model_->nq) +
                                " and nv = " + std::to_string(model_->nv));
  state_ = &s;
  stride::computeCycleTerms(*model_, *data_, s.q, s.v, frames_);
}

void RobotModel::safeValue(const VariableRef&, const CycleInput& in, Eigen::Ref<Eigen::VectorXd> out) const {
  if (in.state && in.state->v.size() == out.size()) out = -*damping_ * in.state->v;
  else out.setZero();
}

bool RobotModel::hasFrame(std::string_view name) const { return model_->hasFrame(std::string(name)); }

std::vector<std::string> RobotModel::frameNames() const {
  std::vector<std::string> names;
  for (const auto& f : model_->frames) names.push_back(f.name);
  return names;
}

void RobotModel::afterSolve(const CycleInput&, const Solution& solution) {
  commanded_[static_cast<std::size_t>(next_)] = solution.value(qdd_);
  next_ = (next_ + 1) % LatencyDecl::max_periods;
  given_ = std::min(given_ + 1, LatencyDecl::max_periods);
}

bool RobotModel::predict(const RobotState& measured, int periods, double dt, RobotState& out) const {
  out.q = measured.q;
  out.v = measured.v;
  if (given_ == 0) return false;
  const int size = LatencyDecl::max_periods;
  for (int i = 0; i < periods; ++i) {
    // Period i from now executes the command given `periods − i` cycles ago (the oldest one kept if older).
    const int back = std::min(periods - i, given_);
    const Eigen::VectorXd& qdd = commanded_[static_cast<std::size_t>((next_ - back + size) % size)];
    step_ = dt * out.v + (0.5 * dt * dt) * qdd;
    stride::integrate(*model_, out.q, step_, 1.0, q_next_);
    out.q = q_next_;
    out.v += dt * qdd;
  }
  return true;
}

RobotState RobotModel::initialState() const {
  RobotState s;
  s.q = q0_;
  s.v.setZero(model_->nv);
  return s;
}

}  // namespace stride::core
