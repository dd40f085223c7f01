#pragma once
/// @file terms.hpp
/// Registration of the term types of the whole-body plugin library `stride_wholebody`
/// (docs/wholebody-terms.md, section "Plugins"). Each term is a thin wrapper around a row function of
/// stride_wholebody_rows: it reads its parameters, asks the robot for its frames, and writes the rows
/// into the hierarchy every cycle without allocating.

#include <stride/core/plugin.hpp>

namespace stride::wholebody::plugin {

/// newton_euler, friction_cone, contact_wrench_limits, contact_maintenance, wrench_regularization,
/// joint_torque_limits.
void registerContactTerms(core::PluginRegistry& registry);
/// joint_acceleration_limits, joint_pd.
void registerJointTerms(core::PluginRegistry& registry);
/// com_coupling, com_height, frame_position, frame_orientation.
void registerTaskTerms(core::PluginRegistry& registry);

}  // namespace stride::wholebody::plugin
