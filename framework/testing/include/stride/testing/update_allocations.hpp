#pragma once
/// \file
/// Heap allocations inside Controller::update over a closed-loop run: the host an author's allocation test
/// needs (link stride::testing, in a test program of its own: it interposes malloc).
///
/// \code
///   stride::core::Controller c("my_hierarchy.xml");
///   stride::core::RobotState s = c.initialState();
///   const auto n = stride::testing::countUpdateAllocations(c, s, 1.0, 0.005);
///   // n.failure empty: every cycle solved; n.later == 0: nothing allocated after the first cycle
/// \endcode

#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/model/configuration.hpp>
#include <stride/testing/allocation_counter.hpp>

#include <string>

namespace stride::testing {

/// Allocations counted in the first cycle (it sizes the workspaces) and in all later ones.
struct UpdateAllocations {
  long first_cycle = 0;
  long later = 0;
  int cycles = 0;       ///< cycles run
  std::string failure;  ///< "" when every cycle was Solved, else the status message and time of the first that was not
};

/// Runs `c` from state `s` for `duration` seconds at period dt on its own command `qdd` (semi-implicit
/// integration between cycles, outside the count) and counts the allocations inside every update. A cycle
/// that is not Solved ends the run and is described in `failure`. On return s is the final state.
inline UpdateAllocations countUpdateAllocations(core::Controller& c, core::RobotState& s, double duration, double dt) {
  const auto& robot = c.component<core::RobotModel>("robot");
  Eigen::VectorXd q_next(s.q.size()), qdd(s.v.size());
  UpdateAllocations n;
  for (int i = 0; i * dt < duration; ++i) {
    long cycle_allocations = 0;
    const core::CycleResult* r = nullptr;
    {
      AllocationCounter counter;
      r = &c.update(s, i * dt);
      cycle_allocations = counter.count();
    }
    if (r->status != core::CycleStatus::Solved) {
      n.failure = std::string(core::toString(r->status)) + " at t = " + std::to_string(i * dt) + ": " + r->message;
      return n;
    }
    (i == 0 ? n.first_cycle : n.later) += cycle_allocations;
    ++n.cycles;
    qdd = c.value("qdd");
    stride::integrate(robot.model(), s.q, s.v + 0.5 * dt * qdd, dt, q_next);
    s.q = q_next;
    s.v += dt * qdd;
  }
  return n;
}

}  // namespace stride::testing
