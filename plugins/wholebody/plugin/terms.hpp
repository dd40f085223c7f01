#pragma once
/// \file
/// Registration of the term types of the whole-body plugin library `stride_wholebody`
/// (docs/wholebody-terms.md, section "Plugins"). Each term is a thin wrapper around a row function of
/// stride_wholebody_rows: it declares its parameters as typed keys (with their ranges and whether they may change
/// between cycles), asks the robot for its frames, and writes the rows into the hierarchy every cycle without
/// allocating.

#include <stdexcept>
#include <string>

#include <stride/core/plugin.hpp>

namespace stride::wholebody::plugin {

// The core's plugin vocabulary, named once for the family's term and component files.
using core::ComponentKey;
using core::CycleInput;
using core::ParameterSchema;
using core::ParamKey;
using core::RobotModel;
using core::SetupContext;

/// The name of the component a Component-type parameter names (for messages).
template <class Key>
const std::string& componentName(core::SetupContext& ctx, Key key) {
  return *ctx.get(core::ParamKey<std::string>{key.index});
}

/// newton_euler, friction_cone, contact_wrench_limits, contact_maintenance, wrench_regularization,
/// joint_torque_limits.
void registerContactTerms(core::PluginRegistry& registry);
/// joint_acceleration_limits, joint_pd.
void registerJointTerms(core::PluginRegistry& registry);
/// com_coupling, com_height, frame_position, frame_orientation.
void registerTaskTerms(core::PluginRegistry& registry);

}  // namespace stride::wholebody::plugin
