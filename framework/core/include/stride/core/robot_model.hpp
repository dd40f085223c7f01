/// \file
/// The built-in robot component, type `robot_model` (the default type of `<robot>`): the kinematic and
/// dynamic model of the robot and its measured state, updated once per cycle before every other component.
///
/// XML:  `<robot name="robot" description="../robots/hrp2/hrp2.robot.xml" posture="half_sitting"/>`
///       or `<robot urdf="robot.urdf"/>` (paths relative to the XML file).
///
/// It declares the variable block `qdd` (size nv: [p̈ (3); ω̇ (3); q̈ joints], world-aligned) and computes each
/// cycle, for the state given to Controller::update:
///   data.H (nv×nv), data.h (nv), data.com, data.com_jacobian (3×nv), data.com_bias (J̇_com q̇), and for every
///   frame some plugin asked for with useFrame(): data.frame_jacobian[f] (6×nv, [linear; angular],
///   world-aligned at the frame origin) and data.frame_bias[f] (J̇_f q̇).
/// Its safe value for the `safe` failure policy is q̈ = −damping · v.
/// For latency compensation it keeps the q̈ of its last commands and predicts the state under them:
/// v ← v + q̈ dt, q ← q ⊕ (v dt + q̈ dt²/2) per period (RobotInterface::predict).
///
/// A term uses it through a component key, most simply by deriving from RobotTerm (robot_term.hpp):
/// \code
///   .robot = RobotTerm::declareRobot(s),                      // in declare()
///   ...
///   RobotTerm(ctx, p.robot), hand_(useFrame(ctx, p.frame))     // in the constructor
///   ...
///   rows.A(qdd()) = frame(hand_).jacobian.topRows<3>();       // each cycle
/// \endcode
#pragma once

#include <stride/core/cycle.hpp>
#include <stride/core/object.hpp>
#include <stride/core/robot.hpp>
#include <stride/core/robot_description.hpp>
#include <stride/model/data.hpp>
#include <stride/model/model.hpp>

#include <memory>
#include <string>
#include <vector>

namespace stride::core {

/// A named posture of the robot description as a configuration of the model: an initial state at rest.
struct Posture {
  std::string name;
  Eigen::VectorXd q;  ///< nq
};

class RobotModel final : public Component, public RobotInterface {
 public:
  struct Parameters {
    ParamKey<std::string> description, urdf, posture;
    ParamKey<double> damping;
  };
  static Parameters declare(ParameterSchema& schema);
  RobotModel(SetupContext& ctx, const Parameters& p);
  ~RobotModel() override;

  /// The model (immutable) and the results of this cycle's algorithms.
  const stride::Model& model() const { return *model_; }
  const stride::Data& data() const { return *data_; }
  /// Asks for frame `name`'s Jacobian and bias every cycle; returns its index in data().frame_jacobian.
  /// Call at construction (throws ConfigError UnknownFrame naming the robot's frames).
  stride::FrameIndex useFrame(const std::string& name);
  /// The q̈ block (nv).
  const VariableRef& qdd() const { return qdd_; }
  /// The state of this cycle (valid from the first update()).
  const RobotState& state() const { return *state_; }
  /// The robot description, read once at load and checked against the model (robot_description.hpp); empty,
  /// with file "", when only a URDF was given.
  const RobotDescription& description() const { return description_; }
  /// Robot description file ("" when only a URDF was given).
  const std::string& descriptionFile() const { return description_.file; }
  /// Postures of the description, as configurations of the model.
  const std::vector<Posture>& postures() const { return postures_; }

  // Component
  void update(const CycleInput& in) override;
  void safeValue(const VariableRef& block, const CycleInput& in, Eigen::Ref<Eigen::VectorXd> out) const override;
  void afterSolve(const CycleInput& in, const Solution& solution) override;

  // RobotInterface
  int nq() const override { return model_->nq; }
  int nv() const override { return model_->nv; }
  bool hasFrame(std::string_view name) const override;
  std::vector<std::string> frameNames() const override;
  RobotState initialState() const override;
  bool predicts() const override { return true; }
  bool predict(const RobotState& measured, int periods, double dt, RobotState& out) const override;

 private:
  std::unique_ptr<stride::Model> model_;
  std::unique_ptr<stride::Data> data_;
  std::vector<stride::FrameIndex> frames_;
  std::vector<Posture> postures_;
  Eigen::VectorXd q0_;
  RobotDescription description_;
  Param<double> damping_;
  VariableHandle qdd_;
  const RobotState* state_ = nullptr;
  // Latency compensation: q̈ of the last commands (a ring, newest at commanded_[(next_ + size − 1) % size]).
  std::vector<Eigen::VectorXd> commanded_;
  int next_ = 0, given_ = 0;
  mutable Eigen::VectorXd step_, q_next_;
  std::string name_;
  Location where_;
};

}  // namespace stride::core
