// Pacing of a live run to the wall clock.
#include "live_pacer.hpp"

#include <thread>

namespace stride::sim::detail {

void Pacer::resume(double t) {
  paused_ = false;
  steps_ = 0;
  started_ = true;
  origin_wall_ = Clock::now();
  origin_t_ = t;
}

bool Pacer::mayRun() {
  if (!paused_) return true;
  if (steps_ == 0) return false;
  --steps_;
  return true;
}

void Pacer::waitFor(double t) {
  if (paused_) return;  // a step runs at once
  const auto now = Clock::now();
  if (!started_) {
    started_ = true;
    origin_wall_ = now;
    origin_t_ = t;
    return;
  }
  const auto due = origin_wall_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>((t - origin_t_) / speed_));
  if (now - due > std::chrono::milliseconds(100)) {
    origin_wall_ = now;
    origin_t_ = t;
    return;
  }
  std::this_thread::sleep_until(due);
}

}  // namespace stride::sim::detail
