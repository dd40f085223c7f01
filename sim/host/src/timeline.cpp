// The scenario's parameter timeline applied to a controller.
#include <stride/sim/timeline.hpp>

#include <stride/core/controller.hpp>

#include <exception>
#include <string>

namespace stride::sim {

void applyParameterChange(core::Controller& c, const std::string& object, const std::string& parameter,
                          const std::string& value) {
  if (parameter == "active") {
    c.setActive(object, value == "true" || value == "1");
  } else if (parameter == "weight") {
    c.setWeight(object, std::stod(value));
  } else {
    c.setParameterText(object, parameter, value);
  }
}

void applyTimelineEntry(core::Controller& c, const Scenario& sc, const TimelineEntry& e) {
  try {
    applyParameterChange(c, e.object, e.parameter, e.value);
  } catch (const std::exception& ex) {
    if (e.line == 0)
      throw ScenarioError("command line: --set " + e.object + "." + e.parameter + "=" + e.value + ": " + ex.what());
    throw ScenarioError(sc.file + ":" + std::to_string(e.line) + ": <set time=\"" + std::to_string(e.time) +
                        "\">: " + ex.what());
  }
}

}  // namespace stride::sim
