// The guard on the joint torques sent: clamped into the URDF's efforts, changes limited to r Δt, counted.
#include <algorithm>
#include <cmath>

#include "support.hpp"

namespace stride::wholebody::test {
namespace {

class TorqueGuard : public ::testing::Test {
 protected:
  const Model& model = hrp2();
  std::mt19937 rng{31};

  double effort(JointIndex j) const { return model.joints[static_cast<std::size_t>(j)].effort_limit; }
  /// τ_j = factor · effort_j, alternating signs.
  Eigen::VectorXd scaledEfforts(double factor) const {
    Eigen::VectorXd tau(model.nj);
    for (JointIndex j = 0; j < model.nj; ++j) tau[j] = (j % 2 ? -factor : factor) * effort(j);
    return tau;
  }
};

TEST_F(TorqueGuard, TorquesAboveTheEffortAreClampedToItAndCounted) {
  Eigen::VectorXd tau = scaledEfforts(0.5);
  const JointIndex knee = model.jointIndex("RLEG_JOINT3"), wrist = model.jointIndex("LARM_JOINT5");
  tau[knee] = 3.0 * effort(knee);    // 750 N·m against 250
  tau[wrist] = -1.5 * effort(wrist);  // −30 N·m against 20
  const Eigen::VectorXd raw = tau;
  const TorqueGuardReport r = guardTorques(model, Eigen::VectorXd::Zero(model.nj), {}, 0.0, tau);
  EXPECT_EQ(r.effort_clamped, 2);
  EXPECT_EQ(r.rate_limited, 0);
  EXPECT_DOUBLE_EQ(r.max_effort_ratio, 3.0);
  EXPECT_EQ(r.worst_joint, knee);
  EXPECT_EQ(tau[knee], effort(knee));
  EXPECT_EQ(tau[wrist], -effort(wrist));
  for (JointIndex j = 0; j < model.nj; ++j) {
    if (j != knee && j != wrist) {
      EXPECT_EQ(tau[j], raw[j]) << model.joints[static_cast<std::size_t>(j)].name;
    }
  }
}

TEST_F(TorqueGuard, WithoutEffortLimitsNothingIsClampedButTheRatioIsReported) {
  Eigen::VectorXd tau = scaledEfforts(2.0);
  const Eigen::VectorXd raw = tau;
  const TorqueGuardReport r =
      guardTorques(model, Eigen::VectorXd::Zero(model.nj), {.effort_limits = false}, 0.0, tau);
  EXPECT_EQ(r.effort_clamped, 0);
  EXPECT_DOUBLE_EQ(r.max_effort_ratio, 2.0);
  EXPECT_EQ(tau, raw);
}

TEST_F(TorqueGuard, ChangesAboveTheRateAreLimitedInClosedForm) {
  const double r = 200.0, dt = 0.005;  // at most 1 N·m per cycle
  const Eigen::VectorXd previous = scaledEfforts(0.2);
  Eigen::VectorXd tau = previous + uniform(rng, model.nj, -3.0, 3.0);
  const Eigen::VectorXd raw = tau;
  const TorqueGuardReport report = guardTorques(model, previous, {.max_rate = r}, dt, tau);
  int expected_limited = 0;
  for (JointIndex j = 0; j < model.nj; ++j) {
    const double change = raw[j] - previous[j];
    const double expected = previous[j] + std::clamp(change, -r * dt, r * dt);
    if (std::abs(change) > r * dt) ++expected_limited;
    EXPECT_DOUBLE_EQ(tau[j], expected) << model.joints[static_cast<std::size_t>(j)].name;
    EXPECT_LE(std::abs(tau[j] - previous[j]), r * dt * (1 + 1e-12));
  }
  EXPECT_GT(expected_limited, 0);
  EXPECT_LT(expected_limited, model.nj);
  EXPECT_EQ(report.rate_limited, expected_limited);
  EXPECT_EQ(report.effort_clamped, 0);
}

TEST_F(TorqueGuard, AStepIsRampedAtTheRateAndThenHeldAtTheEffort) {
  // τ asks for 3 × the knee's effort from 0: the output ramps by r Δt per cycle, then stays at the effort.
  const JointIndex knee = model.jointIndex("RLEG_JOINT3");
  const double r = 10000.0, dt = 0.005, limit = effort(knee);  // 50 N·m per cycle, 250 N·m effort
  Eigen::VectorXd previous = Eigen::VectorXd::Zero(model.nj);
  for (int k = 1; k <= 8; ++k) {
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nj);
    tau[knee] = 3.0 * limit;
    const TorqueGuardReport report = guardTorques(model, previous, {.max_rate = r}, dt, tau);
    EXPECT_DOUBLE_EQ(tau[knee], std::min(k * r * dt, limit)) << "cycle " << k;
    EXPECT_EQ(report.effort_clamped, 1) << "cycle " << k;  // every request is above the effort
    EXPECT_EQ(report.rate_limited, k * r * dt < limit ? 1 : 0) << "cycle " << k;  // until the ramp reaches it
    previous = tau;
  }
}

TEST_F(TorqueGuard, TheFirstCommandHasNoRateLimitAndNonFiniteTorquesPassThrough) {
  Eigen::VectorXd tau = scaledEfforts(0.9);
  const Eigen::VectorXd raw = tau;
  EXPECT_EQ(guardTorques(model, Eigen::VectorXd::Zero(model.nj), {.max_rate = 1.0}, 0.0, tau).rate_limited, 0);
  EXPECT_EQ(tau, raw);
  tau[3] = std::numeric_limits<double>::quiet_NaN();
  tau[4] = std::numeric_limits<double>::infinity();
  const TorqueGuardReport report = guardTorques(model, raw, {.max_rate = 1.0}, 0.005, tau);
  EXPECT_TRUE(std::isnan(tau[3]));  // the host's finiteness check must still see it
  EXPECT_TRUE(std::isinf(tau[4]));
  EXPECT_EQ(report.effort_clamped, 0);
}

TEST_F(TorqueGuard, BadArgumentsAreRejected) {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nj);
  const Eigen::VectorXd previous = tau;
  EXPECT_THROW(guardTorques(model, previous, {.max_rate = 0.0}, 0.005, tau), std::invalid_argument);
  EXPECT_THROW(guardTorques(model, previous, {}, -0.005, tau), std::invalid_argument);
  Eigen::VectorXd short_tau(model.nj - 1);
  EXPECT_THROW(guardTorques(model, previous, {}, 0.005, short_tau), std::invalid_argument);
}

}  // namespace
}  // namespace stride::wholebody::test
