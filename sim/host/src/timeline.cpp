// The scenario's parameter timeline applied to a controller.
#include <stride/sim/timeline.hpp>

#include <stride/core/controller.hpp>

#include <exception>
#include <string>

namespace stride::sim {

void applyTimelineEntry(core::Controller& c, const Scenario& sc, const TimelineEntry& e) {
  try {
    if (e.parameter == "active") {
      c.setActive(e.object, e.value == "true" || e.value == "1");
    } else if (e.parameter == "weight") {
      c.setWeight(e.object, std::stod(e.value));
    } else {
      c.setParameterText(e.object, e.parameter, e.value);
    }
  } catch (const std::exception& ex) {
    if (e.line == 0)
      throw ScenarioError("command line: --set " + e.object + "." + e.parameter + "=" + e.value + ": " + ex.what());
    throw ScenarioError(sc.file + ":" + std::to_string(e.line) + ": <set time=\"" + std::to_string(e.time) +
                        "\">: " + ex.what());
  }
}

}  // namespace stride::sim
