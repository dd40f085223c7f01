#include "stride/walking/parameters.hpp"

#include <stdexcept>

namespace stride::walking {

namespace {
/// Index of `word` in `words`; std::invalid_argument naming the parameter and the words if none.
std::size_t indexOf(const std::vector<std::string>& words, std::string_view word, const char* parameter) {
  for (std::size_t i = 0; i < words.size(); ++i)
    if (words[i] == word) return i;
  std::string list;
  for (const std::string& w : words) list += (list.empty() ? "'" : ", '") + w + "'";
  throw std::invalid_argument(std::string(parameter) + " must be one of " + list + ", got '" + std::string(word) + "'");
}
}  // namespace

const std::vector<std::string>& gaitWords() {
  static const std::vector<std::string> words{"walk", "on_demand"};
  return words;
}
bool onDemandNamed(std::string_view word) { return indexOf(gaitWords(), word, "gait") == 1; }

const std::vector<std::string>& footWords() {
  static const std::vector<std::string> words{"left", "right"};
  return words;
}
Foot footNamed(std::string_view word) { return indexOf(footWords(), word, "first_swing") == 0 ? Foot::Left : Foot::Right; }

const std::vector<std::string>& samplingPolicyWords() {
  static const std::vector<std::string> words{"shrink_first_interval", "shift_whole_horizon"};
  return words;
}
SamplingPolicy samplingPolicyNamed(std::string_view word) {
  return indexOf(samplingPolicyWords(), word, "sampling_policy") == 0 ? SamplingPolicy::ShrinkFirstInterval
                                                                        : SamplingPolicy::ShiftWholeHorizon;
}

const std::vector<std::string>& stepTimingWords() {
  static const std::vector<std::string> words{"fixed", "adaptive"};
  return words;
}
bool adaptiveTimingNamed(std::string_view word) { return indexOf(stepTimingWords(), word, "step_timing") == 1; }

const std::vector<std::string>& externalForceWords() {
  static const std::vector<std::string> words{"off", "estimated"};
  return words;
}
bool externalForceEstimatedNamed(std::string_view word) {
  return indexOf(externalForceWords(), word, "external_force") == 1;
}

}  // namespace stride::walking
