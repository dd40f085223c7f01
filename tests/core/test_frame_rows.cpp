// The row helpers of stride/core/frame_rows.hpp on HRP-2 against central finite differences along
// q(t) = integrate(q, v, t) (v constant, so the derivative of a velocity J(q(t)) v is the bias J̇ q̇), and the
// band bounds against the closed loop of the PD they encode.
#include <stride/core/frame_rows.hpp>

#include <stride/model/configuration.hpp>
#include <stride/model/cycle_terms.hpp>
#include <stride/model/urdf.hpp>
#include <stride/testing/allocation_counter.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace {

using namespace stride::core;

constexpr double kEps = 1e-6;

/// HRP-2 with the two hand frames computed each cycle, at a state set by `at`.
class HandPair : public ::testing::Test {
 protected:
  HandPair()
      : model_(stride::loadUrdf(STRIDE_TEST_ROBOTS_DIR "/hrp2/hrp2.urdf")),
        data_(model_),
        frames_{model_.frameId("l_hand"), model_.frameId("r_hand")} {}

  void at(const Eigen::VectorXd& q, const Eigen::VectorXd& v) { stride::computeCycleTerms(model_, data_, q, v, frames_); }

  FrameKinematics frame(int k) const {
    const auto i = static_cast<std::size_t>(frames_[static_cast<std::size_t>(k)]);
    return {data_.frame_translation[i], data_.frame_rotation[i], data_.frame_jacobian[i], data_.frame_bias[i]};
  }
  FramePair pair() const { return {frame(0), frame(1)}; }

  /// A random state and the configurations ±kEps along v from it.
  struct Probe {
    Eigen::VectorXd q, v, plus, minus;
  };
  Probe randomProbe(std::mt19937& rng) const {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Probe p{stride::randomConfiguration(model_, rng), Eigen::VectorXd::NullaryExpr(model_.nv, [&] { return u(rng); }), {}, {}};
    p.plus = stride::integrate(model_, p.q, p.v, kEps);
    p.minus = stride::integrate(model_, p.q, p.v, -kEps);
    return p;
  }

  stride::Model model_;
  stride::Data data_;
  std::vector<stride::FrameIndex> frames_;
};

TEST_F(HandPair, RelativePositionVelocityAndBiasMatchFiniteDifferences) {
  std::mt19937 rng(5);
  for (int k = 0; k < 10; ++k) {
    const auto [q, v, qp, qm] = randomProbe(rng);
    at(qp, v);
    const Eigen::Vector3d dp = pair().position(), vp = pair().velocity(v);
    at(qm, v);
    const Eigen::Vector3d dm = pair().position(), vm = pair().velocity(v);
    at(q, v);
    const FramePair p = pair();
    EXPECT_LT((p.position() - (data_.frame_translation[frames_[0]] - data_.frame_translation[frames_[1]])).norm(), 1e-15);
    EXPECT_LT((p.velocity(v) - (dp - dm) / (2 * kEps)).norm(), 1e-7 * (1 + p.velocity(v).norm()));
    const Eigen::Matrix<double, 3, Eigen::Dynamic> J = p.jacobian();
    EXPECT_LT((J * v - p.velocity(v)).norm(), 1e-12);
    EXPECT_LT((p.bias() - (vp - vm) / (2 * kEps)).norm(), 1e-6 * (1 + p.bias().norm()));
  }
}

TEST_F(HandPair, DistanceRateAndBiasMatchFiniteDifferences) {
  std::mt19937 rng(6);
  for (int k = 0; k < 10; ++k) {
    const auto [q, v, qp, qm] = randomProbe(rng);
    at(qp, v);
    const PointDistance plus = pointDistance(pair(), v);
    at(qm, v);
    const PointDistance minus = pointDistance(pair(), v);
    at(q, v);
    const FramePair p = pair();
    const PointDistance d = pointDistance(p, v);
    EXPECT_NEAR(d.distance, p.position().norm(), 1e-15);
    EXPECT_NEAR(d.rate, (plus.distance - minus.distance) / (2 * kEps), 1e-7);
    // The centripetal part (|ḋ|² − δ̇²)/δ is what a frame-pair bias alone misses.
    EXPECT_NEAR(d.bias, (plus.rate - minus.rate) / (2 * kEps), 1e-6 * (1 + std::abs(d.bias)));
    const Eigen::Matrix<double, 1, Eigen::Dynamic> row = d.jacobian(p);
    EXPECT_NEAR(row.dot(v), d.rate, 1e-12);
  }
}

// What a term's fillRows does with the helpers, counted: no heap allocation (the rows are preallocated, as
// the core's are).
TEST_F(HandPair, WritingRowsWithTheHelpersAllocatesNothing) {
  std::mt19937 rng(7);
  const Eigen::VectorXd q = stride::randomConfiguration(model_, rng);
  const Eigen::VectorXd v = Eigen::VectorXd::Constant(model_.nv, 0.3);
  at(q, v);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(4, model_.nv);
  Eigen::VectorXd lb = Eigen::VectorXd::Zero(4), ub = Eigen::VectorXd::Zero(4);
  long allocations = 0;
  {
    stride::testing::AllocationCounter counter;
    const FramePair p = pair();
    A.topRows<3>() = p.jacobian();
    lb.head<3>() = -p.bias();
    const PointDistance d = pointDistance(p, v);
    A.row(3) = d.jacobian(p);
    const BandBounds band = bandBounds(d.distance, d.rate, d.bias, 0.2, 0.6, 100.0, 20.0);
    lb(3) = band.lower;
    ub(3) = band.upper;
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_LT((A.topRows<3>() - (data_.frame_jacobian[frames_[0]].topRows<3>() - data_.frame_jacobian[frames_[1]].topRows<3>()))
                .norm(), 1e-15);
  EXPECT_GT(ub(3), lb(3));
}

TEST(BandBounds, AreThePdAccelerationsTowardTheEdges) {
  const BandBounds below = bandBounds(0.1, 0.0, 0.0, 0.2, 0.6, 100.0, 20.0);
  EXPECT_DOUBLE_EQ(below.lower, 10.0);  // kp (0.2 − 0.1): must accelerate into the band
  EXPECT_DOUBLE_EQ(below.upper, 50.0);
  const BandBounds inside = bandBounds(0.4, 0.0, 0.0, 0.2, 0.6, 100.0, 20.0);
  EXPECT_LT(inside.lower, 0.0);
  EXPECT_GT(inside.upper, 0.0);
  const BandBounds moving = bandBounds(0.4, 1.0, 3.0, 0.2, 0.6, 100.0, 20.0);
  EXPECT_DOUBLE_EQ(moving.lower, 100.0 * (0.2 - 0.4) - 20.0 - 3.0);
  EXPECT_DOUBLE_EQ(moving.upper, 100.0 * (0.6 - 0.4) - 20.0 - 3.0);
  const double inf = std::numeric_limits<double>::infinity();
  const BandBounds one_sided = bandBounds(0.1, 0.0, 0.0, -inf, 0.6, 100.0, 20.0);
  EXPECT_EQ(one_sided.lower, -inf);
  EXPECT_DOUBLE_EQ(one_sided.upper, 50.0);
  EXPECT_EQ(bandBounds(0.1, 0.0, 0.0, 0.2, inf, 100.0, 20.0).upper, inf);
}

// The least acceleration inside the bounds (what remains when no lower-priority task asks for more), from
// outside the band: x is driven in and, once in, never leaves; with nothing else acting it coasts across
// and comes to rest at the far edge, braked by the far edge's PD without overshoot.
TEST(BandBounds, TheLeastAdmissibleAccelerationEntersAndStaysInTheBand) {
  const double kp = 100.0, kd = 20.0, dt = 1e-4;
  double x = -0.5, x_dot = 0.0, lowest_inside = 1.0, highest = x;
  bool entered = false;
  for (int i = 0; i < 30000; ++i) {
    const BandBounds b = bandBounds(x, x_dot, 0.0, 0.2, 0.6, kp, kd);
    const double a = std::clamp(0.0, b.lower, b.upper);
    x_dot += a * dt;
    x += x_dot * dt;
    entered = entered || x >= 0.2;
    if (entered) lowest_inside = std::min(lowest_inside, x);
    highest = std::max(highest, x);
  }
  EXPECT_TRUE(entered);
  EXPECT_GE(lowest_inside, 0.2 - 1e-6);
  EXPECT_LE(highest, 0.6 + 1e-4);
  EXPECT_NEAR(x, 0.6, 1e-3);
  EXPECT_NEAR(x_dot, 0.0, 1e-3);
}

}  // namespace
