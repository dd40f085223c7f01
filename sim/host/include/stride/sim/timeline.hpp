#pragma once
/// \file
/// The scenario's parameter timeline (<set> entries, docs/sim.md) applied to a controller: shared by the
/// host loop and by the tools that replay a recorded run through the controller.

#include <stride/sim/scenario.hpp>

#include <string>

namespace stride::core {
class Controller;
}

namespace stride::sim {

/// Changes `object.parameter` to `value` (text): `active` switches a term, `weight` sets a weight, anything
/// else is a plugin parameter in its text form (Controller::setParameterText). Throws what the controller
/// throws (stride::core::ConfigError), std::invalid_argument for a weight that is not a number.
void applyParameterChange(core::Controller& controller, const std::string& object, const std::string& parameter,
                          const std::string& value);

/// Applies one timeline entry (applyParameterChange): `active` switches a term, `weight` sets a weight, anything else is a plugin
/// parameter in its text form (Controller::setParameterText). Throws ScenarioError located at the entry's
/// line of the scenario file (or naming the `--set` of the command line, line 0) with the controller's reason.
void applyTimelineEntry(core::Controller& controller, const Scenario& scenario, const TimelineEntry& entry);

}  // namespace stride::sim
