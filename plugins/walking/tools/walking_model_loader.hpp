// The walking model of a hierarchy file (stride::walking::WalkingModel), read through the core: the file
// is loaded by a Controller (every plugin, parameter and frame checked as for a run), then the parameters
// of its `point_mass_preview` component and of that component's `schedule` are read from the controller
// (Controller::parameter) and their words mapped by the functions the components use
// (stride/walking/parameters.hpp).
#pragma once

#include <stride/walking/recoverable_impulse.hpp>

#include <string>

namespace stride::walking::tools {

/// What stride-jstar reports about the model it used.
struct LoadedModel {
  WalkingModel model;
  std::string preview_component;   ///< name of the point_mass_preview component
  std::string schedule_component;  ///< name of its step_schedule component
};

/// Loads `hierarchy_file`. Throws stride::core::Error (file:line, element, parameter) on bad input.
LoadedModel loadWalkingModel(const std::string& hierarchy_file);

}  // namespace stride::walking::tools
