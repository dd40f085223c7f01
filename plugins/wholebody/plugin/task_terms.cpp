// Task terms: CoM coupling to the preview (eq. 15), CoM height, frame position (eq. 17) and orientation (eq. 18).
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include <stride/core/robot_model.hpp>

#include "description.hpp"
#include "stride/wholebody/com_coupling.hpp"
#include "stride/wholebody/frame_tasks.hpp"
#include "stride/wholebody/so3.hpp"
#include "terms.hpp"

namespace stride::wholebody::plugin {
namespace {

using core::CycleInput;
using core::ParameterSchema;
using core::SetupContext;

void checkGain(double value, const char* name) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string(name) + " must be >= 0 and finite, got " + std::to_string(value));
}

/// Eq. 15: J_com^{xy} q̈ + J̇_com^{xy} q̇ = c̈₀, 2 equality rows on q̈ and the preview's CoM acceleration block.
class ComCoupling final : public core::Term {
 public:
  static void declare(ParameterSchema& s) {
    s.component("robot").value("robot").doc("the robot");
    s.string("variable").value("com_acc").doc("block of the current CoM acceleration (x, y), declared by the walking preview");
  }
  explicit ComCoupling(SetupContext& ctx) : robot_(ctx.component<core::RobotModel>("robot")) {
    const std::string& name = *ctx.param<std::string>("variable");
    try {
      com_acc_ = ctx.variable(name);
    } catch (const core::ConfigError& e) {
      throw core::ConfigError(core::ConfigErrorKind::UnknownVariable, ctx.where(),
                              "com_coupling needs the CoM acceleration block '" + name +
                                  "' (2 variables), declared by the walking preview component (point_mass_preview); "
                                  "add that component to <components> or set variable=\"...\" (" + e.detail() + ")");
    }
    if (com_acc_.maxSize() != 2)
      ctx.fail("the block '" + name + "' has " + std::to_string(com_acc_.maxSize()) +
               " variables; com_coupling needs the CoM acceleration (x, y): 2");
    ctx.declareRows(2);
  }
  int rowCount(const CycleInput&) override { return com_acc_.size() == 2 ? 2 : 0; }
  void fillRows(const CycleInput&, core::Rows& rows) override {
    auto A_qdd = rows.A(robot_.qdd());
    auto A_com = rows.A(com_acc_);
    auto b = rows.lb();
    comCouplingRows(robot_.model(), robot_.data(), A_qdd, A_com, b);
    rows.ub() = rows.lb();
  }

 private:
  const core::RobotModel& robot_;
  core::VariableRef com_acc_;
};

/// CoM height: J_com^z q̈ + J̇_com^z q̇ = K_p (z_ref − c_z) − K_d ċ_z, 1 equality row.
class ComHeight final : public core::Term {
 public:
  static void declare(ParameterSchema& s) {
    s.component("robot").value("robot").doc("the robot");
    s.real("height").value(0.0).unit("m").doc("reference CoM height; 0 = the robot description's <com_height>");
    s.real("kp").value(100.0).unit("1/s^2").doc("stiffness of the height PD");
    s.real("kd").value(20.0).unit("1/s").doc("damping of the height PD (critical for kp = 100)");
  }
  explicit ComHeight(SetupContext& ctx)
      : robot_(ctx.component<core::RobotModel>("robot")),
        height_(ctx.param<double>("height")),
        kp_(ctx.param<double>("kp")),
        kd_(ctx.param<double>("kd")) {
    try {
      description_height_ = readRobotDescription(robot_.descriptionFile()).com_height;
      check();
    } catch (const std::exception& e) {
      ctx.fail(e.what());
    }
    ctx.declareRows(1);
  }
  void onParameterChanged(std::string_view) override { check(); }
  int rowCount(const CycleInput&) override { return 1; }
  void fillRows(const CycleInput& in, core::Rows& rows) override {
    auto A = rows.A(robot_.qdd());
    auto b = rows.lb();
    const double z = *height_ != 0.0 ? *height_ : *description_height_;
    comHeightRow(robot_.model(), robot_.data(), in.state->v, {z, *kp_, *kd_}, A, b);
    rows.ub() = rows.lb();
  }

 private:
  void check() const {
    if (*height_ == 0.0 && !description_height_)
      throw std::invalid_argument("height = 0 takes the robot description's <controller_defaults><com_height>, "
                                  "which it does not give; set height");
    if (!std::isfinite(*height_) || *height_ < 0.0) throw std::invalid_argument("height must be >= 0 and finite");
    checkGain(*kp_, "kp");
    checkGain(*kd_, "kd");
  }
  const core::RobotModel& robot_;
  core::Param<double> height_, kp_, kd_;
  std::optional<double> description_height_;
};

/// Eq. 17: J_lin q̈ + J̇_lin q̇ = saturated PD toward the target, 3 equality rows.
class FramePosition final : public core::Term {
 public:
  static void declare(ParameterSchema& s) {
    s.component("robot").value("robot").doc("the robot");
    s.frame("frame").doc("frame whose origin is driven to the target");
    s.vec3("target").unit("m").doc("target position p* of the frame origin, world frame");
    s.vec3("target_velocity").value(Eigen::Vector3d(Eigen::Vector3d::Zero())).unit("m/s").doc("target velocity (feed-forward)");
    s.vec3("target_acceleration").value(Eigen::Vector3d(Eigen::Vector3d::Zero())).unit("m/s^2").doc("target acceleration (feed-forward)");
    s.real("kp").value(25.0).unit("1/s^2").doc("stiffness of the PD");
    s.real("kd").value(10.0).unit("1/s").doc("damping of the PD (critical for kp = 25)");
    s.real("max_velocity").value(kInfinity).infinite().unit("m/s").doc("saturation of the PD's desired velocity (needs kd > 0)");
    s.real("max_acceleration").value(kInfinity).infinite().unit("m/s^2").doc("saturation of the commanded acceleration");
  }
  explicit FramePosition(SetupContext& ctx)
      : robot_(ctx.component<core::RobotModel>("robot")),
        target_(ctx.param<Eigen::Vector3d>("target")),
        target_velocity_(ctx.param<Eigen::Vector3d>("target_velocity")),
        target_acceleration_(ctx.param<Eigen::Vector3d>("target_acceleration")),
        kp_(ctx.param<double>("kp")),
        kd_(ctx.param<double>("kd")),
        max_velocity_(ctx.param<double>("max_velocity")),
        max_acceleration_(ctx.param<double>("max_acceleration")) {
    frame_ = ctx.component<core::RobotModel>("robot").useFrame(*ctx.param<std::string>("frame"));
    try {
      check();
    } catch (const std::exception& e) {
      ctx.fail(e.what());
    }
    error_ = ctx.declareSignal("error", 3, "m");
    ctx.declareRows(3);
  }
  void onParameterChanged(std::string_view name) override {
    if (name == "frame") throw std::invalid_argument("frame cannot change at run time (its Jacobian is set up at load)");
    check();
  }
  int rowCount(const CycleInput&) override { return 3; }
  void fillRows(const CycleInput& in, core::Rows& rows) override {
    auto A = rows.A(robot_.qdd());
    auto b = rows.lb();
    const PositionReference reference{*target_, *target_velocity_, *target_acceleration_};
    framePositionTaskRows(robot_.model(), robot_.data(), frame_, in.state->v, reference, gains(), A, b);
    rows.ub() = rows.lb();
    error_.value() = *target_ - robot_.data().frame_translation[static_cast<std::size_t>(frame_)];
  }

 private:
  PositionGains gains() const { return {*kp_, *kd_, *max_velocity_, *max_acceleration_}; }
  void check() const {
    if (!target_->allFinite() || !target_velocity_->allFinite() || !target_acceleration_->allFinite())
      throw std::invalid_argument("target, target_velocity and target_acceleration must be finite");
    checkGain(*kp_, "kp");
    checkGain(*kd_, "kd");
    if (!(*max_velocity_ > 0.0) || !(*max_acceleration_ > 0.0))
      throw std::invalid_argument("max_velocity and max_acceleration must be > 0 (inf = no saturation)");
    if (*kd_ == 0.0 && std::isfinite(*max_velocity_))
      throw std::invalid_argument("a finite max_velocity needs kd > 0 (the saturated PD is written on the desired velocity)");
  }
  const core::RobotModel& robot_;
  core::Param<Eigen::Vector3d> target_, target_velocity_, target_acceleration_;
  core::Param<double> kp_, kd_, max_velocity_, max_acceleration_;
  FrameIndex frame_ = 0;
  core::SignalHandle error_;
};

/// R = Rz(yaw) Ry(pitch) Rx(roll) (URDF convention).
Matrix3 fromRollPitchYaw(const Eigen::VectorXd& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Vector3::UnitZ()) * Eigen::AngleAxisd(rpy[1], Vector3::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Vector3::UnitX()))
      .toRotationMatrix();
}

/// Eq. 18: J_ang q̈ + J̇_ang q̇ = ω̇* + K_p log(R* Rᵀ) + K_d (ω* − ω), 3 equality rows.
class FrameOrientation final : public core::Term {
 public:
  static void declare(ParameterSchema& s) {
    s.component("robot").value("robot").doc("the robot");
    s.frame("frame").doc("frame whose orientation is driven");
    s.vector("rpy").value(Eigen::VectorXd()).unit("rad").doc("target orientation as roll pitch yaw, R = Rz Ry Rx (empty: see quaternion)");
    s.vector("quaternion").value(Eigen::VectorXd()).doc("target orientation as a quaternion x y z w (empty with rpy empty: the frame's orientation at the first cycle)");
    s.real("kp").value(25.0).unit("1/s^2").doc("stiffness of the orientation PD");
    s.real("kd").value(10.0).unit("1/s").doc("damping of the orientation PD (critical for kp = 25)");
  }
  explicit FrameOrientation(SetupContext& ctx)
      : robot_(ctx.component<core::RobotModel>("robot")),
        rpy_(ctx.param<Eigen::VectorXd>("rpy")),
        quaternion_(ctx.param<Eigen::VectorXd>("quaternion")),
        kp_(ctx.param<double>("kp")),
        kd_(ctx.param<double>("kd")) {
    frame_ = ctx.component<core::RobotModel>("robot").useFrame(*ctx.param<std::string>("frame"));
    try {
      configure(true);
    } catch (const std::exception& e) {
      ctx.fail(e.what());
    }
    error_ = ctx.declareSignal("error", 3, "rad");
    ctx.declareRows(3);
  }
  void onParameterChanged(std::string_view name) override {
    if (name == "frame") throw std::invalid_argument("frame cannot change at run time (its Jacobian is set up at load)");
    configure(name == "rpy" || name == "quaternion");
  }
  int rowCount(const CycleInput&) override { return 3; }
  void fillRows(const CycleInput& in, core::Rows& rows) override {
    const Matrix3& R = robot_.data().frame_rotation[static_cast<std::size_t>(frame_)];
    if (!has_target_) {  // hold the orientation the frame has when the controller starts
      reference_.rotation = R;
      has_target_ = true;
    }
    reference_.kp = *kp_;
    reference_.kd = *kd_;
    auto A = rows.A(robot_.qdd());
    auto b = rows.lb();
    frameOrientationTaskRows(robot_.model(), robot_.data(), frame_, in.state->v, reference_, A, b);
    rows.ub() = rows.lb();
    error_.value() = logSO3(reference_.rotation * R.transpose());
  }

 private:
  /// Checks the parameters; when the target changed, sets it (both empty: taken at the next cycle).
  void configure(bool target_changed) {
    checkGain(*kp_, "kp");
    checkGain(*kd_, "kd");
    if (!target_changed) return;
    if (rpy_->size() != 0 && quaternion_->size() != 0) throw std::invalid_argument("give rpy or quaternion, not both");
    if (rpy_->size() != 0) {
      if (rpy_->size() != 3 || !rpy_->allFinite()) throw std::invalid_argument("rpy needs 3 finite angles (roll pitch yaw)");
      reference_.rotation = fromRollPitchYaw(*rpy_);
      has_target_ = true;
    } else if (quaternion_->size() != 0) {
      if (quaternion_->size() != 4 || !quaternion_->allFinite() || quaternion_->norm() < 1e-9)
        throw std::invalid_argument("quaternion needs 4 finite numbers x y z w, not all 0");
      const Eigen::Quaterniond q(Eigen::Vector4d(*quaternion_ / quaternion_->norm()));
      reference_.rotation = q.toRotationMatrix();
      has_target_ = true;
    } else {
      has_target_ = false;
    }
  }
  const core::RobotModel& robot_;
  core::Param<Eigen::VectorXd> rpy_, quaternion_;
  core::Param<double> kp_, kd_;
  FrameIndex frame_ = 0;
  OrientationReference reference_;
  bool has_target_ = false;
  core::SignalHandle error_;
};

}  // namespace

void registerTaskTerms(core::PluginRegistry& registry) {
  registry.addTerm<ComCoupling>("com_coupling", "CoM acceleration of the robot equals the preview's current CoM acceleration (eq. 15, 2 rows)");
  registry.addTerm<ComHeight>("com_height", "PD on the CoM height toward a reference (1 row)");
  registry.addTerm<FramePosition>("frame_position", "saturated PD of a frame origin toward a target position (eq. 17, 3 rows)");
  registry.addTerm<FrameOrientation>("frame_orientation", "PD of a frame orientation toward a target orientation (eq. 18, 3 rows)");
}

}  // namespace stride::wholebody::plugin
