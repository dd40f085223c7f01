#pragma once
// One command of the page applied at a cycle boundary: a parameter, a term on or off, a push.
#include <stride/live/command.hpp>
#include <stride/sim/engine.hpp>

#include <stride/core/controller.hpp>
#include <stride/model/model.hpp>

#include <string>

namespace stride::sim::detail {

/// Applies a Set, Active or Push command at simulated time `t`; returns what was done ("hand.target =
/// 1.2 -0.8 0.9"). Throws what the controller throws (stride::core::ConfigError: unknown object or
/// parameter, not live, wrong type, out of the declared range) or std::invalid_argument (a push on a body that
/// is not a frame of the robot, a path parameter), each message naming the object, parameter or body.
std::string applyCommand(const live::Command& c, core::Controller& controller, Engine& engine, const Model& model,
                         double t);

/// The command's value as the controller takes it (ParamValue of its ValueKind).
core::ParamValue commandValue(const live::Command& c);

}  // namespace stride::sim::detail
