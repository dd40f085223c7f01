// Task terms: CoM coupling to the preview (eq. 15), CoM height, frame position (eq. 17) and orientation (eq. 18).
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include <stride/core/robot_term.hpp>

#include "stride/wholebody/com_coupling.hpp"
#include "stride/wholebody/frame_tasks.hpp"
#include "stride/wholebody/so3.hpp"
#include "terms.hpp"

namespace stride::wholebody::plugin {
namespace {

/// Eq. 15: J_com^{xy} q̈ + J̇_com^{xy} q̇ = c̈₀, 2 equality rows on q̈ and the preview's CoM acceleration block.
class ComCoupling final : public core::RobotTerm {
 public:
  struct Parameters {
    ComponentKey<RobotModel> robot;
    ParamKey<std::string> variable;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.robot = declareRobot(s),
            .variable = s.string("variable").value("com_acc").doc(
                "block of the current CoM acceleration (x, y), declared by the walking preview")};
  }
  ComCoupling(SetupContext& ctx, const Parameters& p) : RobotTerm(ctx, p.robot) {
    const std::string& name = *ctx.get(p.variable);
    try {
      com_acc_ = ctx.variable(name);
    } catch (const core::ConfigError& e) {
      throw core::ConfigError(core::ConfigErrorKind::UnknownVariable, ctx.where(),
                              "com_coupling needs the CoM acceleration block '" + name +
                                  "' (2 variables), declared by the walking preview component (point_mass_preview); "
                                  "add that component to <components> or set variable=\"...\" (" + e.detail() + ")");
    }
    if (com_acc_.maxSize() != 2)
      ctx.fail(p.variable, "the block '" + name + "' has " + std::to_string(com_acc_.maxSize()) +
                               " variables; com_coupling needs the CoM acceleration (x, y): 2");
    ctx.declareRows(2);
  }
  int rowCount(const CycleInput&) override { return com_acc_.size() == 2 ? 2 : 0; }
  void fillRows(const CycleInput&, core::Rows& rows) override {
    auto A_qdd = rows.A(qdd());
    auto A_com = rows.A(com_acc_);
    auto b = rows.lb();
    comCouplingRows(model(), data(), A_qdd, A_com, b);
    rows.setEqual(b);
  }

 private:
  core::VariableRef com_acc_;
};

/// CoM height: J_com^z q̈ + J̇_com^z q̇ = K_p (z_ref − c_z) − K_d ċ_z, 1 equality row.
class ComHeight final : public core::RobotTerm {
 public:
  struct Parameters {
    ComponentKey<RobotModel> robot;
    ParamKey<double> height, kp, kd;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.robot = declareRobot(s),
            .height = s.real("height").value(0.0).min(0.0).unit("m").live().doc(
                "reference CoM height; 0 = the robot description's <com_height>"),
            .kp = s.real("kp").value(100.0).min(0.0).unit("1/s^2").live().doc("stiffness of the height PD"),
            .kd = s.real("kd").value(20.0).min(0.0).unit("1/s").live().doc("damping of the height PD (critical for kp = 100)")};
  }
  ComHeight(SetupContext& ctx, const Parameters& p)
      : RobotTerm(ctx, p.robot), height_(ctx.get(p.height)), kp_(ctx.get(p.kp)), kd_(ctx.get(p.kd)) {
    description_height_ = robot().description().com_height;
    ctx.locatedAt(p.height, [&] { checkHeight(); });
    ctx.declareRows(1);
  }
  void onParameterChanged(std::string_view) override { checkHeight(); }
  int rowCount(const CycleInput&) override { return 1; }
  void fillRows(const CycleInput& in, core::Rows& rows) override {
    auto A = rows.A(qdd());
    auto b = rows.lb();
    const double z = *height_ != 0.0 ? *height_ : *description_height_;
    comHeightRow(model(), data(), in.state->v, {z, *kp_, *kd_}, A, b);
    rows.setEqual(b);
  }

 private:
  /// height = 0 needs the description's height.
  void checkHeight() const {
    if (*height_ == 0.0 && !description_height_)
      throw std::invalid_argument("height = 0 takes the robot description's <controller_defaults><com_height>, "
                                  "which it does not give; set height");
  }
  core::Param<double> height_, kp_, kd_;
  std::optional<double> description_height_;
};

/// Eq. 17: J_lin q̈ + J̇_lin q̇ = saturated PD toward the target, 3 equality rows.
class FramePosition final : public core::RobotTerm {
 public:
  struct Parameters {
    ComponentKey<RobotModel> robot;
    ParamKey<std::string> frame;
    ParamKey<Eigen::Vector3d> target, target_velocity, target_acceleration;
    ParamKey<double> kp, kd, max_velocity, max_acceleration;
  };
  static Parameters declare(ParameterSchema& s) {
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    return {.robot = declareRobot(s),
            .frame = s.frame("frame").doc("frame whose origin is driven to the target"),
            .target = s.vec3("target").unit("m").live().doc("target position p* of the frame origin, world frame"),
            .target_velocity = s.vec3("target_velocity").value(zero).unit("m/s").live().doc("target velocity (feed-forward)"),
            .target_acceleration = s.vec3("target_acceleration").value(zero).unit("m/s^2").live()
                                       .doc("target acceleration (feed-forward)"),
            .kp = s.real("kp").value(25.0).min(0.0).unit("1/s^2").live().doc("stiffness of the PD"),
            .kd = s.real("kd").value(10.0).min(0.0).unit("1/s").live().doc("damping of the PD (critical for kp = 25)"),
            .max_velocity = s.real("max_velocity").value(kInfinity).positive().infinite().unit("m/s").live()
                                .doc("saturation of the PD's desired velocity, > 0 (needs kd > 0; inf = none)"),
            .max_acceleration = s.real("max_acceleration").value(kInfinity).positive().infinite().unit("m/s^2").live()
                                    .doc("saturation of the commanded acceleration, > 0 (inf = none)")};
  }
  FramePosition(SetupContext& ctx, const Parameters& p)
      : RobotTerm(ctx, p.robot),
        target_(ctx.get(p.target)),
        target_velocity_(ctx.get(p.target_velocity)),
        target_acceleration_(ctx.get(p.target_acceleration)),
        kp_(ctx.get(p.kp)),
        kd_(ctx.get(p.kd)),
        max_velocity_(ctx.get(p.max_velocity)),
        max_acceleration_(ctx.get(p.max_acceleration)),
        frame_(useFrame(ctx, p.frame)) {
    ctx.locatedAt(p.max_velocity, [&] { checkSaturation(); });
    error_ = ctx.declareSignal("error", 3, "m");
    ctx.declareRows(3);
  }
  void onParameterChanged(std::string_view) override { checkSaturation(); }
  int rowCount(const CycleInput&) override { return 3; }
  void fillRows(const CycleInput& in, core::Rows& rows) override {
    auto A = rows.A(qdd());
    auto b = rows.lb();
    const PositionReference reference{*target_, *target_velocity_, *target_acceleration_};
    framePositionTaskRows(model(), data(), frame_, in.state->v, reference, gains(), A, b);
    rows.setEqual(b);
    error_.value() = *target_ - frame(frame_).position;
  }

 private:
  PositionGains gains() const { return {*kp_, *kd_, *max_velocity_, *max_acceleration_}; }
  /// The saturated PD is written on the desired velocity: a finite max_velocity needs kd > 0.
  void checkSaturation() const {
    if (*kd_ == 0.0 && std::isfinite(*max_velocity_))
      throw std::invalid_argument("a finite max_velocity needs kd > 0 (the saturated PD is written on the desired velocity)");
  }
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
class FrameOrientation final : public core::RobotTerm {
 public:
  struct Parameters {
    ComponentKey<RobotModel> robot;
    ParamKey<std::string> frame;
    ParamKey<Eigen::VectorXd> rpy, quaternion;
    ParamKey<double> kp, kd, max_acceleration;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.robot = declareRobot(s),
            .frame = s.frame("frame").doc("frame whose orientation is driven"),
            .rpy = s.vector("rpy").value(Eigen::VectorXd()).unit("rad").live().doc(
                "target orientation as roll pitch yaw, R = Rz Ry Rx (empty: see quaternion)"),
            .quaternion = s.vector("quaternion").value(Eigen::VectorXd()).live().doc(
                "target orientation as a quaternion x y z w (empty with rpy empty: the frame's orientation at the first cycle)"),
            .kp = s.real("kp").value(25.0).min(0.0).unit("1/s^2").live().doc("stiffness of the orientation PD"),
            .kd = s.real("kd").value(10.0).min(0.0).unit("1/s").live().doc("damping of the orientation PD (critical for kp = 25)"),
            .max_acceleration = s.real("max_acceleration").value(kInfinity).positive().infinite().unit("rad/s^2").live()
                                    .doc("saturation of the commanded angular acceleration's norm, > 0 (inf = none)")};
  }
  FrameOrientation(SetupContext& ctx, const Parameters& p)
      : RobotTerm(ctx, p.robot),
        rpy_(ctx.get(p.rpy)),
        quaternion_(ctx.get(p.quaternion)),
        kp_(ctx.get(p.kp)),
        kd_(ctx.get(p.kd)),
        max_acceleration_(ctx.get(p.max_acceleration)),
        frame_(useFrame(ctx, p.frame)) {
    ctx.locatedAt(rpy_->size() != 0 ? p.rpy : p.quaternion, [&] { setTarget(); });
    error_ = ctx.declareSignal("error", 3, "rad");
    ctx.declareRows(3);
  }
  void onParameterChanged(std::string_view name) override {
    if (name == "rpy" || name == "quaternion") setTarget();
  }
  int rowCount(const CycleInput&) override { return 3; }
  void fillRows(const CycleInput& in, core::Rows& rows) override {
    const Matrix3& R = frame(frame_).rotation;
    if (!has_target_) {  // hold the orientation the frame has when the controller starts
      reference_.rotation = R;
      has_target_ = true;
    }
    reference_.kp = *kp_;
    reference_.kd = *kd_;
    reference_.max_acceleration = *max_acceleration_;
    auto A = rows.A(qdd());
    auto b = rows.lb();
    frameOrientationTaskRows(model(), data(), frame_, in.state->v, reference_, A, b);
    rows.setEqual(b);
    error_.value() = logSO3(reference_.rotation * R.transpose());
  }

 private:
  /// Sets the target from rpy or quaternion (both empty: taken at the next cycle).
  void setTarget() {
    if (rpy_->size() != 0 && quaternion_->size() != 0) throw std::invalid_argument("give rpy or quaternion, not both");
    if (rpy_->size() != 0) {
      if (rpy_->size() != 3) throw std::invalid_argument("rpy needs 3 angles (roll pitch yaw)");
      reference_.rotation = fromRollPitchYaw(*rpy_);
      has_target_ = true;
    } else if (quaternion_->size() != 0) {
      if (quaternion_->size() != 4 || quaternion_->norm() < 1e-9)
        throw std::invalid_argument("quaternion needs 4 numbers x y z w, not all 0");
      const Eigen::Quaterniond q(Eigen::Vector4d(*quaternion_ / quaternion_->norm()));
      reference_.rotation = q.toRotationMatrix();
      has_target_ = true;
    } else {
      has_target_ = false;
    }
  }
  core::Param<Eigen::VectorXd> rpy_, quaternion_;
  core::Param<double> kp_, kd_, max_acceleration_;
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
