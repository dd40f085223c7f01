#include "measure.hpp"

#include <stride/sim/impact.hpp>

#include <stride/model/center_of_mass.hpp>
#include <stride/model/kinematics.hpp>

#include <algorithm>
#include <cmath>

namespace stride::sim::detail {

Measurer::Measurer(const Model& model, Data& data, const HostFrames& frames, TargetParameter target,
                   const core::NamedVector* planned_cop, EngineKind engine)
    : model_(model), data_(data), frames_(frames), target_(std::move(target)), planned_cop_(planned_cop), engine_(engine) {}

void Measurer::measure(const core::Controller& c, const Engine& engine, const core::RobotState& state,
                       const Eigen::VectorXd& qdd, Measured& m) {
  jacobianCenterOfMass(model_, data_, state.q);
  m.com = data_.com;
  m.comv = data_.com_jacobian * state.v;
  forwardKinematics(model_, data_, state.q);
  for (auto f : frames_.feet) updateFramePlacement(model_, data_, f);
  updateFramePlacement(model_, data_, frames_.hand);
  updateFramePlacement(model_, data_, frames_.torso);
  m.hand = data_.frame_translation[frames_.hand];
  if (target_.any()) {
    m.target = target_.read(c);
    m.hand_error = (m.hand - m.target).norm();
  }
  const Eigen::Matrix3d R = data_.frame_translation.empty() ? Eigen::Matrix3d::Identity() : data_.frame_rotation[frames_.torso];
  m.tilt = std::acos(std::clamp(R(2, 2), -1.0, 1.0));
  m.contact = engine.feetInContact();
  m.have_cop = engine_ == EngineKind::Ode ? engine.measuredCop(m.cop)
                                          : groundReactionCop(model_, data_, state.q, state.v, qdd, m.cop);
  if (!m.have_cop) m.cop.setConstant(std::numeric_limits<double>::quiet_NaN());
  m.plan_cop.setConstant(std::numeric_limits<double>::quiet_NaN());
  if (planned_cop_ && planned_cop_->size >= 2) m.plan_cop = planned_cop_->data.head<2>();
}

}  // namespace stride::sim::detail
