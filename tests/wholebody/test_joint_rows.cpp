// Joint-space terms: acceleration bounds from position limits (eq. 9) and the joint PD objective (eq. 19).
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

TEST_F(JointRows, BoundsMakeTheTaylorExpansionHitTheLimitsExactly) {
  const JointLimitParameters params{0.05, kInfinity};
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
  const JointLimitParameters params{0.1, 50.0};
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
  jointAccelerationBounds(model, s.q, s.v, JointLimitParameters{0.1, kInfinity}, lb, ub);
  EXPECT_LT(ub[knee], 0.0);
  EXPECT_LE(lb[knee], ub[knee]);
}

TEST_F(JointRows, BadParametersAreRejected) {
  const State s = randomState(model, rng);
  Eigen::VectorXd lb(model.nj), ub(model.nj);
  EXPECT_THROW(jointAccelerationBounds(model, s.q, s.v, JointLimitParameters{0.0, 50.0}, lb, ub),
               std::invalid_argument);
  EXPECT_THROW(jointAccelerationBounds(model, s.q, s.v, JointLimitParameters{0.1, 0.0}, lb, ub),
               std::invalid_argument);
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
