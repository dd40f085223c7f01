// Terms of the gaze family: `gaze` (the camera frame's optical axis toward a 3-D point) and `axis_direction`
// (a frame axis along a fixed world direction), 2 acceleration-level rows with a PD each (gaze_row.hpp).
// Built against the installed framework only, like any out-of-tree plugin.
#include "stride/gaze/gaze_row.hpp"

#include <stride/core/plugin.hpp>
#include <stride/core/robot_model.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace stride::gaze {
namespace {

using core::CycleInput;
using core::ParameterSchema;
using core::SetupContext;

/// `v / ‖v‖`, or std::invalid_argument naming `what` when v is zero or not finite.
Eigen::Vector3d unitVector(const Eigen::Vector3d& v, const char* what) {
  if (!(v.norm() > 1e-9) || !v.allFinite()) throw std::invalid_argument(std::string(what) + " must be a non-zero vector");
  return v.normalized();
}

/// The PD gains of gazeTaskRows, checked: kp, kd ≥ 0 and finite, max_velocity > 0 (a finite one needs kd > 0).
GazeGains checkedGains(double kp, double kd, double max_velocity) {
  if (!(kp >= 0.0) || !std::isfinite(kp) || !(kd >= 0.0) || !std::isfinite(kd))
    throw std::invalid_argument("kp and kd must be >= 0 and finite");
  if (!(max_velocity > 0.0)) throw std::invalid_argument("max_velocity must be > 0 (inf for none)");
  if (kd == 0.0 && std::isfinite(max_velocity)) throw std::invalid_argument("a finite max_velocity needs kd > 0");
  return {kp, kd, max_velocity};
}

/// What both terms share: the robot, one frame set up at load, and 2 equality rows J_e q̈ = π − β with the PD
/// of gazeTaskRows on the error the derived term's kinematics fill. A derived term reads its parameters in
/// configure() (called at load and on every parameter change) and calls finishSetup() from its constructor.
class AlignmentTerm : public core::Term {
 public:
  void onParameterChanged(std::string_view name) override {
    if (name == "frame") throw std::invalid_argument("frame cannot change at run time (its Jacobian is set up at load)");
    configure();
  }

  int rowCount(const CycleInput&) override { return 2; }

 protected:
  explicit AlignmentTerm(SetupContext& ctx)
      : robot_(ctx.component<core::RobotModel>("robot")),
        kp_(ctx.param<double>("kp")),
        kd_(ctx.param<double>("kd")),
        kinematics_(robot_.model().nv) {
    frame_ = ctx.component<core::RobotModel>("robot").useFrame(*ctx.param<std::string>("frame"));
  }

  /// Checks the parameters (a bad one fails the load with the term's location) and declares the rows and
  /// the `error` signal (2, rad).
  void finishSetup(SetupContext& ctx) {
    try {
      configure();
    } catch (const std::exception& e) {
      ctx.fail(e.what());
    }
    error_ = ctx.declareSignal("error", 2, "rad");
    ctx.declareRows(2);
  }

  virtual void configure() = 0;

  /// Writes the rows from kinematics_ and gains_ and publishes the error.
  void writeRows(core::Rows& rows) {
    gazeTaskRows(kinematics_, gains_, rows.A(robot_.qdd()), rows.lb());
    rows.ub() = rows.lb();
    error_.value() = kinematics_.error;
  }

  static void declarePd(ParameterSchema& s) {
    s.real("kp").value(25.0).unit("1/s^2").doc("stiffness of the PD on the angle error");
    s.real("kd").value(10.0).unit("1/s").doc("damping of the PD (critical for kp = 25)");
  }

  const core::RobotModel& robot_;
  core::Param<double> kp_, kd_;
  FrameIndex frame_ = 0;
  GazeGains gains_;
  GazeKinematics kinematics_;
  core::SignalHandle error_;
};

class Gaze final : public AlignmentTerm {
 public:
  static void declare(ParameterSchema& s) {
    s.component("robot").value("robot").doc("the robot");
    s.frame("frame").value("gaze").doc("camera frame (its origin is the optical centre)");
    s.vec3("axis").value(Eigen::Vector3d(Eigen::Vector3d::UnitX())).doc("optical axis in the camera frame (normalized at load)");
    s.vec3("target").doc("point to look at, world frame");
    s.vec3("target_velocity").value(Eigen::Vector3d(Eigen::Vector3d::Zero())).unit("m/s").doc("target velocity (feed-forward)");
    s.vec3("target_acceleration").value(Eigen::Vector3d(Eigen::Vector3d::Zero())).unit("m/s^2").doc("target acceleration (feed-forward)");
    declarePd(s);
    s.real("max_velocity").value(std::numeric_limits<double>::infinity()).infinite().unit("rad/s")
        .doc("bound on the desired rate of the gaze error (needs kd > 0)");
  }

  explicit Gaze(SetupContext& ctx)
      : AlignmentTerm(ctx),
        axis_param_(ctx.param<Eigen::Vector3d>("axis")),
        target_(ctx.param<Eigen::Vector3d>("target")),
        target_velocity_(ctx.param<Eigen::Vector3d>("target_velocity")),
        target_acceleration_(ctx.param<Eigen::Vector3d>("target_acceleration")),
        max_velocity_(ctx.param<double>("max_velocity")) {
    finishSetup(ctx);
    angle_error_ = ctx.declareSignal("angle_error", 1, "rad");
  }

  void fillRows(const CycleInput& in, core::Rows& rows) override {
    GazeTarget t;
    t.position = *target_;
    t.velocity = *target_velocity_;
    t.acceleration = *target_acceleration_;
    gazeKinematics(robot_.model(), robot_.data(), frame_, axis_, t, in.state->v, kinematics_);
    writeRows(rows);
    angle_error_.value()(0) = kinematics_.angle;
  }

 private:
  void configure() override {
    axis_ = unitVector(*axis_param_, "axis");
    if (!target_->allFinite() || !target_velocity_->allFinite() || !target_acceleration_->allFinite())
      throw std::invalid_argument("target, target_velocity and target_acceleration must be finite");
    gains_ = checkedGains(*kp_, *kd_, *max_velocity_);
  }

  core::Param<Eigen::Vector3d> axis_param_, target_, target_velocity_, target_acceleration_;
  core::Param<double> max_velocity_;
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitX();
  core::SignalHandle angle_error_;
};

/// A frame axis along a fixed world direction (axisDirectionKinematics), 2 rows, PD: e.g. the torso kept
/// upright (axis = direction = z) with its yaw free, so that a gaze task may turn it.
class AxisDirection final : public AlignmentTerm {
 public:
  static void declare(ParameterSchema& s) {
    s.component("robot").value("robot").doc("the robot");
    s.frame("frame").doc("the frame whose axis is aligned");
    s.vec3("axis").value(Eigen::Vector3d(Eigen::Vector3d::UnitZ())).doc("the axis in the frame (normalized at load)");
    s.vec3("direction").value(Eigen::Vector3d(Eigen::Vector3d::UnitZ())).doc("the world direction (normalized at load)");
    declarePd(s);
  }

  explicit AxisDirection(SetupContext& ctx)
      : AlignmentTerm(ctx),
        axis_param_(ctx.param<Eigen::Vector3d>("axis")),
        direction_param_(ctx.param<Eigen::Vector3d>("direction")) {
    finishSetup(ctx);
  }

  void fillRows(const CycleInput& in, core::Rows& rows) override {
    axisDirectionKinematics(robot_.model(), robot_.data(), frame_, axis_, direction_, in.state->v, kinematics_);
    writeRows(rows);
  }

 private:
  void configure() override {
    axis_ = unitVector(*axis_param_, "axis");
    direction_ = unitVector(*direction_param_, "direction");
    gains_ = checkedGains(*kp_, *kd_, std::numeric_limits<double>::infinity());
  }

  core::Param<Eigen::Vector3d> axis_param_, direction_param_;
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitZ(), direction_ = Eigen::Vector3d::UnitZ();
};

}  // namespace
}  // namespace stride::gaze

STRIDE_PLUGIN(registry) {
  registry.addTerm<stride::gaze::Gaze>(
      "gaze", "camera optical axis toward a 3-D point: visual-servoing error theta*n in the image (2 rows), PD");
  registry.addTerm<stride::gaze::AxisDirection>(
      "axis_direction", "a frame axis along a fixed world direction, e.g. the torso upright with its yaw free (2 rows), PD");
}
