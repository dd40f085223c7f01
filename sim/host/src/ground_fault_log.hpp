#pragma once
// The start and end of each hole in the ground (RunOptions::ground_faults), said once each as a warning.
#include <stride/sim/engine.hpp>

#include <spdlog/spdlog.h>

#include <vector>

namespace stride::sim::detail {

/// Warns when each ground fault starts and ends, at the first cycle on either side.
class GroundFaultLog {
 public:
  explicit GroundFaultLog(const std::vector<GroundFault>& faults) : faults_(faults), on_(faults.size(), 0) {}
  /// The cycle at t [s]: the transitions since the last cycle.
  void cycle(double t) {
    for (std::size_t i = 0; i < faults_.size(); ++i) {
      const bool on = faults_[i].on(t);
      if (on == (on_[i] != 0)) continue;
      on_[i] = on;
      spdlog::warn("t = {:.3f} s: injected fault {} under {} {}", t, kNoGroundFault, faults_[i].frame, on ? "starts" : "ends");
    }
  }

 private:
  const std::vector<GroundFault>& faults_;
  std::vector<char> on_;
};

}  // namespace stride::sim::detail
