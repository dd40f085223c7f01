#pragma once
/// @file description.hpp
/// What the whole-body plugins read from a robot description file (robots/<robot>/<robot>.robot.xml):
/// the contact surfaces (sole frames and rectangles) and the controller defaults.

#include <optional>
#include <string>
#include <vector>

#include <stride/plugins/support_state.hpp>

namespace stride::wholebody::plugin {

/// The parts of a robot description the whole-body family uses.
struct RobotDescription {
  std::vector<stride::plugins::ContactSurface> surfaces;  ///< `<contacts><surface>`, in file order
  std::optional<double> friction;   ///< `<controller_defaults><contact_friction force>`
  std::optional<double> torsional;  ///< `<controller_defaults><contact_friction torsional>`
  std::optional<double> com_height; ///< `<controller_defaults><com_height value>` (m)
  std::string default_posture;      ///< name of the `<posture default="true">` ("" if none)
};

/// Reads `file`. Throws std::invalid_argument naming the file, line and element for an unreadable file or a
/// surface without frame or rectangle. An empty `file` gives an empty description.
RobotDescription readRobotDescription(const std::string& file);

}  // namespace stride::wholebody::plugin
