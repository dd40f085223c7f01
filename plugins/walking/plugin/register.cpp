// Entry points of the plugin library stride_walking.
#include "preview_component.hpp"
#include "schedule_component.hpp"
#include "terms.hpp"

#include <stride/core/plugin.hpp>

STRIDE_PLUGIN(registry) {
  using namespace stride::walking::plugin;
  registry.addComponent<ScheduleComponent>(
      "step_schedule", "fixed-timing alternating step sequence and preview sampling; implements SupportState");
  registry.addComponent<PreviewComponent>(
      "point_mass_preview", "condensed point-mass preview (eq. 10-14): blocks com_acc, cop, footsteps");
  registerPreviewTerms(registry);
  registerSwingTerms(registry);
  registerAnchorTerm(registry);
}
