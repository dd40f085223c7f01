/// \file
/// Base of the terms that write rows on the robot: it holds the robot component and hands the term its
/// model, this cycle's data and state, the q̈ block, and the kinematics of the frames it asked for.
///
/// \code
/// class HandHeight final : public stride::core::RobotTerm {
///  public:
///   struct Parameters {
///     ComponentKey<RobotModel> robot;
///     ParamKey<std::string> frame;
///     ParamKey<double> height;
///   };
///   static Parameters declare(ParameterSchema& s) {
///     return {.robot = declareRobot(s),
///             .frame = s.frame("frame").doc("hand frame"),
///             .height = s.real("height").unit("m").live().doc("target height of the frame origin")};
///   }
///   HandHeight(SetupContext& ctx, const Parameters& p)
///       : RobotTerm(ctx, p.robot), hand_(useFrame(ctx, p.frame)), height_(ctx.get(p.height)) {
///     ctx.declareRows(1);
///   }
///   int rowCount(const CycleInput&) override { return 1; }
///   void fillRows(const CycleInput&, Rows& rows) override {
///     const FrameKinematics f = frame(hand_);                       // p (3), R (3×3), J (6×nv), J̇q̇ (6)
///     rows.A(qdd()) = f.jacobian.row(2);                            // z row of the linear part
///     rows.setEqual(Eigen::Matrix<double, 1, 1>(25.0 * (*height_ - f.position.z()) - f.bias(2)));
///   }
///  private:
///   stride::FrameIndex hand_;
///   Param<double> height_;
/// };
/// \endcode
#pragma once

#include <stride/core/object.hpp>
#include <stride/core/robot_model.hpp>

#include <string>

namespace stride::core {

/// World kinematics of one frame this cycle (references into the robot's data, valid during the cycle).
struct FrameKinematics {
  const Eigen::Vector3d& position;  ///< ⁰p_f (m)
  const Eigen::Matrix3d& rotation;  ///< ⁰R_f
  const stride::Matrix6X& jacobian; ///< 6×nv J_f = [linear; angular], world-aligned at the frame origin
  const stride::Vector6& bias;      ///< J̇_f q̇ = [classical linear; angular] acceleration at q̈ = 0
};

class RobotTerm : public Term {
 public:
  /// The parameter every robot term declares: `robot`, the robot component (default "robot").
  static ComponentKey<RobotModel> declareRobot(ParameterSchema& s) {
    return s.component<RobotModel>("robot").value("robot").doc("the robot component");
  }

 protected:
  RobotTerm(SetupContext& ctx, ComponentKey<RobotModel> robot) : robot_(ctx.get(robot)) {}

  const RobotModel& robot() const { return robot_; }
  const stride::Model& model() const { return robot_.model(); }
  const stride::Data& data() const { return robot_.data(); }
  /// The state of this cycle (valid from the first update of the robot).
  const RobotState& state() const { return robot_.state(); }
  /// The q̈ block (nv = 6 + nj).
  const VariableRef& qdd() const { return robot_.qdd(); }

  /// Asks for the frame a Frame parameter names: its Jacobian and bias are computed every cycle. At
  /// construction only (the core has checked that the frame exists).
  stride::FrameIndex useFrame(SetupContext& ctx, ParamKey<std::string> frame) {
    return robot_.useFrame(*ctx.get(frame));
  }
  /// The same for a frame named in code.
  stride::FrameIndex useFrame(const std::string& name) { return robot_.useFrame(name); }
  /// Kinematics of a frame asked for with useFrame, this cycle.
  FrameKinematics frame(stride::FrameIndex f) const {
    const stride::Data& d = robot_.data();
    const auto i = static_cast<std::size_t>(f);
    return {d.frame_translation[i], d.frame_rotation[i], d.frame_jacobian[i], d.frame_bias[i]};
  }

 private:
  RobotModel& robot_;
};

}  // namespace stride::core
