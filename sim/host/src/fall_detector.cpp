#include "fall_detector.hpp"

#include <spdlog/spdlog.h>

namespace stride::sim::detail {

const char* fallReason(const FallInputs& in) {
  if (in.diverged) return "diverged";
  if (in.com_height < FallDetector::kComHeight) return "com_low";
  if (in.torso_tilt > FallDetector::kTilt) return "torso_tilt";
  if (in.non_foot_contact) return "non_foot_contact";
  return nullptr;
}

void FallDetector::record(double t, const char* reason, std::string link) {
  fell_ = true;
  reason_ = reason;
  link_ = std::move(link);
  time_ = t;
  spdlog::warn("t = {:.3f} s: the robot fell ({}{}); stopping", t, reason, link_.empty() ? "" : ": " + link_);
}

}  // namespace stride::sim::detail
