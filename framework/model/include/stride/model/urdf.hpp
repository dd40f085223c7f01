#pragma once
/// \file
/// Building a Model from URDF (parsed by urdfdom).

#include <string>

#include "stride/model/model.hpp"

namespace stride {

/// Loads a URDF file into a floating-base Model. The root link becomes the free flyer; when the root is a
/// massless link (e.g. "world") with a single `floating` child joint, the floating joint's child is the root.
/// Revolute, continuous and prismatic joints become 1-DoF joints; fixed joints are merged into their parent body
/// and their child links become frames. Throws std::runtime_error naming the file and what is wrong (missing
/// file, XML/URDF errors reported by urdfdom, unsupported joint types, zero axes, negative masses).
/// urdfdom's messages are captured by swapping console_bridge's global output handler during the parse; parses
/// of several threads take turns (a lock), so models may be loaded from several threads.
Model loadUrdf(const std::string& path);

/// Same as loadUrdf for a URDF held in memory; `source` names it in error messages.
Model loadUrdfString(const std::string& xml, const std::string& source = "<string>");

}  // namespace stride
