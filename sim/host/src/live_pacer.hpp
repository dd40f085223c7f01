#pragma once
// The wall clock of a live run: a cycle runs no earlier than its simulated time over the speed (counted from
// the last resume), and not at all while paused unless stepped.
#include <chrono>

namespace stride::sim::detail {

class Pacer {
 public:
  /// `speed`: simulated seconds per wall-clock second (> 0).
  explicit Pacer(double speed, bool paused) : speed_(speed), paused_(paused) {}
  void pause() { paused_ = true; }
  /// Runs paced again from simulated time `t`.
  void resume(double t);
  /// While paused: let `cycles` more cycles run (added to those still due).
  void step(int cycles) { steps_ += cycles; }
  bool paused() const { return paused_; }
  /// May the cycle at `t` run now? Paused: only when a step is due (and it is used up).
  bool mayRun();
  /// Sleeps until the wall-clock time of simulated time `t` (a run more than 0.1 s behind the clock starts
  /// counting again from now: a slow cycle is not made up for by a burst).
  void waitFor(double t);

 private:
  using Clock = std::chrono::steady_clock;
  double speed_;
  bool paused_;
  long steps_ = 0;
  bool started_ = false;
  Clock::time_point origin_wall_;
  double origin_t_ = 0;
};

}  // namespace stride::sim::detail
