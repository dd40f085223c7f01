#pragma once
// The state the controller reads each cycle: the simulated state itself, or a copy with the run's sensing
// noise and injected faults (docs/sim.md, "Perturbations").
#include "perturbed_sensing.hpp"

#include <stride/core/robot.hpp>

#include <spdlog/spdlog.h>

namespace stride::sim::detail {

/// The state the controller reads: the simulated one, or a copy with the noise and the faults of the run.
class SensedState {
 public:
  SensedState(const Perturbation& p, const std::vector<SensingFault>& faults, const Model& model, const core::RobotState& initial)
      : sensing_(p), faults_(faults, model, p.seed), noisy_(p.q_noise > 0 || p.v_noise > 0),
        floating_(model.nq != model.nv), measured_(initial) {}
  /// The state to hand the controller at t [s] when the robot is in `state`.
  const core::RobotState& read(double t, const core::RobotState& state) {
    if (!noisy_ && !faults_.any()) return state;
    if (noisy_) {
      sensing_.read(state.q, state.v, floating_, measured_.q, measured_.v);
    } else {
      measured_.q = state.q;
      measured_.v = state.v;
    }
    if (faults_.any())
      faults_.apply(t, measured_.q, measured_.v, [t](const SensingFault& f, const std::string& joint, bool starts) {
        spdlog::warn("t = {:.3f} s: injected fault {} on joint {} {}", t, toString(f.kind), joint, starts ? "starts" : "ends");
      });
    return measured_;
  }

 private:
  Sensing sensing_;
  SensingFaults faults_;
  bool noisy_, floating_;
  core::RobotState measured_;
};

}  // namespace stride::sim::detail
