/// \file
/// The robot state given to the controller each cycle, and what the core needs from the robot component.
#pragma once

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <vector>

namespace stride::core {

/// Measured (or simulated) state of a floating-base robot, in the conventions of the model:
/// q ∈ R^{nq}, nq = 7 + nj: [root position (3, world); root quaternion (x, y, z, w); joints in model order];
/// v ∈ R^{nv}, nv = 6 + nj: [root linear velocity (3, world); root angular velocity (3, world); joints].
struct RobotState {
  Eigen::VectorXd q;
  Eigen::VectorXd v;
};

/// Implemented by the component that the XML names in `<robot>`. The core uses it to check frame-name
/// parameters at load time and to get an initial state (`stride-check`, the first cycle of a host).
class RobotInterface {
 public:
  virtual ~RobotInterface() = default;
  virtual int nq() const = 0;
  virtual int nv() const = 0;
  virtual bool hasFrame(std::string_view name) const = 0;
  virtual std::vector<std::string> frameNames() const = 0;
  /// The state the robot starts in (e.g. half-sitting at rest).
  virtual RobotState initialState() const = 0;

  /// Latency compensation (`<latency periods>` of the hierarchy file, Controller::update): whether predict()
  /// is implemented. A hierarchy that asks for it with a robot that cannot is refused at load time.
  virtual bool predicts() const { return false; }
  /// `out` = `measured` advanced by `periods` control periods of `dt` under the commands the robot will
  /// execute meanwhile: the ones it was given in the last `periods` cycles, oldest first (the oldest one it
  /// has where fewer were given), each held over its period. `out` has the sizes of `measured`. Returns
  /// false when no command was given yet (`out` = `measured`). No allocation.
  virtual bool predict(const RobotState& measured, int periods, double dt, RobotState& out) const {
    (void)periods;
    (void)dt;
    out.q = measured.q;
    out.v = measured.v;
    return false;
  }
};

}  // namespace stride::core
