/// \file
/// The words of the walking parameters that name a mode of the library, in one place: the `step_schedule`
/// and `point_mass_preview` components declare their choices with these lists and map the chosen word with
/// these functions, and so does a tool that reads the same parameters from a loaded controller
/// (stride-jstar). Names are those of docs/walking-plugins.md.
#pragma once

#include "stride/walking/preview.hpp"
#include "stride/walking/step_schedule.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace stride::walking {

/// `gait`: walk | on_demand; true for on_demand (steps on demand).
const std::vector<std::string>& gaitWords();
bool onDemandNamed(std::string_view word);
/// `first_swing`: the words, and the foot of one (std::invalid_argument for another word).
const std::vector<std::string>& footWords();
Foot footNamed(std::string_view word);
/// `sampling_policy`: shrink_first_interval | shift_whole_horizon.
const std::vector<std::string>& samplingPolicyWords();
SamplingPolicy samplingPolicyNamed(std::string_view word);
/// `step_timing`: fixed | adaptive; true for adaptive.
const std::vector<std::string>& stepTimingWords();
bool adaptiveTimingNamed(std::string_view word);
/// `external_force`: off | estimated; true for estimated (external_force.hpp fed to the preview).
const std::vector<std::string>& externalForceWords();
bool externalForceEstimatedNamed(std::string_view word);

}  // namespace stride::walking
