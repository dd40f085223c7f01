// Joint-space terms: acceleration bounds from position limits (eq. 9) and velocity limits, and the joint PD
// objective (eq. 19).
#include <algorithm>
#include <cmath>

#include "support.hpp"

namespace stride::wholebody::test {
namespace {

class JointRows : public ::testing::Test {
 protected:
  const Model& model = hrp2();
  std::mt19937 rng{17};
};

double predicted(double q, double v, double a, double T) { return q + T * v + 0.5 * T * T * a; }

/// Eq. 9 alone: the velocity limits off.
JointLimitParameters positionOnly(double horizon, double max_acceleration) {
  return {.horizon = horizon, .max_acceleration = max_acceleration, .velocity_limits = false};
}

TEST_F(JointRows, BoundsMakeTheTaylorExpansionHitTheLimitsExactly) {
  const JointLimitParameters params = positionOnly(0.05, kInfinity);
  for (int trial = 0; trial < 20; ++trial) {
    const State s = randomState(model, rng);
    Eigen::VectorXd lb(model.nj), ub(model.nj);
    jointAccelerationBounds(model, s.q, s.v, params, lb, ub);
    for (JointIndex j = 0; j < model.nj; ++j) {
      const Joint& joint = model.joints[static_cast<std::size_t>(j)];
      const double q = s.q[Model::idxQ(j)], v = s.v[Model::idxV(j)];
      ASSERT_LE(lb[j], ub[j]);
      ASSERT_TRUE(std::isfinite(joint.lower) && std::isfinite(joint.upper)) << joint.name << " has no limits";
      EXPECT_NEAR(predicted(q, v, lb[j], params.horizon), joint.lower, 1e-9) << joint.name;
      EXPECT_NEAR(predicted(q, v, ub[j], params.horizon), joint.upper, 1e-9) << joint.name;
      std::uniform_real_distribution<double> u(lb[j], ub[j]);
      const double p = predicted(q, v, u(rng), params.horizon);
      EXPECT_GE(p, joint.lower - 1e-12);
      EXPECT_LE(p, joint.upper + 1e-12);
    }
  }
}

TEST_F(JointRows, ClippedBoundsStayInsideTheLimitsAndNeverCross) {
  const JointLimitParameters params = positionOnly(0.1, 50.0);
  int clipped = 0, crossing_states = 0;
  for (int trial = 0; trial < 50; ++trial) {
    State s = randomState(model, rng);
    s.v *= 3.0;  // fast enough to make some raw bounds exceed ±a_max
    // Push some joints beyond their limits: the state already violates the bound.
    for (JointIndex j = 0; j < model.nj; j += 5) {
      const Joint& joint = model.joints[static_cast<std::size_t>(j)];
      s.q[Model::idxQ(j)] = (trial % 2 ? joint.upper + 0.05 : joint.lower - 0.05);
    }
    Eigen::VectorXd lb(model.nj), ub(model.nj);
    jointAccelerationBounds(model, s.q, s.v, params, lb, ub);
    for (JointIndex j = 0; j < model.nj; ++j) {
      const Joint& joint = model.joints[static_cast<std::size_t>(j)];
      const double q = s.q[Model::idxQ(j)], v = s.v[Model::idxV(j)];
      ASSERT_LE(lb[j], ub[j]) << joint.name;
      EXPECT_GE(lb[j], -50.0);
      EXPECT_LE(ub[j], 50.0);
      const double raw_lo = 2.0 * (joint.lower - q - params.horizon * v) / (params.horizon * params.horizon);
      const double raw_hi = 2.0 * (joint.upper - q - params.horizon * v) / (params.horizon * params.horizon);
      if (raw_lo > 50.0 || raw_hi < -50.0) {
        // No admissible acceleration keeps the expansion inside: the box collapses onto the strongest return.
        ++crossing_states;
        EXPECT_EQ(lb[j], ub[j]);
        EXPECT_EQ(ub[j], raw_hi < -50.0 ? -50.0 : 50.0);
        continue;
      }
      if (raw_lo < -50.0 || raw_hi > 50.0) ++clipped;
      // Otherwise every admissible acceleration keeps the expansion inside the limits.
      for (const double a : {lb[j], ub[j], 0.5 * (lb[j] + ub[j])}) {
        const double p = predicted(q, v, a, params.horizon);
        EXPECT_GE(p, joint.lower - 1e-9) << joint.name;
        EXPECT_LE(p, joint.upper + 1e-9) << joint.name;
      }
    }
  }
  EXPECT_GT(clipped, 0);
  EXPECT_GT(crossing_states, 0);
}

TEST_F(JointRows, ViolatedLimitDrivesTheJointBack) {
  const JointIndex knee = model.jointIndex("RLEG_JOINT3");
  const Joint& joint = model.joints[static_cast<std::size_t>(knee)];
  State s = randomState(model, rng);
  s.q[Model::idxQ(knee)] = joint.upper + 0.01;
  s.v[Model::idxV(knee)] = 0.0;
  Eigen::VectorXd lb(model.nj), ub(model.nj);
  jointAccelerationBounds(model, s.q, s.v, positionOnly(0.1, kInfinity), lb, ub);
  EXPECT_LT(ub[knee], 0.0);
  EXPECT_LE(lb[knee], ub[knee]);
}

// ---- velocity limits: |q̇ + h q̈| ≤ v_max, intersected with eq. 9 ---------------------------------------------

/// The closed form of the header: eq. 9 clamped into the velocity interval, then into ±a_max.
struct ExpectedBounds {
  double lb, ub;
};
ExpectedBounds expectedBounds(const Joint& joint, double q, double v, const JointLimitParameters& p) {
  const double T = p.horizon, h = p.velocity_horizon, a = p.max_acceleration;
  const double p_lo = 2.0 * (joint.lower - q - T * v) / (T * T), p_hi = 2.0 * (joint.upper - q - T * v) / (T * T);
  const double v_lo = std::isfinite(joint.velocity_limit) ? (-joint.velocity_limit - v) / h : -kInfinity;
  const double v_hi = std::isfinite(joint.velocity_limit) ? (joint.velocity_limit - v) / h : kInfinity;
  if (v_hi < p_lo) return {std::clamp(v_hi, -a, a), std::clamp(v_hi, -a, a)};  // the velocity limit wins
  if (v_lo > p_hi) return {std::clamp(v_lo, -a, a), std::clamp(v_lo, -a, a)};
  return {std::clamp(std::max(p_lo, v_lo), -a, a), std::clamp(std::min(p_hi, v_hi), -a, a)};
}

TEST_F(JointRows, VelocityLimitsIntersectThePositionBoundsInClosedForm) {
  const JointLimitParameters params{.horizon = 0.1, .max_acceleration = kInfinity, .velocity_horizon = 0.005};
  int velocity_binds = 0, position_binds = 0;
  for (int trial = 0; trial < 50; ++trial) {
    State s = randomState(model, rng);
    s.v *= 4.0;  // up to 4 rad/s: beyond some joints' limits (2.2 rad/s and up)
    Eigen::VectorXd lb(model.nj), ub(model.nj);
    jointAccelerationBounds(model, s.q, s.v, params, lb, ub);
    for (JointIndex j = 0; j < model.nj; ++j) {
      const Joint& joint = model.joints[static_cast<std::size_t>(j)];
      const double q = s.q[Model::idxQ(j)], v = s.v[Model::idxV(j)];
      const ExpectedBounds e = expectedBounds(joint, q, v, params);
      ASSERT_LE(lb[j], ub[j]) << joint.name;
      EXPECT_NEAR(lb[j], e.lb, 1e-9 * std::max(1.0, std::abs(e.lb))) << joint.name;
      EXPECT_NEAR(ub[j], e.ub, 1e-9 * std::max(1.0, std::abs(e.ub))) << joint.name;
      // Within the velocity limit: every admissible acceleration keeps the next velocity within it too.
      if (std::abs(v) <= joint.velocity_limit) {
        for (const double a : {lb[j], ub[j]})
          EXPECT_LE(std::abs(v + params.velocity_horizon * a), joint.velocity_limit * (1 + 1e-12)) << joint.name;
        const double p_hi = 2.0 * (joint.upper - q - 0.1 * v) / 0.01;
        if (ub[j] < p_hi) ++velocity_binds;
        else ++position_binds;
      }
    }
  }
  EXPECT_GT(velocity_binds, 0);
  EXPECT_GT(position_binds, 0);
}

TEST_F(JointRows, ViolatedVelocityLimitDrivesTheJointBackAtTheStrongestAdmissibleRate) {
  const JointIndex knee = model.jointIndex("RLEG_JOINT3");
  const Joint& joint = model.joints[static_cast<std::size_t>(knee)];
  const double v_max = joint.velocity_limit;  // 4.2 rad/s
  ASSERT_TRUE(std::isfinite(v_max));
  State s = randomState(model, rng);
  s.q[Model::idxQ(knee)] = 0.5 * (joint.lower + joint.upper);
  s.v[Model::idxV(knee)] = v_max + 1.0;  // 1 rad/s too fast, well inside the position range
  Eigen::VectorXd lb(model.nj), ub(model.nj);
  const double h = 0.005;
  // Without a_max: the upper bound brings the velocity back to v_max in one held interval h.
  jointAccelerationBounds(model, s.q, s.v, {.horizon = 0.1, .velocity_horizon = h}, lb, ub);
  EXPECT_NEAR(ub[knee], -1.0 / h, 1e-9);
  EXPECT_NEAR(s.v[Model::idxV(knee)] + h * ub[knee], v_max, 1e-12);
  // The lower bound is eq. 9's (the velocity limit's, (−v_max − q̇) / h = −1880 rad/s², is weaker).
  const double q = s.q[Model::idxQ(knee)], v = s.v[Model::idxV(knee)];
  EXPECT_NEAR(lb[knee], 2.0 * (joint.lower - q - 0.1 * v) / 0.01, 1e-9);
  EXPECT_GT(lb[knee], (-v_max - v) / h);
  // With a_max = 50 rad/s² < 200: no admissible acceleration reaches v_max in h, the box collapses onto the
  // strongest admissible return.
  jointAccelerationBounds(model, s.q, s.v, {.horizon = 0.1, .max_acceleration = 50.0, .velocity_horizon = h}, lb, ub);
  EXPECT_EQ(lb[knee], -50.0);
  EXPECT_EQ(ub[knee], -50.0);
}

TEST_F(JointRows, WherePositionAndVelocityDisagreeTheVelocityLimitWins) {
  const JointIndex knee = model.jointIndex("RLEG_JOINT3");
  const Joint& joint = model.joints[static_cast<std::size_t>(knee)];
  const double v_max = joint.velocity_limit, T = 0.1, h = 0.005;
  const JointLimitParameters params{.horizon = T, .velocity_horizon = h};
  Eigen::VectorXd lb(model.nj), ub(model.nj);
  State s = randomState(model, rng);
  // At the upper stop, leaving it at 2 v_max: eq. 9 forbids braking harder than 4 v_max / T (the joint would
  // come back over the stop within T); the velocity limit needs v_max / h = 20× that. Velocity wins: brake to
  // exactly −v_max.
  s.q[Model::idxQ(knee)] = joint.upper;
  s.v[Model::idxV(knee)] = -2.0 * v_max;
  ASSERT_GT(v_max / h, 4.0 * v_max / T);
  jointAccelerationBounds(model, s.q, s.v, params, lb, ub);
  EXPECT_NEAR(lb[knee], v_max / h, 1e-9);
  EXPECT_EQ(lb[knee], ub[knee]);
  EXPECT_NEAR(s.v[Model::idxV(knee)] + h * ub[knee], -v_max, 1e-12);
  // 1 rad below the lower stop, returning at v_max: eq. 9 asks for more speed, the velocity limit allows none.
  s.q[Model::idxQ(knee)] = joint.lower - 1.0;
  s.v[Model::idxV(knee)] = v_max;
  ASSERT_GT(2.0 * (1.0 - T * v_max) / (T * T), 0.0);
  jointAccelerationBounds(model, s.q, s.v, params, lb, ub);
  EXPECT_NEAR(lb[knee], 0.0, 1e-12);
  EXPECT_NEAR(ub[knee], 0.0, 1e-12);
}

TEST_F(JointRows, JointsWithoutLimitsAreBoundedByTheLimitsTheyHave) {
  Model unlimited = model;
  const JointIndex no_position = 0, no_velocity = 1, neither = 2;
  auto& jp = unlimited.joints[static_cast<std::size_t>(no_position)];
  jp.lower = -kInfinity;
  jp.upper = kInfinity;
  unlimited.joints[static_cast<std::size_t>(no_velocity)].velocity_limit = kInfinity;
  auto& jn = unlimited.joints[static_cast<std::size_t>(neither)];
  jn.lower = -kInfinity;
  jn.upper = kInfinity;
  jn.velocity_limit = kInfinity;
  const State s = randomState(model, rng);  // within the original limits
  const double T = 0.1, h = 0.005, a = 50.0;
  Eigen::VectorXd lb(model.nj), ub(model.nj);
  jointAccelerationBounds(unlimited, s.q, s.v, {.horizon = T, .max_acceleration = kInfinity, .velocity_horizon = h},
                          lb, ub);
  const double v0 = s.v[Model::idxV(no_position)], v_max0 = jp.velocity_limit;
  EXPECT_NEAR(lb[no_position], (-v_max0 - v0) / h, 1e-9);  // the velocity limit alone
  EXPECT_NEAR(ub[no_position], (v_max0 - v0) / h, 1e-9);
  const Joint& j1 = unlimited.joints[static_cast<std::size_t>(no_velocity)];
  const double q1 = s.q[Model::idxQ(no_velocity)], v1 = s.v[Model::idxV(no_velocity)];
  EXPECT_NEAR(lb[no_velocity], 2.0 * (j1.lower - q1 - T * v1) / (T * T), 1e-9);  // eq. 9 alone
  EXPECT_NEAR(ub[no_velocity], 2.0 * (j1.upper - q1 - T * v1) / (T * T), 1e-9);
  EXPECT_EQ(lb[neither], -kInfinity);  // nothing but a_max, here none
  EXPECT_EQ(ub[neither], kInfinity);
  jointAccelerationBounds(unlimited, s.q, s.v, {.horizon = T, .max_acceleration = a, .velocity_horizon = h}, lb, ub);
  EXPECT_EQ(lb[neither], -a);
  EXPECT_EQ(ub[neither], a);
}

TEST_F(JointRows, VelocityLimitsOffGiveEquationNineAlone) {
  State s = randomState(model, rng);
  s.v *= 4.0;
  Eigen::VectorXd lb(model.nj), ub(model.nj);
  jointAccelerationBounds(model, s.q, s.v, positionOnly(0.1, kInfinity), lb, ub);
  for (JointIndex j = 0; j < model.nj; ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    const double q = s.q[Model::idxQ(j)], v = s.v[Model::idxV(j)];
    EXPECT_NEAR(lb[j], 2.0 * (joint.lower - q - 0.1 * v) / 0.01, 1e-9) << joint.name;
    EXPECT_NEAR(ub[j], 2.0 * (joint.upper - q - 0.1 * v) / 0.01, 1e-9) << joint.name;
  }
}

TEST_F(JointRows, BadParametersAreRejected) {
  const State s = randomState(model, rng);
  Eigen::VectorXd lb(model.nj), ub(model.nj);
  EXPECT_THROW(jointAccelerationBounds(model, s.q, s.v, JointLimitParameters{0.0, 50.0}, lb, ub),
               std::invalid_argument);
  EXPECT_THROW(jointAccelerationBounds(model, s.q, s.v, JointLimitParameters{0.1, 0.0}, lb, ub),
               std::invalid_argument);
  JointLimitParameters no_velocity_horizon;
  no_velocity_horizon.velocity_horizon = 0.0;
  EXPECT_THROW(jointAccelerationBounds(model, s.q, s.v, no_velocity_horizon, lb, ub), std::invalid_argument);
  no_velocity_horizon.velocity_horizon = kInfinity;
  EXPECT_THROW(jointAccelerationBounds(model, s.q, s.v, no_velocity_horizon, lb, ub), std::invalid_argument);
  Eigen::VectorXd short_lb(model.nj - 1);
  EXPECT_THROW(jointAccelerationBounds(model, s.q, s.v, JointLimitParameters{}, short_lb, ub), std::invalid_argument);
}

TEST_F(JointRows, JointPDRowsInClosedForm) {
  const State s = randomState(model, rng);
  const Eigen::VectorXd q_ref = uniform(rng, model.nj, -0.5, 0.5);
  Eigen::VectorXd kp = uniform(rng, model.nj, 0.0, 100.0);
  kp.head(12).setZero();  // damping only on the legs
  const Eigen::VectorXd kd = 2.0 * kp.cwiseSqrt() + Eigen::VectorXd::Constant(model.nj, 1.0);
  Eigen::MatrixXd A(model.nj, model.nv);
  Eigen::VectorXd b(model.nj);
  jointPDRows(model, s.q, s.v, q_ref, kp, kd, A, b);
  // The row residual A q̈ − b equals q̈' + K_d q̇' − K_p (q_ref − q') for any q̈.
  const Eigen::VectorXd residual = A * s.a - b;
  for (JointIndex j = 0; j < model.nj; ++j) {
    const double expected = s.a[Model::idxV(j)] + kd[j] * s.v[Model::idxV(j)] - kp[j] * (q_ref[j] - s.q[Model::idxQ(j)]);
    EXPECT_NEAR(residual[j], expected, 1e-12);
  }
  EXPECT_TRUE(A.leftCols(6).isZero());
}

TEST_F(JointRows, JointPDRowsOnASubset) {
  const State s = randomState(model, rng);
  const std::vector<JointIndex> joints{model.jointIndex("RARM_JOINT3"), model.jointIndex("HEAD_JOINT1")};
  const Eigen::Vector2d q_ref(-0.5, 0.1), kp(9.0, 0.0), kd(6.0, 2.0);
  Eigen::MatrixXd A(2, model.nv);
  Eigen::VectorXd b(2);
  jointPDRows(model, joints, s.q, s.v, q_ref, kp, kd, A, b);
  for (int r = 0; r < 2; ++r) {
    const JointIndex j = joints[static_cast<std::size_t>(r)];
    EXPECT_EQ(A.row(r).sum(), 1.0);
    EXPECT_EQ(A(r, Model::idxV(j)), 1.0);
    EXPECT_NEAR(b[r], kp[r] * (q_ref[r] - s.q[Model::idxQ(j)]) - kd[r] * s.v[Model::idxV(j)], 1e-14);
  }
  const std::vector<JointIndex> bad{model.nj};
  Eigen::MatrixXd A1(1, model.nv);
  Eigen::VectorXd b1(1), one = Eigen::VectorXd::Ones(1);
  EXPECT_THROW(jointPDRows(model, bad, s.q, s.v, one, one, one, A1, b1), std::invalid_argument);
}

}  // namespace
}  // namespace stride::wholebody::test
