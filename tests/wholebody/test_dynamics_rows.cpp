// Newton–Euler rows (eq. 2), contact generalized forces and torques (eq. 1) against RNEA and forward dynamics.
#include "support.hpp"

namespace stride::wholebody::test {
namespace {

class DynamicsRows : public ::testing::Test {
 protected:
  const Model& model = hrp2();
  Data data{model};
  Data oracle{model};
  std::vector<Contact> contacts = soles(model);
  std::vector<FrameIndex> frames = cycleFrames(model);
  std::mt19937 rng{2024};

  State cycle() {
    State s = randomState(model, rng);
    computeCycleTerms(model, data, s.q, s.v, frames);
    return s;
  }
  // Closed form of the root rows of J_cᵀ f: [Σ f_i; Σ (x_i − p) × f_i + n_i], from placements only.
  Vector6 rootWrench(const State& s, const Eigen::VectorXd& w, std::size_t count) {
    Vector6 out = Vector6::Zero();
    for (std::size_t i = 0; i < count; ++i) {
      Vector3 x;
      Matrix3 R;
      framePlacement(model, oracle, s.q, contacts[i].frame, x, R);
      const Vector6 fw = worldContactWrench(R, contacts[i].parameters, w.segment<7>(7 * static_cast<Eigen::Index>(i)));
      out.head<3>() += fw.head<3>();
      out.tail<3>() += (x - s.q.head<3>()).cross(fw.head<3>()) + fw.tail<3>();
    }
    return out;
  }
};

TEST_F(DynamicsRows, ContactGeneralizedForceRootRowsAreTheWrenchAboutTheRoot) {
  for (int trial = 0; trial < 5; ++trial) {
    const State s = cycle();
    const Eigen::VectorXd w = randomWrenches(rng, 2);
    Eigen::VectorXd gf(model.nv);
    contactGeneralizedForce(model, data, contacts, w, gf);
    EXPECT_TRUE(gf.head<6>().isApprox(rootWrench(s, w, 2), 1e-12)) << gf.head<6>().transpose();
  }
}

// Virtual power: vᵀ J_cᵀ f = Σ ẋ_i · f_i + ω_i · n_i with the sole velocities measured by finite differences.
TEST_F(DynamicsRows, ContactGeneralizedForceMatchesVirtualPower) {
  for (int trial = 0; trial < 5; ++trial) {
    const State s = cycle();
    const Eigen::VectorXd w = randomWrenches(rng, 2);
    Eigen::VectorXd gf(model.nv);
    contactGeneralizedForce(model, data, contacts, w, gf);
    double power = 0.0;
    for (std::size_t i = 0; i < 2; ++i) {
      const auto f = static_cast<std::size_t>(contacts[i].frame);
      const Vector6 fw = worldContactWrench(data.frame_rotation[f], contacts[i].parameters,
                                            w.segment<7>(7 * static_cast<Eigen::Index>(i)));
      power += frameVelocityFD(model, oracle, s.q, s.v, contacts[i].frame).dot(fw);
    }
    EXPECT_NEAR(s.v.dot(gf), power, 1e-6 * (1.0 + std::abs(power)));
  }
}

// For any q̈ and w satisfying the rows, RNEA(q, v, q̈) has the root rows of J_cᵀ f (no root actuation).
TEST_F(DynamicsRows, NewtonEulerRowsLeaveNoRootForce) {
  for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{2}}) {
    for (int trial = 0; trial < 4; ++trial) {
      const State s = cycle();
      const std::span<const Contact> active(contacts.data(), count);
      const auto nw = static_cast<Eigen::Index>(7 * count);
      Eigen::MatrixXd A_qdd(6, model.nv), A_w(6, nw);
      Eigen::VectorXd b(6);
      newtonEulerRows(model, data, active, A_qdd, A_w, b);
      const Eigen::VectorXd w = randomWrenches(rng, count);
      // Random joint accelerations; solve the 6 base accelerations from the rows.
      Eigen::VectorXd qdd = s.a;
      const Eigen::VectorXd rhs = b - A_w * w - A_qdd.rightCols(model.nj) * qdd.tail(model.nj);
      qdd.head<6>() = A_qdd.leftCols<6>().lu().solve(rhs);
      ASSERT_TRUE((A_qdd * qdd + A_w * w).isApprox(b, 1e-9));
      const Eigen::VectorXd tau = rnea(model, oracle, s.q, s.v, qdd);
      const Vector6 expected = rootWrench(s, w, count);
      EXPECT_LT((tau.head<6>() - expected).norm(), 1e-8 * (1.0 + expected.norm()))
          << count << " contacts: " << (tau.head<6>() - expected).transpose();
    }
  }
}

TEST_F(DynamicsRows, NewtonEulerRowsInClosedForm) {
  const State s = cycle();
  Eigen::MatrixXd A_qdd(6, model.nv), A_w(6, 14);
  Eigen::VectorXd b(6);
  newtonEulerRows(model, data, contacts, A_qdd, A_w, b);
  const Eigen::MatrixXd H = crba(model, oracle, s.q);
  const Eigen::VectorXd h = nonLinearEffects(model, oracle, s.q, s.v);
  EXPECT_TRUE(A_qdd.isApprox(H.topRows(6), 1e-12));
  EXPECT_TRUE(b.isApprox(-h.head(6), 1e-12));
  // Column k of A_w is minus the root wrench of a unit variable.
  for (Eigen::Index k = 0; k < 14; ++k) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(14, k);
    EXPECT_TRUE(A_w.col(k).isApprox(-rootWrench(s, e, 2), 1e-12)) << "column " << k;
  }
}

// τ(q̈, w) reproduces q̈ through forward dynamics with the contact forces as external generalized forces.
TEST_F(DynamicsRows, TorquesReproduceTheAccelerationsThroughForwardDynamics) {
  for (int trial = 0; trial < 5; ++trial) {
    const State s = cycle();
    Eigen::MatrixXd A_qdd(6, model.nv), A_w(6, 14);
    Eigen::VectorXd b(6);
    newtonEulerRows(model, data, contacts, A_qdd, A_w, b);
    const Eigen::VectorXd w = randomWrenches(rng, 2);
    Eigen::VectorXd qdd = s.a;
    qdd.head<6>() = A_qdd.leftCols<6>().lu().solve(b - A_w * w - A_qdd.rightCols(model.nj) * qdd.tail(model.nj));
    Eigen::VectorXd tau(model.nj), gf(model.nv);
    jointTorques(model, data, contacts, qdd, w, tau);
    contactGeneralizedForce(model, data, contacts, w, gf);
    Eigen::VectorXd generalized = gf;
    generalized.tail(model.nj) += tau;
    const Eigen::VectorXd ddq = forwardDynamics(model, oracle, s.q, s.v, generalized);
    EXPECT_LT((ddq - qdd).norm(), 1e-7 * (1.0 + qdd.norm())) << (ddq - qdd).transpose();
  }
}

TEST_F(DynamicsRows, TorqueLimitRowsAreTheTorqueMinusItsBias) {
  const State s = cycle();
  Eigen::MatrixXd A_qdd(model.nj, model.nv), A_w(model.nj, 14);
  Eigen::VectorXd lb(model.nj), ub(model.nj), tau(model.nj);
  torqueLimitRows(model, data, contacts, A_qdd, A_w, lb, ub, 0.8);
  const Eigen::VectorXd w = randomWrenches(rng, 2);
  jointTorques(model, data, contacts, s.a, w, tau);
  const Eigen::VectorXd h1 = data.h.tail(model.nj);
  EXPECT_TRUE((A_qdd * s.a + A_w * w + h1).isApprox(tau, 1e-12));
  for (JointIndex j = 0; j < model.nj; ++j) {
    const double limit = 0.8 * model.joints[static_cast<std::size_t>(j)].effort_limit;
    ASSERT_TRUE(std::isfinite(limit)) << model.joints[static_cast<std::size_t>(j)].name;
    EXPECT_NEAR(lb[j] + h1[j], -limit, 1e-9);
    EXPECT_NEAR(ub[j] + h1[j], limit, 1e-9);
  }
  EXPECT_THROW(torqueLimitRows(model, data, contacts, A_qdd, A_w, lb, ub, 0.0), std::invalid_argument);
}

TEST_F(DynamicsRows, WrongBlockSizesAreRejected) {
  cycle();
  Eigen::MatrixXd A_qdd(6, model.nv), A_w(6, 7);  // two contacts need 14 columns
  Eigen::VectorXd b(6);
  try {
    newtonEulerRows(model, data, contacts, A_qdd, A_w, b);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("A_wrench is 6x7, expected 6x14"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stride::wholebody::test
