#pragma once
/// \file
/// Heap allocations inside Controller::update over a closed-loop run (header only; link
/// stride_test_allocation_counter and stride_core).

#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/model/configuration.hpp>
#include <stride/testing/allocation_counter.hpp>

#include <gtest/gtest.h>

namespace stride::testing {

/// Allocations counted in the first cycle (it sizes the workspaces) and in all later ones.
struct UpdateAllocations {
  long first_cycle = 0;
  long later = 0;
};

/// Runs `c` from state `s` for `duration` seconds at period dt on its own command `qdd` (semi-implicit
/// integration between cycles, outside the count) and counts the allocations inside every update. A cycle
/// that is not Solved is a test failure and ends the run. On return s is the final state.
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
      ADD_FAILURE() << r->message << " at t = " << i * dt;
      return n;
    }
    (i == 0 ? n.first_cycle : n.later) += cycle_allocations;
    qdd = c.value("qdd");
    stride::integrate(robot.model(), s.q, s.v + 0.5 * dt * qdd, dt, q_next);
    s.q = q_next;
    s.v += dt * qdd;
  }
  return n;
}

}  // namespace stride::testing
