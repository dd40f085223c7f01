// Faults injected at run time into the Controller (docs/reliability.md, "Faults injected at run time"): the
// fault terms of tests/core/plugins/faults.cpp (library stride_faults) from cycle k on, a non-finite state,
// the solver at its cap every cycle. Each fault has its defined outcome: status, message, a finite command
// within the toy robot's limits (the box |q̈| ≤ 1 of the hierarchy), recovery when the fault stops, and a
// logged row for every cycle.
#include <stride/core/controller.hpp>
#include <stride/testing/allocation_counter.hpp>

#include "test_util.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

using namespace stride::core;
using stride::core::test::writeFile;
namespace hqp = stride::hqp;

namespace {

constexpr double kLimit = 1.0;  // the box on q̈ of every hierarchy below: the toy robot's command limit

bool contains(const char* text, const std::string& part) { return std::string(text).find(part) != std::string::npos; }

/// A toy hierarchy with one fault term on the goals level (fault `fault` from cycle `from`, for `cycles`).
std::string faultXml(const std::string& fault, int from, int cycles, const std::string& policy = "last",
                     const std::string& extra = "") {
  return std::string("<stride>\n  <plugins path=\"") + STRIDE_TEST_PLUGIN_DIR +
         "\"><library name=\"stride_toy\"/><library name=\"stride_faults\"/></plugins>\n"
         "  <robot type=\"toy_robot\" damping=\"2\"/>\n" + extra +
         "  <failure policy=\"" + policy + "\"/>\n"
         "  <hierarchy>\n"
         "    <level name=\"limits\"><term type=\"toy_box\" variable=\"qdd\" lower=\"-1\" upper=\"1\"/></level>\n"
         "    <level name=\"goals\">\n"
         "      <term name=\"goal\" type=\"toy_target\" variable=\"qdd\" target=\"0.5 -0.5 0.25\"/>\n"
         "      <term name=\"fault\" type=\"fault_term\" variable=\"qdd\" fault=\"" + fault + "\" from=\"" +
         std::to_string(from) + "\" cycles=\"" + std::to_string(cycles) + "\"/>\n"
         "    </level>\n  </hierarchy>\n</stride>\n";
}

ControllerOptions noOptions() { return {}; }

/// Inserts `attributes` after the first `after` in `xml`.
void addAttributes(std::string& xml, const std::string& after, const std::string& attributes) {
  xml.insert(xml.find(after) + after.size(), attributes);
}

/// Counts the logged cycles.
struct CountingLogger final : Logger {
  long cycles = 0;
  void declare(int, const NamedVector&) override {}
  void beginCycle(double) override { ++cycles; }
  void record(int, const Eigen::Ref<const Eigen::VectorXd>&) override {}
};

/// The command is finite and within the toy robot's limits.
void expectSafeCommand(const Controller& c, long cycle) {
  const auto x = c.command();
  EXPECT_TRUE(x.allFinite()) << "cycle " << cycle << ": " << x.transpose();
  EXPECT_LE(c.value("qdd").cwiseAbs().maxCoeff(), kLimit + 1e-12) << "cycle " << cycle;
}

/// One fault kind and the outcome its faulty cycles must have.
struct FaultCase {
  const char* fault;
  CycleStatus status;    ///< while the fault is on
  const char* message;   ///< part of CycleResult::message while the fault is on ("" with Solved)
};

class ControllerFaultKinds : public ::testing::TestWithParam<std::tuple<FaultCase, const char*>> {};

}  // namespace

// Every fault kind, under both policies: faulty on cycles 3–5 of 10. Before and after, Solved with the goal;
// during, the defined status and message, the failure callback once per faulty cycle; every command finite
// and within the limits; every cycle logged.
TEST_P(ControllerFaultKinds, FaultFromCycleKHasItsOutcomeAndTheNextCyclesRecover) {
  const auto& [fc, policy] = GetParam();
  Controller c(writeFile(std::string("fault_") + fc.fault + "_" + policy + ".xml", faultXml(fc.fault, 3, 3, policy)),
               noOptions());
  CountingLogger log;
  c.setLogger(&log);
  long callbacks = 0;
  c.onFailure([&](const CycleResult&) { ++callbacks; });
  const RobotState s = c.initialState();
  const Eigen::Vector3d goal(0.5, -0.5, 0.25);
  for (long k = 0; k < 10; ++k) {
    const CycleResult& r = c.update(s, 0.005 * static_cast<double>(k));
    const bool on = k >= 3 && k < 6;
    expectSafeCommand(c, k);
    if (!on || fc.status == CycleStatus::Solved) {
      ASSERT_EQ(r.status, CycleStatus::Solved) << "cycle " << k << ": " << r.message;
      EXPECT_LT((c.value("qdd") - goal).norm(), 1e-9) << "cycle " << k;
      continue;
    }
    EXPECT_EQ(r.status, fc.status) << "cycle " << k;
    EXPECT_TRUE(contains(r.message, fc.message)) << "cycle " << k << ": " << r.message;
    if (std::string(policy) == "safe") {
      EXPECT_LT((c.value("qdd") + 2.0 * s.v).norm(), 1e-12) << "cycle " << k;
    } else {
      EXPECT_LT((c.value("qdd") - goal).norm(), 1e-9) << "cycle " << k << ": the last command is kept";
    }
  }
  EXPECT_EQ(callbacks, fc.status == CycleStatus::Solved ? 0 : 3);
  EXPECT_EQ(log.cycles, 10) << "a cycle was not logged";
}

INSTANTIATE_TEST_SUITE_P(
    ControllerFault, ControllerFaultKinds,
    ::testing::Combine(
        ::testing::Values(
            FaultCase{"throw", CycleStatus::Fallback, "threw while filling its rows: injected fault"},
            FaultCase{"nan_coefficient", CycleStatus::Fallback,
                      "term 'fault' (level 'goals') wrote a non-finite coefficient in its row 0, column 0: nan"},
            FaultCase{"inf_coefficient", CycleStatus::Fallback,
                      "term 'fault' (level 'goals') wrote a non-finite coefficient in its row 0, column 0: inf"},
            FaultCase{"nan_bound", CycleStatus::Fallback,
                      "term 'fault' (level 'goals') wrote invalid bounds in its row 0: [nan, "},
            FaultCase{"inf_bound", CycleStatus::Solved, ""},  // −∞ ≤ a x ≤ +∞: a free row, legitimate
            FaultCase{"too_many_rows", CycleStatus::Fallback,
                      "returned 2 rows, outside the [0, 1] it declared with declareRows/declareBounds"},
            FaultCase{"wrong_size_block", CycleStatus::Fallback,
                      "threw while filling its rows: rows.A(...) is 1 x "},
            FaultCase{"wrong_size_bound", CycleStatus::Fallback,
                      "threw while filling its rows: rows.lb()/ub()/weight() is 1 (this cycle's rows), the value "
                      "written is 2 x 1"}),
        ::testing::Values("last", "safe")),
    [](const auto& info) {
      return std::string(std::get<0>(info.param).fault) + "_" + std::get<1>(info.param);
    });

// A block of the wrong size is refused in every build type (Eigen checks sizes only with assertions on), and
// the reason names the term, where it is declared, and both sizes.
TEST(ControllerFault, AWrongSizedBlockNamesTheTermItsLineAndBothSizes) {
  const std::string file = writeFile("fault_wrong_size.xml", faultXml("wrong_size_block", 0, -1));
  Controller c(file, noOptions());
  const RobotState s = c.initialState();
  const CycleResult& r = c.update(s, 0.0);
  ASSERT_EQ(r.status, CycleStatus::Fallback);
  const std::string m = r.message;
  EXPECT_TRUE(contains(m.c_str(), "term 'fault' (" + file + ":")) << m;
  const std::string nv = std::to_string(s.v.size());
  EXPECT_TRUE(contains(m.c_str(), "rows.A(...) is 1 x " + nv + " (this cycle's rows x the block), the value written is 2 x " + nv))
      << m;
}

// A fault on the very first cycle: with no previous command "last" uses the safe value.
TEST(ControllerFault, ThrowsAtCycleZeroUsesTheSafeValue) {
  Controller c(writeFile("fault_throw_first.xml", faultXml("throw", 0, 1)), noOptions());
  const RobotState s = c.initialState();
  const CycleResult& r = c.update(s, 0.0);
  EXPECT_EQ(r.status, CycleStatus::Fallback);
  EXPECT_LT((c.value("qdd") + 2.0 * s.v).norm(), 1e-12);
  EXPECT_EQ(c.update(s, 0.005).status, CycleStatus::Solved);
}

// A term that sleeps past the cycle budget: the cycle is not interrupted, its command (Solved) is kept, and
// it is marked over budget with its measured time; a cycle within the budget is not marked.
TEST(ControllerFault, SlowPluginIsMarkedOverTheCycleBudget) {
  std::string xml = faultXml("sleep", 1, 1);
  addAttributes(xml, "<failure policy=\"last\"", " cycle_budget=\"0.001\"");
  addAttributes(xml, "fault=\"sleep\"", " sleep=\"0.003\"");
  Controller c(writeFile("fault_sleep.xml", xml), noOptions());
  int callbacks = 0;
  c.onFailure([&](const CycleResult&) { ++callbacks; });
  const RobotState s = c.initialState();
  c.update(s, 0.0);  // the first cycle sizes everything; its time is not the point
  const CycleResult& r = c.update(s, 0.005);
  EXPECT_EQ(r.status, CycleStatus::Solved);
  EXPECT_TRUE(r.over_budget);
  EXPECT_GE(r.timing.total, 0.003);
  EXPECT_TRUE(contains(r.message, "over its budget of 1.000 ms")) << r.message;
  expectSafeCommand(c, 1);
  const CycleResult& next = c.update(s, 0.010);
  EXPECT_EQ(next.status, CycleStatus::Solved);
  EXPECT_FALSE(next.over_budget) << next.timing.total;  // ~µs: far below 1 ms
  EXPECT_STREQ(next.message, "");
  EXPECT_EQ(callbacks, 0) << "over budget is a mark, not a failure";
}

TEST(ControllerFault, CycleBudgetMustBeANonNegativeTime) {
  std::string xml = faultXml("none", 0, 0);
  addAttributes(xml, "<failure policy=\"last\"", " cycle_budget=\"-1\"");
  try {
    Controller c(writeFile("fault_budget_bad.xml", xml), noOptions());
    ADD_FAILURE() << "a negative cycle_budget was accepted";
  } catch (const Error& e) {
    EXPECT_TRUE(contains(e.what(), "cycle_budget must be a finite time >= 0")) << e.what();
    EXPECT_TRUE(contains(e.what(), "failure")) << e.what();
  }
}

// NaN or Inf in the state handed to the controller: refused before any plugin sees it (Fallback, the message
// names the element); the safe value is computed from the last accepted state, so the command stays finite;
// the next finite state is Solved again.
TEST(ControllerFault, NonFiniteStateIsRefusedWithAFallback) {
  for (const char* policy : {"last", "safe"}) {
    Controller c(writeFile(std::string("fault_state_") + policy + ".xml", faultXml("none", 0, 0, policy)), noOptions());
    CountingLogger log;
    c.setLogger(&log);
    const RobotState good = c.initialState();
    ASSERT_EQ(c.update(good, 0.0).status, CycleStatus::Solved);
    RobotState bad = good;
    bad.q[1] = std::numeric_limits<double>::quiet_NaN();
    const CycleResult& r = c.update(bad, 0.005);
    EXPECT_EQ(r.status, CycleStatus::Fallback) << policy;
    EXPECT_TRUE(contains(r.message, "the state handed to the controller is not finite (q[1] = nan)")) << r.message;
    expectSafeCommand(c, 1);
    if (std::string(policy) == "safe") {
      EXPECT_LT((c.value("qdd") + 2.0 * good.v).norm(), 1e-12);
    }
    bad = good;
    bad.v[2] = std::numeric_limits<double>::infinity();
    const CycleResult& r2 = c.update(bad, 0.010);
    EXPECT_EQ(r2.status, CycleStatus::Fallback);
    EXPECT_TRUE(contains(r2.message, "(v[2] = inf)")) << r2.message;
    expectSafeCommand(c, 2);
    EXPECT_EQ(c.update(good, 0.015).status, CycleStatus::Solved);
    EXPECT_EQ(log.cycles, 4);
  }
}

// A non-finite state on the very first cycle: the initial state of the robot stands in for it.
TEST(ControllerFault, NonFiniteFirstStateFallsBackOnTheInitialState) {
  Controller c(writeFile("fault_state_first.xml", faultXml("none", 0, 0, "safe")), noOptions());
  RobotState bad = c.initialState();
  const Eigen::VectorXd v0 = bad.v;
  bad.v.setConstant(std::numeric_limits<double>::quiet_NaN());
  const CycleResult& r = c.update(bad, 0.0);
  EXPECT_EQ(r.status, CycleStatus::Fallback);
  expectSafeCommand(c, 0);
  EXPECT_LT((c.value("qdd") + 2.0 * v0).norm(), 1e-12);
  EXPECT_EQ(c.update(c.initialState(), 0.005).status, CycleStatus::Solved);
}

// The solver at its cap every cycle (max_iterations = 1, a goal that swaps every bound each cycle): every
// cycle is Degraded or Fallback with the solver's reason, never an unchecked point; the command stays
// within the box and finite.
TEST(ControllerFault, SolverAtItsCapEveryCycleNeverSendsAnUncheckedPoint) {
  Controller c(writeFile("fault_cap.xml", faultXml("none", 0, 0, "last", "  <solver max_iterations=\"1\"/>\n")),
               noOptions());
  const RobotState s = c.initialState();
  int capped = 0;
  for (long k = 0; k < 20; ++k) {
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    c.setParameter("goal", "target", Eigen::VectorXd(Eigen::Vector3d(3, -3, 3) * sign));
    const CycleResult& r = c.update(s, 0.005 * static_cast<double>(k));
    expectSafeCommand(c, k);
    if (r.solver_status != hqp::SolveStatus::IterationLimit) continue;
    ++capped;
    EXPECT_NE(r.status, CycleStatus::Solved) << "cycle " << k;
    EXPECT_TRUE(contains(r.message, "solver: ")) << r.message;
  }
  EXPECT_GE(capped, 18) << "the cap did not bind in (almost) every cycle";
}

// A refused state and a cycle over budget allocate nothing; an invalid row allocates only the solver's own
// InvalidInput message (hqp::SolveInfo::message, its documented error path), the controller's message does not.
TEST(ControllerFault, RefusedStateAndInvalidRowsDoNotAllocateInTheController) {
  std::string xml = faultXml("nan_coefficient", 2, -1);
  addAttributes(xml, "<failure policy=\"last\"", " cycle_budget=\"1e-9\"");
  Controller c(writeFile("fault_alloc.xml", xml), noOptions());
  const RobotState good = c.initialState();
  RobotState bad = good;
  bad.q[0] = std::numeric_limits<double>::quiet_NaN();
  c.update(good, 0.0);
  c.update(good, 0.005);
  long refused = 0, invalid = 0;
  for (long k = 2; k < 8; ++k) {
    stride::testing::AllocationCounter counter;
    const CycleResult& r = c.update(k % 2 ? bad : good, 0.005 * static_cast<double>(k));
    (k % 2 ? refused : invalid) += counter.count();
    EXPECT_EQ(r.status, CycleStatus::Fallback);
    EXPECT_TRUE(r.over_budget);
  }
  EXPECT_EQ(refused, 0);
  EXPECT_LE(invalid, 3) << "more than the solver's message per invalid cycle";
}
