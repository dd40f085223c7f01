// Terms on the joints: acceleration bounds from the position (eq. 9) and velocity limits, and the joint PD
// objective (eq. 19).
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <stride/core/robot_term.hpp>

#include "stride/wholebody/joint_limits.hpp"
#include "stride/wholebody/joint_posture.hpp"
#include "terms.hpp"

namespace stride::wholebody::plugin {
namespace {

/// Eq. 9: bounds on q̈' keeping q' + T q̇' + T²/2 q̈' within the position limits, intersected with the velocity
/// limits |q̇' + h q̈'| ≤ v_max (h = max(velocity_horizon, the cycle's Δt)), clipped to ±a_max.
class JointAccelerationLimits final : public core::RobotTerm {
 public:
  struct Parameters {
    ComponentKey<RobotModel> robot;
    ParamKey<double> horizon, max_acceleration;
    ParamKey<bool> velocity_limits;
    ParamKey<double> velocity_horizon;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.robot = declareRobot(s),
            .horizon = s.real("horizon").value(0.1).positive().unit("s").live().doc(
                "T > 0: limits hold for q + T dq + T^2/2 ddq (eq. 9)"),
            .max_acceleration = s.real("max_acceleration").value(kInfinity).positive().infinite().unit("rad/s^2")
                                    .live().doc("a_max > 0: every bound is clipped to [-a_max, a_max] (inf = none)"),
            .velocity_limits = s.boolean("velocity_limits").value(true).live().doc(
                "also keep |dq + h ddq| <= the URDF's velocity limit; the velocity limit wins where it and eq. 9 "
                "disagree"),
            .velocity_horizon = s.real("velocity_horizon").value(0.005).positive().unit("s").live().doc(
                "h > 0: time the command is held (at least the cycle's dt is used); 0.005 = the shipped control "
                "period")};
  }
  JointAccelerationLimits(SetupContext& ctx, const Parameters& p)
      : RobotTerm(ctx, p.robot),
        horizon_(ctx.get(p.horizon)),
        max_acceleration_(ctx.get(p.max_acceleration)),
        velocity_limits_(ctx.get(p.velocity_limits)),
        velocity_horizon_(ctx.get(p.velocity_horizon)) {
    lb_.setZero(model().nj);
    ub_.setZero(model().nj);
    ctx.declareBounds(model().nj);
  }
  int rowCount(const CycleInput&) override { return model().nj; }
  void fillBounds(const CycleInput& in, core::Bounds& bounds) override {
    const JointLimitParameters parameters{.horizon = *horizon_,
                                          .max_acceleration = *max_acceleration_,
                                          .velocity_limits = *velocity_limits_,
                                          .velocity_horizon = std::max(*velocity_horizon_, in.dt)};
    jointAccelerationBounds(model(), in.state->q, in.state->v, parameters, lb_, ub_);
    for (int j = 0; j < model().nj; ++j) bounds.set(j, qdd(), 6 + j, lb_[j], ub_[j]);
  }

 private:
  core::Param<double> horizon_, max_acceleration_;
  core::Param<bool> velocity_limits_;
  core::Param<double> velocity_horizon_;
  Eigen::VectorXd lb_, ub_;
};

/// Parses "PREFIX=value PREFIX=value" (also ':' instead of '=', commas as separators).
std::vector<std::pair<std::string, double>> parseGroups(const std::string& text) {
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
      throw std::invalid_argument("'" + token + "' is not PREFIX=value (e.g. 'RLEG_=0 LLEG_=0')");
    groups.emplace_back(token.substr(0, sep), value);
  }
  return groups;
}

/// Eq. 19: q̈'_j + K_d,j q̇'_j − K_p,j (q_ref,j − q'_j) = 0 for the selected joints.
class JointPD final : public core::RobotTerm {
 public:
  struct Parameters {
    ComponentKey<RobotModel> robot;
    ParamKey<double> kp, kd;
    ParamKey<std::string> kp_groups, kd_groups, joints, posture;
    ParamKey<Eigen::VectorXd> reference;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.robot = declareRobot(s),
            .kp = s.real("kp").value(10.0).min(0.0).unit("1/s^2").live().doc("stiffness of every joint not matched by kp_groups"),
            .kd = s.real("kd").value(2.0 * std::sqrt(10.0)).min(0.0).unit("1/s").live().doc(
                "damping of every joint not matched by kd_groups (critical for kp = 10)"),
            .kp_groups = s.string("kp_groups").value("").live().doc(
                "per-group stiffness by joint-name prefix, e.g. 'RLEG_=0 LLEG_=0' (0 = damping only); longest prefix wins"),
            .kd_groups = s.string("kd_groups").value("").live().doc("per-group damping by joint-name prefix, same syntax as kp_groups"),
            .joints = s.string("joints").value("").live().doc(
                "joint-name prefixes of the joints to drive, separated by spaces ('' = every joint)"),
            .posture = s.string("posture").value("").live().doc(
                "reference posture of the robot description ('' = its default posture, half_sitting for HRP-2)"),
            .reference = s.vector("reference").value(Eigen::VectorXd()).unit("rad").live().doc(
                "reference joint positions, one per joint in model order (overrides posture)")};
  }
  JointPD(SetupContext& ctx, const Parameters& p)
      : RobotTerm(ctx, p.robot),
        kp_(ctx.get(p.kp)),
        kd_(ctx.get(p.kd)),
        kp_groups_(ctx.get(p.kp_groups)),
        kd_groups_(ctx.get(p.kd_groups)),
        joint_selection_(ctx.get(p.joints)),
        posture_(ctx.get(p.posture)),
        reference_(ctx.get(p.reference)) {
    joints_ = ctx.locatedAt(p.joints, [&] { return selectJoints(); });
    kp_values_ = ctx.locatedAt(p.kp_groups, [&] { return groupGains(*kp_, *kp_groups_); });
    kd_values_ = ctx.locatedAt(p.kd_groups, [&] { return groupGains(*kd_, *kd_groups_); });
    if (reference_->size() != 0) q_ref_ = ctx.locatedAt(p.reference, [&] { return referencePosture(); });
    else q_ref_ = ctx.locatedAt(p.posture, [&] { return referencePosture(); });
    ctx.declareRows(model().nj);
  }
  /// Recomputes the selection, gains and reference (allocates: between cycles); a rejected value changes nothing.
  void onParameterChanged(std::string_view name) override {
    std::vector<JointIndex> joints = name == "joints" ? selectJoints() : joints_;
    std::swap(joints, joints_);  // the gains and the reference are per selected joint
    try {
      Eigen::VectorXd kp = groupGains(*kp_, *kp_groups_);
      Eigen::VectorXd kd = groupGains(*kd_, *kd_groups_);
      q_ref_ = referencePosture();
      kp_values_ = std::move(kp);
      kd_values_ = std::move(kd);
    } catch (...) {
      joints_ = std::move(joints);
      throw;
    }
  }
  int rowCount(const CycleInput&) override { return static_cast<int>(joints_.size()); }
  void fillRows(const CycleInput& in, core::Rows& rows) override {
    auto A = rows.A(qdd());
    auto b = rows.lb();
    jointPDRows(model(), joints_, in.state->q, in.state->v, q_ref_, kp_values_, kd_values_, A, b);
    rows.setEqual(b);
  }

 private:
  /// The joints whose names start with one of the prefixes of `joints` (every joint when it is empty).
  std::vector<JointIndex> selectJoints() const {
    std::istringstream in(*joint_selection_);
    std::vector<std::string> prefixes;
    for (std::string p; in >> p;) prefixes.push_back(p);
    std::vector<JointIndex> joints;
    for (JointIndex j = 0; j < model().nj; ++j) {
      bool take = prefixes.empty();
      for (const auto& p : prefixes) take = take || model().joints[static_cast<std::size_t>(j)].name.starts_with(p);
      if (take) joints.push_back(j);
    }
    for (const auto& p : prefixes)
      if (!matchesAJoint(p)) throw std::invalid_argument("the prefix '" + p + "' matches no joint of the robot");
    return joints;
  }

  bool matchesAJoint(const std::string& prefix) const {
    for (const auto& joint : model().joints)
      if (joint.name.starts_with(prefix)) return true;
    return false;
  }

  /// Gain of every selected joint: the longest matching prefix of `text`, else `fallback`.
  Eigen::VectorXd groupGains(double fallback, const std::string& text) const {
    const auto groups = parseGroups(text);
    for (const auto& [prefix, value] : groups) {
      if (!matchesAJoint(prefix))
        throw std::invalid_argument("the prefix '" + prefix + "' matches no joint of the robot");
      if (!(value >= 0.0) || !std::isfinite(value))
        throw std::invalid_argument("the gain of '" + prefix + "' must be >= 0 and finite");
    }
    const int m = static_cast<int>(joints_.size());
    Eigen::VectorXd out(m);
    for (int r = 0; r < m; ++r) {
      const std::string& name = model().joints[static_cast<std::size_t>(joints_[static_cast<std::size_t>(r)])].name;
      std::size_t best = 0;
      out[r] = fallback;
      for (const auto& [prefix, value] : groups)
        if (name.starts_with(prefix) && prefix.size() > best) best = prefix.size(), out[r] = value;
    }
    return out;
  }

  /// Reference of every selected joint: `reference` if given, else the posture of the description.
  Eigen::VectorXd referencePosture() const {
    const int nj = model().nj;
    Eigen::VectorXd q;  // nq
    if (reference_->size() != 0) {
      if (reference_->size() != nj)
        throw std::invalid_argument("reference needs " + std::to_string(nj) + " values (one per joint), got " +
                                    std::to_string(reference_->size()));
      q = robot().initialState().q;
      q.tail(nj) = *reference_;
    } else {
      // '' = the description's default posture; without one, the robot's initial state.
      const core::DescriptionPosture* fallback = robot().description().defaultPosture();
      const std::string wanted = posture_->empty() ? (fallback ? fallback->name : "") : *posture_;
      std::string names;
      for (const auto& p : robot().postures()) {
        if (p.name == wanted) q = p.q;
        names += " " + p.name;
      }
      if (wanted.empty()) q = robot().initialState().q;
      if (q.size() == 0)
        throw std::invalid_argument("the robot description has no posture '" + wanted + "'; postures:" +
                                    (names.empty() ? " (none)" : names));
    }
    const int m = static_cast<int>(joints_.size());
    Eigen::VectorXd q_ref(m);
    for (int r = 0; r < m; ++r) q_ref[r] = q[stride::Model::idxQ(joints_[static_cast<std::size_t>(r)])];
    return q_ref;
  }

  core::Param<double> kp_, kd_;
  core::Param<std::string> kp_groups_, kd_groups_, joint_selection_, posture_;
  core::Param<Eigen::VectorXd> reference_;
  std::vector<JointIndex> joints_;
  Eigen::VectorXd q_ref_, kp_values_, kd_values_;
};

}  // namespace

void registerJointTerms(core::PluginRegistry& registry) {
  registry.addTerm<JointAccelerationLimits>(
      "joint_acceleration_limits", "joint accelerations that keep the joints within their position (eq. 9) and velocity limits (simple bounds)");
  registry.addTerm<JointPD>("joint_pd", "joint PD toward a reference posture, per-group gains, damping only where kp = 0 (eq. 19)");
}

}  // namespace stride::wholebody::plugin
