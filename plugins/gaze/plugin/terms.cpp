// Terms of the gaze family: `gaze` (the camera frame's optical axis toward a 3-D point) and `axis_direction`
// (a frame axis along a fixed world direction), 2 acceleration-level rows with a PD each (gaze_row.hpp).
// Built against the installed framework only, like any out-of-tree plugin.
#include "register.hpp"
#include "stride/gaze/gaze_row.hpp"

#include <stride/core/plugin.hpp>
#include <stride/core/robot_term.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace stride::gaze {
namespace {

using core::CycleInput;
using core::ParameterSchema;
using core::SetupContext;

/// `v / ‖v‖`, or std::invalid_argument naming `what` when v is zero.
Eigen::Vector3d unitVector(const Eigen::Vector3d& v, const char* what) {
  if (!(v.norm() > 1e-9)) throw std::invalid_argument(std::string(what) + " must be a non-zero vector");
  return v.normalized();
}

/// The PD gains of gazeTaskRows (each gain's range is in its declaration): a finite max_velocity needs kd > 0.
GazeGains checkedGains(double kp, double kd, double max_velocity) {
  if (kd == 0.0 && std::isfinite(max_velocity)) throw std::invalid_argument("a finite max_velocity needs kd > 0");
  return {kp, kd, max_velocity};
}

/// The keys both terms declare: the robot, the frame, the PD gains.
struct AlignmentKeys {
  core::ComponentKey<core::RobotModel> robot;
  core::ParamKey<std::string> frame;
  core::ParamKey<double> kp, kd;
};

AlignmentKeys declareAlignment(ParameterSchema& s, core::Decl<std::string> frame) {
  return {.robot = core::RobotTerm::declareRobot(s),
          .frame = frame,
          .kp = s.real("kp").value(25.0).min(0.0).unit("1/s^2").live().doc("stiffness of the PD on the angle error"),
          .kd = s.real("kd").value(10.0).min(0.0).unit("1/s").live().doc("damping of the PD (critical for kp = 25)")};
}

/// What both terms share: the robot, one frame set up at load, and 2 equality rows J_e q̈ = π − β with the PD
/// of gazeTaskRows on the error the derived term's kinematics fill. A derived term reads its parameters in
/// configure() (called at load and on every parameter change) and calls finishSetup() from its constructor.
class AlignmentTerm : public core::RobotTerm {
 public:
  void onParameterChanged(std::string_view) override { configure(); }

  int rowCount(const CycleInput&) override { return 2; }

 protected:
  AlignmentTerm(SetupContext& ctx, const AlignmentKeys& p)
      : RobotTerm(ctx, p.robot), kp_(ctx.get(p.kp)), kd_(ctx.get(p.kd)), frame_(useFrame(ctx, p.frame)),
        kinematics_(model().nv) {}

  /// Checks what the declarations cannot (a bad value fails the load with the term's location) and declares
  /// the rows and the `error` signal (2, rad).
  void finishSetup(SetupContext& ctx) {
    configure();
    error_ = ctx.declareSignal("error", 2, "rad");
    ctx.declareRows(2);
  }

  virtual void configure() = 0;

  /// Writes the rows from kinematics_ and gains_ and publishes the error.
  void writeRows(core::Rows& rows) {
    gazeTaskRows(kinematics_, gains_, rows.A(qdd()), rows.lb());
    rows.ub() = rows.lb();
    error_.value() = kinematics_.error;
  }

  core::Param<double> kp_, kd_;
  FrameIndex frame_;
  GazeGains gains_;
  GazeKinematics kinematics_;
  core::SignalHandle error_;
};

class Gaze final : public AlignmentTerm {
 public:
  struct Parameters {
    AlignmentKeys alignment;
    core::ParamKey<Eigen::Vector3d> axis, target, target_velocity, target_acceleration;
    core::ParamKey<double> max_velocity;
  };
  static Parameters declare(ParameterSchema& s) {
    return {
        .alignment = declareAlignment(s, s.frame("frame").value("gaze").doc("camera frame (its origin is the optical centre)")),
        .axis = s.vec3("axis").value(Eigen::Vector3d::UnitX()).live().doc("optical axis in the camera frame (normalized at load)"),
        .target = s.vec3("target").unit("m").live().doc("point to look at, world frame"),
        .target_velocity = s.vec3("target_velocity").value(Eigen::Vector3d::Zero()).unit("m/s").live()
                               .doc("target velocity (feed-forward)"),
        .target_acceleration = s.vec3("target_acceleration").value(Eigen::Vector3d::Zero()).unit("m/s^2").live()
                                   .doc("target acceleration (feed-forward)"),
        .max_velocity = s.real("max_velocity").value(std::numeric_limits<double>::infinity()).positive().infinite()
                            .unit("rad/s").live().doc("bound on the desired rate of the gaze error (needs kd > 0)")};
  }

  Gaze(SetupContext& ctx, const Parameters& p)
      : AlignmentTerm(ctx, p.alignment),
        axis_param_(ctx.get(p.axis)),
        target_(ctx.get(p.target)),
        target_velocity_(ctx.get(p.target_velocity)),
        target_acceleration_(ctx.get(p.target_acceleration)),
        max_velocity_(ctx.get(p.max_velocity)) {
    finishSetup(ctx);
    angle_error_ = ctx.declareSignal("angle_error", 1, "rad");
  }

  void fillRows(const CycleInput& in, core::Rows& rows) override {
    GazeTarget t;
    t.position = *target_;
    t.velocity = *target_velocity_;
    t.acceleration = *target_acceleration_;
    gazeKinematics(model(), data(), frame_, axis_, t, in.state->v, kinematics_);
    writeRows(rows);
    angle_error_.value()(0) = kinematics_.angle;
  }

 private:
  void configure() override {
    axis_ = unitVector(*axis_param_, "axis");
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
  struct Parameters {
    AlignmentKeys alignment;
    core::ParamKey<Eigen::Vector3d> axis, direction;
  };
  static Parameters declare(ParameterSchema& s) {
    return {.alignment = declareAlignment(s, s.frame("frame").doc("the frame whose axis is aligned")),
            .axis = s.vec3("axis").value(Eigen::Vector3d::UnitZ()).live().doc("the axis in the frame (normalized at load)"),
            .direction = s.vec3("direction").value(Eigen::Vector3d::UnitZ()).live()
                             .doc("the world direction (normalized at load)")};
  }

  AxisDirection(SetupContext& ctx, const Parameters& p)
      : AlignmentTerm(ctx, p.alignment), axis_param_(ctx.get(p.axis)), direction_param_(ctx.get(p.direction)) {
    finishSetup(ctx);
  }

  void fillRows(const CycleInput& in, core::Rows& rows) override {
    axisDirectionKinematics(model(), data(), frame_, axis_, direction_, in.state->v, kinematics_);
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

namespace stride::gaze {

void registerTerms(core::PluginRegistry& registry) {
  registry.addTerm<Gaze>(
      "gaze", "camera optical axis toward a 3-D point: visual-servoing error theta*n in the image (2 rows), PD");
  registry.addTerm<AxisDirection>(
      "axis_direction", "a frame axis along a fixed world direction, e.g. the torso upright with its yaw free (2 rows), PD");
}

}  // namespace stride::gaze
