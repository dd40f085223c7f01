#include <stride/core/robot_model.hpp>

#include <stride/core/config.hpp>
#include <stride/core/suggest.hpp>

#include <stride/model/configuration.hpp>
#include <stride/model/cycle_terms.hpp>
#include <stride/model/urdf.hpp>

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace stride::core {
namespace {

Eigen::VectorXd numbers(const char* text, int expected, const std::string& what) {
  std::istringstream in(text ? text : "");
  std::vector<double> v;
  for (double d; in >> d;) v.push_back(d);
  if (static_cast<int>(v.size()) != expected || !in.eof())
    throw std::invalid_argument(what + ": expected " + std::to_string(expected) + " numbers");
  return Eigen::Map<Eigen::VectorXd>(v.data(), expected);
}

std::string where(const std::string& file, const tinyxml2::XMLElement* e) {
  return file + ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() + ">";
}

/// A `<posture>` element as a configuration of `model`.
Posture readPosture(const std::string& file, const tinyxml2::XMLElement* p, const stride::Model& model) {
  Posture posture;
  const char* name = p->Attribute("name");
  if (!name || !*name) throw std::invalid_argument(where(file, p) + ": needs the attribute name=\"...\"");
  posture.name = name;
  posture.q = stride::neutralConfiguration(model);
  if (const auto* b = p->FirstChildElement("base")) {
    const std::string at = where(file, b);
    if (b->Attribute("xyz")) posture.q.head<3>() = numbers(b->Attribute("xyz"), 3, at + " xyz");
    if (b->Attribute("quaternion_xyzw"))
      posture.q.segment<4>(3) = numbers(b->Attribute("quaternion_xyzw"), 4, at + " quaternion_xyzw");
  }
  for (const auto* j = p->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* joint = j->Attribute("name");
    if (!joint || !model.hasJoint(joint))
      throw std::invalid_argument(where(file, j) + ": posture '" + posture.name + "' names the joint '" +
                                  (joint ? joint : "") + "', which the URDF does not have");
    double q = 0.0;
    // A missing q is 0 (the neutral angle); a q that is there must be a number.
    if (j->Attribute("q") && (j->QueryDoubleAttribute("q", &q) != tinyxml2::XML_SUCCESS || !std::isfinite(q)))
      throw std::invalid_argument(where(file, j) + ": attribute 'q' of joint '" + joint + "': expected a finite number, got '" +
                                  j->Attribute("q") + "'");
    posture.q[stride::Model::idxQ(model.jointIndex(joint))] = q;
  }
  return posture;
}

}  // namespace

DescriptionFile readDescriptionFile(const std::string& file, const stride::Model* model) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::invalid_argument("cannot read robot description '" + file + "': " + doc.ErrorStr());
  const auto* root = doc.FirstChildElement("robot_description");
  if (!root) throw std::invalid_argument("'" + file + "' has no <robot_description> root element");
  DescriptionFile d;
  if (const auto* u = root->FirstChildElement("urdf"); u && u->Attribute("file")) {
    fs::path p = u->Attribute("file");
    if (p.is_relative()) p = fs::path(file).parent_path() / p;
    d.urdf = p.lexically_normal().string();
  }
  if (!model) return d;
  for (const auto* p = root->FirstChildElement("posture"); p; p = p->NextSiblingElement("posture")) {
    d.postures.push_back(readPosture(file, p, *model));
    if (p->BoolAttribute("default", false)) d.default_posture = d.postures.back().name;
  }
  return d;
}

RobotModel::Parameters RobotModel::declare(ParameterSchema& s) {
  return {.description = s.path("description").value("").doc("robot description file (URDF path, postures)"),
          .urdf = s.path("urdf").value("").doc("URDF file, when there is no description (or to override its URDF)"),
          .posture = s.string("posture").value("").doc("initial posture of the description (default: the one marked default)"),
          .damping = s.real("damping").value(20.0).min(0.0).unit("1/s").live()
                         .doc("safe-policy command: qdd = -damping * v")};
}

RobotModel::RobotModel(SetupContext& ctx, const Parameters& p)
    : damping_(ctx.get(p.damping)), name_(ctx.name()), where_(ctx.where()) {
  description_ = *ctx.get(p.description);
  std::string urdf = *ctx.get(p.urdf);
  const std::string& posture = *ctx.get(p.posture);
  try {
    if (urdf.empty() && !description_.empty()) urdf = readDescriptionFile(description_, nullptr).urdf;
    if (urdf.empty()) ctx.fail("give description=\"robot.robot.xml\" or urdf=\"robot.urdf\"");
    model_ = std::make_unique<stride::Model>(stride::loadUrdf(urdf));
    std::string default_posture;
    if (!description_.empty()) {
      DescriptionFile d = readDescriptionFile(description_, model_.get());
      postures_ = std::move(d.postures);
      default_posture = d.default_posture;
    }
    const std::string wanted = posture.empty() ? default_posture : posture;
    q0_ = stride::neutralConfiguration(*model_);
    if (!wanted.empty()) {
      auto it = std::find_if(postures_.begin(), postures_.end(), [&](const Posture& p) { return p.name == wanted; });
      if (it == postures_.end()) {
        std::string names;
        for (const auto& p : postures_) names += (names.empty() ? "" : ", ") + p.name;
        ctx.fail(p.posture, "no posture '" + wanted + "' in the description; postures: " + (names.empty() ? "(none)" : names));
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
