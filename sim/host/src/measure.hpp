#pragma once
// What the host measures at the state a cycle's command is computed for (before the engine advances):
// read by the trackers and the log columns.
#include "host_setup.hpp"

#include <stride/model/data.hpp>

#include <Eigen/Core>

#include <vector>

namespace stride::sim::detail {

/// One cycle's measurements (world frame).
struct Measured {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();   ///< CoM [m]
  Eigen::Vector3d comv = Eigen::Vector3d::Zero();  ///< CoM velocity [m/s]
  Eigen::Vector3d hand = Eigen::Vector3d::Zero();  ///< hand frame origin [m]
  Eigen::Vector3d target = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< hand target [m] (NaN: none)
  double hand_error = std::numeric_limits<double>::quiet_NaN();  ///< |hand − target| [m] (NaN: no target)
  double tilt = 0;  ///< torso tilt from the vertical [rad]
  std::vector<bool> contact;  ///< per foot: in contact at this state (a copy: the engine advances before the row)
  bool have_cop = false;
  Eigen::Vector2d cop = Eigen::Vector2d::Zero();  ///< measured (ode) or ground-reaction (ideal) CoP [m] (NaN: none)
  Eigen::Vector2d plan_cop = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());  ///< planned CoP [m]
  /// The CoP the support check uses: the measured one, else the planned one.
  Eigen::Vector2d copForSupport() const { return have_cop ? cop : plan_cop; }
};

/// Fills Measured from the model, the engine and the controller; leaves the feet's, hand's and torso's
/// placements in `data` for the trackers and the columns.
class Measurer {
 public:
  Measurer(const Model& model, Data& data, const HostFrames& frames, TargetParameter target,
           const core::NamedVector* planned_cop, EngineKind engine);
  void measure(const core::Controller& c, const Engine& engine, const core::RobotState& state,
               const Eigen::VectorXd& qdd, Measured& m);
  /// The model data with this cycle's placements of the feet, hand and torso.
  const Data& data() const { return data_; }

 private:
  const Model& model_;
  Data& data_;
  const HostFrames& frames_;
  TargetParameter target_;
  const core::NamedVector* planned_cop_;
  EngineKind engine_;
};

}  // namespace stride::sim::detail
