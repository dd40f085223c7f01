// Terms on the joints: acceleration bounds from the position limits (eq. 9) and the joint PD objective (eq. 19).
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <stride/core/robot_model.hpp>

#include "description.hpp"
#include "stride/wholebody/joint_limits.hpp"
#include "stride/wholebody/joint_posture.hpp"
#include "terms.hpp"

namespace stride::wholebody::plugin {
namespace {

using core::CycleInput;
using core::ParameterSchema;
using core::SetupContext;

/// Eq. 9: bounds on q̈' keeping q' + T q̇' + T²/2 q̈' within the position limits, clipped to ±a_max.
class JointAccelerationLimits final : public core::Term {
 public:
  static void declare(ParameterSchema& s) {
    s.component("robot").value("robot").doc("the robot");
    s.real("horizon").value(0.1).unit("s").doc("T: limits hold for q + T dq + T^2/2 ddq (eq. 9)");
    s.real("max_acceleration").value(kInfinity).infinite().unit("rad/s^2").doc("a_max: every bound is clipped to [-a_max, a_max]");
  }
  explicit JointAccelerationLimits(SetupContext& ctx)
      : robot_(ctx.component<core::RobotModel>("robot")),
        horizon_(ctx.param<double>("horizon")),
        max_acceleration_(ctx.param<double>("max_acceleration")) {
    try {
      check();
    } catch (const std::exception& e) {
      ctx.fail(e.what());
    }
    lb_.setZero(robot_.model().nj);
    ub_.setZero(robot_.model().nj);
    ctx.declareBounds(robot_.model().nj);
  }
  void onParameterChanged(std::string_view) override { check(); }
  int rowCount(const CycleInput&) override { return robot_.model().nj; }
  void fillBounds(const CycleInput& in, core::Bounds& bounds) override {
    jointAccelerationBounds(robot_.model(), in.state->q, in.state->v, {*horizon_, *max_acceleration_}, lb_, ub_);
    for (int j = 0; j < robot_.model().nj; ++j) bounds.set(j, robot_.qdd(), 6 + j, lb_[j], ub_[j]);
  }

 private:
  void check() const {
    if (!(*horizon_ > 0.0) || !std::isfinite(*horizon_)) throw std::invalid_argument("horizon must be > 0 and finite");
    if (!(*max_acceleration_ > 0.0)) throw std::invalid_argument("max_acceleration must be > 0");
  }
  const core::RobotModel& robot_;
  core::Param<double> horizon_, max_acceleration_;
  Eigen::VectorXd lb_, ub_;
};

/// Parses "PREFIX=value PREFIX=value" (also ':' instead of '=', commas as separators).
std::vector<std::pair<std::string, double>> parseGroups(const std::string& parameter, const std::string& text) {
  std::string cleaned = text;
  for (char& c : cleaned)
    if (c == ',') c = ' ';
  std::istringstream in(cleaned);
  std::vector<std::pair<std::string, double>> groups;
  for (std::string token; in >> token;) {
    const auto sep = token.find_first_of("=:");
    double value = 0.0;
    std::size_t used = 0;
    bool ok = sep != std::string::npos && sep > 0 && sep + 1 < token.size();
    if (ok) {
      try {
        value = std::stod(token.substr(sep + 1), &used);
      } catch (const std::exception&) {
        ok = false;
      }
      ok = ok && used == token.size() - sep - 1;
    }
    if (!ok)
      throw std::invalid_argument(parameter + ": '" + token + "' is not PREFIX=value (e.g. 'RLEG_=0 LLEG_=0')");
    groups.emplace_back(token.substr(0, sep), value);
  }
  return groups;
}

/// Eq. 19: q̈'_j + K_d,j q̇'_j − K_p,j (q_ref,j − q'_j) = 0 for the selected joints.
class JointPD final : public core::Term {
 public:
  static void declare(ParameterSchema& s) {
    s.component("robot").value("robot").doc("the robot");
    s.real("kp").value(10.0).unit("1/s^2").doc("stiffness of every joint not matched by kp_groups");
    s.real("kd").value(2.0 * std::sqrt(10.0)).unit("1/s").doc("damping of every joint not matched by kd_groups (critical for kp = 10)");
    s.string("kp_groups").value("").doc("per-group stiffness by joint-name prefix, e.g. 'RLEG_=0 LLEG_=0' (0 = damping only); longest prefix wins");
    s.string("kd_groups").value("").doc("per-group damping by joint-name prefix, same syntax as kp_groups");
    s.string("joints").value("").doc("joint-name prefixes of the joints to drive, separated by spaces ('' = every joint)");
    s.string("posture").value("").doc("reference posture of the robot description ('' = its default posture, half_sitting for HRP-2)");
    s.vector("reference").value(Eigen::VectorXd()).unit("rad").doc("reference joint positions, one per joint in model order (overrides posture)");
  }
  explicit JointPD(SetupContext& ctx)
      : robot_(ctx.component<core::RobotModel>("robot")),
        kp_(ctx.param<double>("kp")),
        kd_(ctx.param<double>("kd")),
        kp_groups_(ctx.param<std::string>("kp_groups")),
        kd_groups_(ctx.param<std::string>("kd_groups")),
        joint_selection_(ctx.param<std::string>("joints")),
        posture_(ctx.param<std::string>("posture")),
        reference_(ctx.param<Eigen::VectorXd>("reference")) {
    try {
      selectJoints();
      configure();
    } catch (const std::exception& e) {
      ctx.fail(e.what());
    }
    ctx.declareRows(robot_.model().nj);
  }
  void onParameterChanged(std::string_view name) override {
    const auto joints = joints_;  // put back if the new values are rejected
    try {
      if (name == "joints") selectJoints();
      configure();
    } catch (...) {
      joints_ = joints;
      throw;
    }
  }
  int rowCount(const CycleInput&) override { return static_cast<int>(joints_.size()); }
  void fillRows(const CycleInput& in, core::Rows& rows) override {
    auto A = rows.A(robot_.qdd());
    auto b = rows.lb();
    jointPDRows(robot_.model(), joints_, in.state->q, in.state->v, q_ref_, kp_values_, kd_values_, A, b);
    rows.ub() = rows.lb();
  }

 private:
  void selectJoints() {
    const auto& model = robot_.model();
    std::istringstream in(*joint_selection_);
    std::vector<std::string> prefixes;
    for (std::string p; in >> p;) prefixes.push_back(p);
    std::vector<JointIndex> joints;
    for (JointIndex j = 0; j < model.nj; ++j) {
      bool take = prefixes.empty();
      for (const auto& p : prefixes) take = take || model.joints[static_cast<std::size_t>(j)].name.starts_with(p);
      if (take) joints.push_back(j);
    }
    for (const auto& p : prefixes) {
      bool used = false;
      for (const auto& joint : model.joints) used = used || joint.name.starts_with(p);
      if (!used) throw std::invalid_argument("joints: the prefix '" + p + "' matches no joint of the robot");
    }
    joints_ = std::move(joints);
  }

  /// Gains and reference per selected joint (allocates: load time and parameter changes only).
  void configure() {
    const auto& model = robot_.model();
    const int m = static_cast<int>(joints_.size());
    auto gains = [&](double fallback, const std::string& parameter, const std::string& text) {
      const auto groups = parseGroups(parameter, text);
      for (const auto& [prefix, value] : groups) {
        bool used = false;
        for (const auto& joint : model.joints) used = used || joint.name.starts_with(prefix);
        if (!used) throw std::invalid_argument(parameter + ": the prefix '" + prefix + "' matches no joint of the robot");
        if (!(value >= 0.0) || !std::isfinite(value))
          throw std::invalid_argument(parameter + ": gain of '" + prefix + "' must be >= 0 and finite");
      }
      Eigen::VectorXd out(m);
      for (int r = 0; r < m; ++r) {
        const std::string& name = model.joints[static_cast<std::size_t>(joints_[static_cast<std::size_t>(r)])].name;
        std::size_t best = 0;
        out[r] = fallback;
        for (const auto& [prefix, value] : groups)
          if (name.starts_with(prefix) && prefix.size() > best) best = prefix.size(), out[r] = value;
      }
      return out;
    };
    if (!(*kp_ >= 0.0) || !std::isfinite(*kp_)) throw std::invalid_argument("kp must be >= 0 and finite");
    if (!(*kd_ >= 0.0) || !std::isfinite(*kd_)) throw std::invalid_argument("kd must be >= 0 and finite");
    Eigen::VectorXd kp = gains(*kp_, "kp_groups", *kp_groups_);
    Eigen::VectorXd kd = gains(*kd_, "kd_groups", *kd_groups_);

    Eigen::VectorXd q;  // nq
    if (reference_->size() != 0) {
      if (reference_->size() != model.nj)
        throw std::invalid_argument("reference needs " + std::to_string(model.nj) + " values (one per joint), got " +
                                    std::to_string(reference_->size()));
      q = robot_.initialState().q;
      q.tail(model.nj) = *reference_;
    } else {
      // '' = the description's default posture; without one, the robot's initial state.
      const std::string wanted = posture_->empty() ? readRobotDescription(robot_.descriptionFile()).default_posture : *posture_;
      std::string names;
      for (const auto& p : robot_.postures()) {
        if (p.name == wanted) q = p.q;
        names += " " + p.name;
      }
      if (wanted.empty()) q = robot_.initialState().q;
      if (q.size() == 0)
        throw std::invalid_argument("posture: the robot description has no posture '" + wanted + "'; postures:" +
                                    (names.empty() ? " (none)" : names));
    }
    Eigen::VectorXd q_ref(m);
    for (int r = 0; r < m; ++r) q_ref[r] = q[stride::Model::idxQ(joints_[static_cast<std::size_t>(r)])];
    kp_values_ = std::move(kp);
    kd_values_ = std::move(kd);
    q_ref_ = std::move(q_ref);
  }

  const core::RobotModel& robot_;
  core::Param<double> kp_, kd_;
  core::Param<std::string> kp_groups_, kd_groups_, joint_selection_, posture_;
  core::Param<Eigen::VectorXd> reference_;
  std::vector<JointIndex> joints_;
  Eigen::VectorXd q_ref_, kp_values_, kd_values_;
};

}  // namespace

void registerJointTerms(core::PluginRegistry& registry) {
  registry.addTerm<JointAccelerationLimits>(
      "joint_acceleration_limits", "joint accelerations that keep the joints within their position limits (eq. 9, simple bounds)");
  registry.addTerm<JointPD>("joint_pd", "joint PD toward a reference posture, per-group gains, damping only where kp = 0 (eq. 19)");
}

}  // namespace stride::wholebody::plugin
