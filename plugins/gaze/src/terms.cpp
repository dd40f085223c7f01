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

class Gaze final : public core::Term {
 public:
  static void declare(ParameterSchema& s) {
    s.component("robot").value("robot").doc("the robot");
    s.frame("frame").value("gaze").doc("camera frame (its origin is the optical centre)");
    s.vec3("axis").value(Eigen::Vector3d(Eigen::Vector3d::UnitX())).doc("optical axis in the camera frame (normalized at load)");
    s.vec3("target").doc("point to look at, world frame");
    s.vec3("target_velocity").value(Eigen::Vector3d(Eigen::Vector3d::Zero())).unit("m/s").doc("target velocity (feed-forward)");
    s.vec3("target_acceleration").value(Eigen::Vector3d(Eigen::Vector3d::Zero())).unit("m/s^2").doc("target acceleration (feed-forward)");
    s.real("kp").value(25.0).unit("1/s^2").doc("stiffness of the PD on the gaze error");
    s.real("kd").value(10.0).unit("1/s").doc("damping of the PD (critical for kp = 25)");
    s.real("max_velocity").value(std::numeric_limits<double>::infinity()).unit("rad/s")
        .doc("bound on the desired rate of the gaze error (needs kd > 0)");
  }

  explicit Gaze(SetupContext& ctx)
      : robot_(ctx.component<core::RobotModel>("robot")),
        axis_param_(ctx.param<Eigen::Vector3d>("axis")),
        target_(ctx.param<Eigen::Vector3d>("target")),
        target_velocity_(ctx.param<Eigen::Vector3d>("target_velocity")),
        target_acceleration_(ctx.param<Eigen::Vector3d>("target_acceleration")),
        kp_(ctx.param<double>("kp")),
        kd_(ctx.param<double>("kd")),
        max_velocity_(ctx.param<double>("max_velocity")),
        kinematics_(robot_.model().nv) {
    frame_ = ctx.component<core::RobotModel>("robot").useFrame(*ctx.param<std::string>("frame"));
    try {
      configure();
    } catch (const std::exception& e) {
      ctx.fail(e.what());
    }
    error_ = ctx.declareSignal("error", 2, "rad");
    angle_error_ = ctx.declareSignal("angle_error", 1, "rad");
    ctx.declareRows(2);
  }

  void onParameterChanged(std::string_view name) override {
    if (name == "frame") throw std::invalid_argument("frame cannot change at run time (its Jacobian is set up at load)");
    configure();
  }

  int rowCount(const CycleInput&) override { return 2; }

  void fillRows(const CycleInput& in, core::Rows& rows) override {
    GazeTarget t;
    t.position = *target_;
    t.velocity = *target_velocity_;
    t.acceleration = *target_acceleration_;
    gazeKinematics(robot_.model(), robot_.data(), frame_, axis_, t, in.state->v, kinematics_);
    gazeTaskRows(kinematics_, gains_, rows.A(robot_.qdd()), rows.lb());
    rows.ub() = rows.lb();
    error_.value() = kinematics_.error;
    angle_error_.value()(0) = kinematics_.angle;
  }

 private:
  void configure() {
    const Eigen::Vector3d a = *axis_param_;
    if (!(a.norm() > 1e-9) || !a.allFinite()) throw std::invalid_argument("axis must be a non-zero vector");
    axis_ = a.normalized();
    if (!target_->allFinite() || !target_velocity_->allFinite() || !target_acceleration_->allFinite())
      throw std::invalid_argument("target, target_velocity and target_acceleration must be finite");
    gains_ = {*kp_, *kd_, *max_velocity_};
    if (!(gains_.kp >= 0.0) || !std::isfinite(gains_.kp) || !(gains_.kd >= 0.0) || !std::isfinite(gains_.kd))
      throw std::invalid_argument("kp and kd must be >= 0 and finite");
    if (!(gains_.max_velocity > 0.0)) throw std::invalid_argument("max_velocity must be > 0 (inf for none)");
    if (gains_.kd == 0.0 && std::isfinite(gains_.max_velocity))
      throw std::invalid_argument("a finite max_velocity needs kd > 0");
  }

  const core::RobotModel& robot_;
  core::Param<Eigen::Vector3d> axis_param_, target_, target_velocity_, target_acceleration_;
  core::Param<double> kp_, kd_, max_velocity_;
  FrameIndex frame_ = 0;
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitX();
  GazeGains gains_;
  GazeKinematics kinematics_;
  core::SignalHandle error_, angle_error_;
};

/// A frame axis along a fixed world direction (axisDirectionKinematics), 2 rows, PD: e.g. the torso kept
/// upright (axis = direction = z) with its yaw free, so that a gaze task may turn it.
class AxisDirection final : public core::Term {
 public:
  static void declare(ParameterSchema& s) {
    s.component("robot").value("robot").doc("the robot");
    s.frame("frame").doc("the frame whose axis is aligned");
    s.vec3("axis").value(Eigen::Vector3d(Eigen::Vector3d::UnitZ())).doc("the axis in the frame (normalized at load)");
    s.vec3("direction").value(Eigen::Vector3d(Eigen::Vector3d::UnitZ())).doc("the world direction (normalized at load)");
    s.real("kp").value(25.0).unit("1/s^2").doc("stiffness of the PD on the angle error");
    s.real("kd").value(10.0).unit("1/s").doc("damping of the PD (critical for kp = 25)");
  }

  explicit AxisDirection(SetupContext& ctx)
      : robot_(ctx.component<core::RobotModel>("robot")),
        axis_param_(ctx.param<Eigen::Vector3d>("axis")),
        direction_param_(ctx.param<Eigen::Vector3d>("direction")),
        kp_(ctx.param<double>("kp")),
        kd_(ctx.param<double>("kd")),
        kinematics_(robot_.model().nv) {
    frame_ = ctx.component<core::RobotModel>("robot").useFrame(*ctx.param<std::string>("frame"));
    try {
      configure();
    } catch (const std::exception& e) {
      ctx.fail(e.what());
    }
    error_ = ctx.declareSignal("error", 2, "rad");
    ctx.declareRows(2);
  }

  void onParameterChanged(std::string_view name) override {
    if (name == "frame") throw std::invalid_argument("frame cannot change at run time (its Jacobian is set up at load)");
    configure();
  }

  int rowCount(const CycleInput&) override { return 2; }

  void fillRows(const CycleInput& in, core::Rows& rows) override {
    axisDirectionKinematics(robot_.model(), robot_.data(), frame_, axis_, direction_, in.state->v, kinematics_);
    gazeTaskRows(kinematics_, gains_, rows.A(robot_.qdd()), rows.lb());
    rows.ub() = rows.lb();
    error_.value() = kinematics_.error;
  }

 private:
  void configure() {
    for (const Eigen::Vector3d& x : {*axis_param_, *direction_param_})
      if (!(x.norm() > 1e-9) || !x.allFinite()) throw std::invalid_argument("axis and direction must be non-zero vectors");
    axis_ = axis_param_->normalized();
    direction_ = direction_param_->normalized();
    gains_ = {*kp_, *kd_};
    if (!(gains_.kp >= 0.0) || !std::isfinite(gains_.kp) || !(gains_.kd >= 0.0) || !std::isfinite(gains_.kd))
      throw std::invalid_argument("kp and kd must be >= 0 and finite");
  }

  const core::RobotModel& robot_;
  core::Param<Eigen::Vector3d> axis_param_, direction_param_;
  core::Param<double> kp_, kd_;
  FrameIndex frame_ = 0;
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitZ(), direction_ = Eigen::Vector3d::UnitZ();
  GazeGains gains_;
  GazeKinematics kinematics_;
  core::SignalHandle error_;
};

}  // namespace
}  // namespace stride::gaze

STRIDE_PLUGIN(registry) {
  registry.addTerm<stride::gaze::Gaze>(
      "gaze", "camera optical axis toward a 3-D point: visual-servoing error theta*n in the image (2 rows), PD");
  registry.addTerm<stride::gaze::AxisDirection>(
      "axis_direction", "a frame axis along a fixed world direction, e.g. the torso upright with its yaw free (2 rows), PD");
}
