// Safety limits of the whole-body family through the Controller: the joint velocity limits of
// joint_acceleration_limits, and the guard on contact_wrenches' torque output `tau` (the URDF's efforts, a
// largest change per second) and its signals.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "plugin_support.hpp"

namespace stride::wholebody::plugin_test {
namespace {

using core::Controller;
using core::CycleStatus;
using core::RobotState;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Replaces every `from` of `text` by `to` (at least one).
std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  std::size_t at = text.find(from), count = 0;
  for (; at != std::string::npos; at = text.find(from, at + to.size()), ++count) text.replace(at, from.size(), to);
  EXPECT_GT(count, 0u) << "'" << from << "' not found";
  return text;
}

/// A copy of the HRP-2 robot whose knees (URDF effort 250 N·m) are rated `knee_effort` N·m, as a robot
/// description path.
std::string weakKneesRobot(double knee_effort) {
  const std::string urdf = writeFile(
      "weak_knees.urdf", replaceAll(readFile(STRIDE_ROBOTS_DIR "/hrp2/hrp2.urdf"), "effort=\"250\"",
                                    "effort=\"" + std::to_string(knee_effort) + "\""));
  return writeFile("weak_knees.robot.xml", replaceAll(readFile(STRIDE_ROBOTS_DIR "/hrp2/hrp2.robot.xml"),
                                                      "<urdf file=\"hrp2.urdf\"/>", "<urdf file=\"" + urdf + "\"/>"));
}


TEST(WholebodySafety, TorqueAboveTheEffortIsClampedAndReported) {
  // Standing in half-sitting needs ≈ 32 N·m per knee; these knees are rated 5 N·m (the fault: a URDF whose
  // efforts the solver is not told about, no joint_torque_limits rows).
  const double knee_effort = 5.0;
  const std::string robot = weakKneesRobot(knee_effort);
  Controller guarded(writeFile("guarded.xml", standingOnBothSoles(robot, "")));
  Controller unguarded(writeFile("unguarded.xml", standingOnBothSoles(robot, "effort_guard=\"false\"")));
  const Model& model = hrp2();
  const JointIndex right_knee = model.jointIndex("RLEG_JOINT3"), left_knee = model.jointIndex("LLEG_JOINT3");
  const RobotState s = guarded.initialState();
  const double period = 0.005;
  const int cycles = 20;
  for (int k = 0; k < cycles; ++k) {
    const double t = period * k;
    ASSERT_EQ(guarded.update(s, t).status, CycleStatus::Solved) << guarded.lastResult().message;
    ASSERT_EQ(unguarded.update(s, t).status, CycleStatus::Solved) << unguarded.lastResult().message;
    const Eigen::VectorXd tau = guarded.output("contacts.tau"), raw = unguarded.output("contacts.tau");
    for (const JointIndex knee : {right_knee, left_knee}) {
      ASSERT_GT(std::abs(raw[knee]), 4 * knee_effort) << "the fault did not happen";
      EXPECT_EQ(tau[knee], std::copysign(knee_effort, raw[knee]));  // clamped onto the effort, same sign
    }
    for (JointIndex j = 0; j < model.nj; ++j) {
      if (j != right_knee && j != left_knee) {
        EXPECT_NEAR(tau[j], raw[j], 1e-9 * std::max(1.0, std::abs(raw[j])));
      }
    }
    EXPECT_EQ(guarded.signal("contacts.tau_effort_clamped")[0], 2.0);
    EXPECT_EQ(guarded.signal("contacts.tau_rate_limited")[0], 0.0);
    EXPECT_EQ(unguarded.signal("contacts.tau_effort_clamped")[0], 0.0);
  }
}

TEST(WholebodySafety, TorqueChangesAreLimitedToTheRateInClosedForm) {
  // The same cycles on two controllers, one with the rate limit: the solutions are the same (the guard acts
  // after the solve), so the guarded τ follows g_k = clamp(τ_k, g_{k−1} − r Δt, g_{k−1} + r Δt), g_0 = τ_0.
  const double rate = 2000.0, period = 0.005;  // 10 N·m per cycle
  Controller guarded(writeFile("rate.xml", standingOnBothSoles(kHrp2, "max_torque_rate=\"2000\"")));
  Controller unguarded(writeFile("no_rate.xml", standingOnBothSoles(kHrp2, "")));
  const Model& model = hrp2();
  RobotState s = guarded.initialState();
  Eigen::VectorXd expected;
  int limited = 0;
  for (int k = 0; k < 12; ++k) {
    if (k == 3) {  // a step: the left foot lifts, its leg's torques drop and the right leg takes the weight
      for (Controller* c : {&guarded, &unguarded}) c->setParameterText("contacts", "surfaces", "right_sole");
    }
    const double t = period * k;
    ASSERT_NE(guarded.update(s, t).status, CycleStatus::Fallback) << guarded.lastResult().message;
    ASSERT_NE(unguarded.update(s, t).status, CycleStatus::Fallback) << unguarded.lastResult().message;
    const Eigen::VectorXd raw = unguarded.output("contacts.tau"), tau = guarded.output("contacts.tau");
    int limited_now = 0;
    if (k == 0) {
      expected = raw;
    } else {
      for (JointIndex j = 0; j < model.nj; ++j) {
        const double g = std::clamp(raw[j], expected[j] - rate * period, expected[j] + rate * period);
        limited_now += g != raw[j];
        expected[j] = g;
      }
    }
    for (JointIndex j = 0; j < model.nj; ++j)
      EXPECT_NEAR(tau[j], expected[j], 1e-9 * std::max(1.0, std::abs(expected[j])))
          << "cycle " << k << " " << model.joints[static_cast<std::size_t>(j)].name;
    EXPECT_EQ(guarded.signal("contacts.tau_rate_limited")[0], limited_now) << "cycle " << k;
    EXPECT_EQ(guarded.signal("contacts.tau_effort_clamped")[0], 0.0);
    limited += limited_now;
  }
  EXPECT_GT(limited, 0) << "the support change made no jump above the rate";
}

TEST(WholebodySafety, VelocityLimitsBindOnAJointMovingTooFast) {
  // The right shoulder pitch (URDF velocity 3.8 rad/s) at 4.8 rad/s: with the limits its acceleration is
  // the strongest admissible return, −a_max (1 rad/s over needs 200 rad/s² in h = 5 ms); without, eq. 9's.
  Controller limited(writeFile("velocity_on.xml", standingOnBothSoles(kHrp2, "")));
  Controller unlimited(writeFile("velocity_off.xml", standingOnBothSoles(kHrp2, "", "velocity_limits=\"false\"")));
  const Model& model = hrp2();
  const JointIndex shoulder = model.jointIndex("RARM_JOINT0");
  const double v_max = model.joints[static_cast<std::size_t>(shoulder)].velocity_limit;
  RobotState s = limited.initialState();
  s.v[Model::idxV(shoulder)] = v_max + 1.0;
  ASSERT_EQ(limited.update(s, 0.0).status, CycleStatus::Solved) << limited.lastResult().message;
  ASSERT_EQ(unlimited.update(s, 0.0).status, CycleStatus::Solved) << unlimited.lastResult().message;
  EXPECT_EQ(limited.value("qdd")[Model::idxV(shoulder)], -50.0);
  EXPECT_GT(unlimited.value("qdd")[Model::idxV(shoulder)], -50.0);
  // The same limit at run time: switched off between cycles.
  limited.setParameterText("joint_limits", "velocity_limits", "false");
  ASSERT_EQ(limited.update(s, 0.005).status, CycleStatus::Solved) << limited.lastResult().message;
  EXPECT_GT(limited.value("qdd")[Model::idxV(shoulder)], -50.0);
}

TEST(WholebodySafety, BadSafetyParametersAreLocated) {
  for (const auto& [name, contacts, limits, parameter] :
       std::vector<std::array<std::string, 4>>{{"bad_rate.xml", "max_torque_rate=\"0\"", "", "max_torque_rate"},
                                               {"bad_guard.xml", "effort_guard=\"maybe\"", "", "effort_guard"},
                                               {"bad_h.xml", "", "velocity_horizon=\"-0.005\"", "velocity_horizon"},
                                               {"bad_switch.xml", "", "velocity_limits=\"on\"", "velocity_limits"}}) {
    expectLocatedLoadError(name, standingOnBothSoles(kHrp2, contacts, limits), parameter);
  }
}

}  // namespace
}  // namespace stride::wholebody::plugin_test
