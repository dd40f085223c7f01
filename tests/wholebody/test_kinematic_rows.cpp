// Acceleration rows (eq. 8, 15, 16, 17, 18 and the CoM height row): a q̈ that satisfies the rows produces the
// commanded acceleration, measured by central finite differences of placements along the motion.
#include "support.hpp"

namespace stride::wholebody::test {
namespace {

class KinematicRows : public ::testing::Test {
 protected:
  const Model& model = hrp2();
  Data data{model};
  Data oracle{model};
  std::vector<FrameIndex> frames = cycleFrames(model);
  std::mt19937 rng{99};

  State cycle() {
    State s = randomState(model, rng);
    computeCycleTerms(model, data, s.q, s.v, frames);
    return s;
  }
};

TEST_F(KinematicRows, ContactMaintenanceKeepsTheSoleStill) {
  const FrameIndex sole = model.frameId("l_sole");
  for (int trial = 0; trial < 4; ++trial) {
    const State s = cycle();
    Eigen::MatrixXd A(6, model.nv);
    Eigen::VectorXd b(6);
    contactMaintenanceRows(model, data, sole, A, b);
    const Eigen::VectorXd qdd = satisfy(A, b, s.a);
    const Vector6 acc = frameAccelerationFD(model, oracle, s.q, s.v, qdd, sole);
    EXPECT_LT(acc.norm(), 2e-5) << acc.transpose();
    // With a prescribed a_c the sole follows it.
    Vector6 a_c;
    a_c << 0.3, -0.2, 0.1, 0.5, -0.4, 0.2;
    contactMaintenanceRows(model, data, sole, A, b, a_c);
    const Vector6 acc2 = frameAccelerationFD(model, oracle, s.q, s.v, satisfy(A, b, s.a), sole);
    EXPECT_LT((acc2 - a_c).norm(), 2e-5) << acc2.transpose();
  }
}

TEST_F(KinematicRows, ComCouplingGivesTheComAcceleration) {
  for (int trial = 0; trial < 4; ++trial) {
    const State s = cycle();
    Eigen::MatrixXd A_qdd(2, model.nv), A_com(2, 2);
    Eigen::VectorXd b(2);
    comCouplingRows(model, data, A_qdd, A_com, b);
    EXPECT_TRUE(A_com.isApprox(-Eigen::Matrix2d::Identity()));
    // For any q̈ the row is satisfied by c̈₀ = −A_com⁻¹ (A_qdd q̈ − b) = A_qdd q̈ − b.
    const Vector2 comacc = A_qdd * s.a - b;
    const Vector3 measured = comAccelerationFD(model, oracle, s.q, s.v, s.a);
    EXPECT_LT((measured.head<2>() - comacc).norm(), 2e-5) << measured.transpose() << " vs " << comacc.transpose();
  }
}

TEST_F(KinematicRows, ComHeightRowIsAPDOnTheMeasuredHeight) {
  const ComHeightReference ref{0.75, 64.0, 16.0};
  for (int trial = 0; trial < 4; ++trial) {
    const State s = cycle();
    Eigen::MatrixXd A(1, model.nv);
    Eigen::VectorXd b(1);
    comHeightRow(model, data, s.v, ref, A, b);
    const Eigen::VectorXd qdd = satisfy(A, b, s.a);
    const Vector3 c = centerOfMass(model, oracle, s.q);
    const Vector3 cdot = comVelocityFD(model, oracle, s.q, s.v);
    const double commanded = ref.kp * (ref.height - c.z()) - ref.kd * cdot.z();
    const Vector3 measured = comAccelerationFD(model, oracle, s.q, s.v, qdd);
    EXPECT_NEAR(measured.z(), commanded, 2e-5 * (1.0 + std::abs(commanded)));
  }
}

TEST_F(KinematicRows, SaturatedPDClosedForms) {
  PositionReference ref;
  ref.position = Vector3(1.0, -0.5, 0.8);
  ref.velocity = Vector3(0.1, 0.0, -0.1);
  ref.acceleration = Vector3(0.0, 0.2, 0.0);
  const Vector3 p(0.2, 0.1, 0.7), pdot(0.3, -0.2, 0.05);
  PositionGains gains{36.0, 12.0};
  // Unsaturated: the textbook PD with feed-forward.
  const Vector3 plain = ref.acceleration + gains.kp * (ref.position - p) + gains.kd * (ref.velocity - pdot);
  EXPECT_TRUE(saturatedPD(gains, ref, p, pdot).isApprox(plain, 1e-14));
  // Velocity saturation: desired velocity of norm v_max along ṗ* + (K_p/K_d) e.
  gains.max_velocity = 0.25;
  const Vector3 vd = ref.velocity + (gains.kp / gains.kd) * (ref.position - p);
  const Vector3 vd_sat = vd.normalized() * 0.25;
  EXPECT_TRUE(saturatedPD(gains, ref, p, pdot).isApprox(ref.acceleration + gains.kd * (vd_sat - pdot), 1e-14));
  // Near the target the saturation is inactive.
  EXPECT_TRUE(saturatedPD(gains, ref, ref.position - Vector3(0.001, 0, 0), ref.velocity)
                  .isApprox(ref.acceleration + Vector3(gains.kp * 0.001, 0, 0), 1e-12));
  // Acceleration saturation keeps the direction and caps the norm.
  gains.max_velocity = kInfinity;
  gains.max_acceleration = 2.0;
  const Vector3 capped = saturatedPD(gains, ref, p, pdot);
  EXPECT_NEAR(capped.norm(), 2.0, 1e-12);
  EXPECT_TRUE(capped.normalized().isApprox(plain.normalized(), 1e-12));
  // Velocity saturation needs damping.
  EXPECT_THROW(saturatedPD(PositionGains{10.0, 0.0, 1.0}, ref, p, pdot), std::invalid_argument);
  EXPECT_TRUE(saturatedPD(PositionGains{10.0, 0.0}, ref, p, pdot)
                  .isApprox(ref.acceleration + 10.0 * (ref.position - p), 1e-14));
}

TEST_F(KinematicRows, PositionTaskProducesThePDAcceleration) {
  const FrameIndex hand = model.frameId("r_hand");
  const PositionGains gains{25.0, 10.0, 0.5, 20.0};
  for (int trial = 0; trial < 4; ++trial) {
    const State s = cycle();
    PositionReference ref;
    ref.position = data.frame_translation[static_cast<std::size_t>(hand)] + Vector3(0.4, -0.3, 0.2);
    Eigen::MatrixXd A(3, model.nv);
    Eigen::VectorXd b(3);
    framePositionTaskRows(model, data, hand, s.v, ref, gains, A, b);
    // Rows in closed form from the independent per-frame functions.
    Matrix6X J(6, model.nv);
    forwardKinematics(model, oracle, s.q, s.v);
    updateFramePlacement(model, oracle, hand);
    frameJacobian(model, oracle, hand, J);
    const Vector3 x = oracle.frame_translation[static_cast<std::size_t>(hand)];
    const Vector3 pi = saturatedPD(gains, ref, x, J.topRows<3>() * s.v);
    EXPECT_TRUE(A.isApprox(J.topRows<3>(), 1e-12));
    EXPECT_TRUE(b.isApprox(pi - frameAccelerationBias(model, oracle, hand).head<3>(), 1e-10));
    // And the acceleration it produces, by finite differences (velocity also by finite differences).
    const Vector3 velocity = frameVelocityFD(model, oracle, s.q, s.v, hand).head<3>();
    const Vector3 pi_fd = saturatedPD(gains, ref, x, velocity);
    const Vector6 acc = frameAccelerationFD(model, oracle, s.q, s.v, satisfy(A, b, s.a), hand);
    EXPECT_LT((acc.head<3>() - pi_fd).norm(), 5e-5) << acc.head<3>().transpose() << " vs " << pi_fd.transpose();
  }
}

TEST_F(KinematicRows, LogAndExpAreInverse) {
  std::mt19937 gen(5);
  for (int trial = 0; trial < 200; ++trial) {
    Vector3 axis = uniform(gen, 3, -1.0, 1.0).normalized();
    const double angle = (trial % 4 == 0) ? 1e-9 * trial : (trial % 4 == 1) ? M_PI - 1e-7 : 3.0 * (trial / 200.0);
    const Vector3 phi = angle * axis;
    const Matrix3 R = expSO3(phi);
    EXPECT_TRUE((R.transpose() * R).isApprox(Matrix3::Identity(), 1e-14));
    EXPECT_LT((logSO3(R) - phi).norm(), 1e-8 + 1e-12 * angle) << angle;
  }
}

TEST_F(KinematicRows, OrientationTaskProducesThePDAngularAcceleration) {
  const FrameIndex torso = model.frameId("torso");
  for (int trial = 0; trial < 4; ++trial) {
    const State s = cycle();
    OrientationReference ref;
    const Vector3 phi(0.3, -0.2, 0.5);
    const Matrix3 R = data.frame_rotation[static_cast<std::size_t>(torso)];
    ref.rotation = expSO3(phi) * R;
    ref.angular_velocity = Vector3(0.1, 0.2, -0.1);
    ref.angular_acceleration = Vector3(-0.5, 0.0, 0.3);
    ref.kp = 30.0;
    ref.kd = 11.0;
    Eigen::MatrixXd A(3, model.nv);
    Eigen::VectorXd b(3);
    frameOrientationTaskRows(model, data, torso, s.v, ref, A, b);
    // Closed form from the independent per-frame functions.
    Matrix6X J(6, model.nv);
    forwardKinematics(model, oracle, s.q, s.v);
    updateFramePlacement(model, oracle, torso);
    frameJacobian(model, oracle, torso, J);
    const Vector3 closed = ref.angular_acceleration + ref.kp * phi +
                           ref.kd * (ref.angular_velocity - J.bottomRows<3>() * s.v) -
                           frameAccelerationBias(model, oracle, torso).tail<3>();
    EXPECT_TRUE(A.isApprox(J.bottomRows<3>(), 1e-12));
    EXPECT_TRUE(b.isApprox(closed, 1e-10));
    const Vector3 omega = frameVelocityFD(model, oracle, s.q, s.v, torso).tail<3>();
    const Vector3 commanded = ref.angular_acceleration + ref.kp * phi + ref.kd * (ref.angular_velocity - omega);
    const Vector6 acc = frameAccelerationFD(model, oracle, s.q, s.v, satisfy(A, b, s.a), torso);
    EXPECT_LT((acc.tail<3>() - commanded).norm(), 5e-5) << acc.tail<3>().transpose() << " vs "
                                                        << commanded.transpose();
  }
}

TEST_F(KinematicRows, OrientationTaskSaturationScalesThePDDemandAlongItsAxis) {
  const FrameIndex torso = model.frameId("torso");
  const State s = cycle();
  OrientationReference ref;
  ref.rotation = expSO3(Vector3(0.3, -0.2, 0.5)) * data.frame_rotation[static_cast<std::size_t>(torso)];
  ref.angular_velocity = Vector3(0.1, 0.2, -0.1);
  ref.kp = 30.0;
  ref.kd = 11.0;
  Eigen::MatrixXd A(3, model.nv);
  Eigen::VectorXd b_free(3), b(3);
  frameOrientationTaskRows(model, data, torso, s.v, ref, A, b_free);
  const Vector3 bias = data.frame_bias[static_cast<std::size_t>(torso)].tail<3>();
  const Vector3 pi = b_free + bias;  // the unsaturated demand, checked against its closed form above
  for (const double fraction : {0.25, 0.999}) {
    ref.max_acceleration = fraction * pi.norm();
    frameOrientationTaskRows(model, data, torso, s.v, ref, A, b);
    const Vector3 commanded = b + bias;
    EXPECT_NEAR(commanded.norm(), ref.max_acceleration, 1e-12 * pi.norm()) << fraction;
    EXPECT_LT((commanded.normalized() - pi.normalized()).norm(), 1e-14) << fraction;
  }
  ref.max_acceleration = 1.001 * pi.norm();  // above the demand: eq. 18 unchanged
  frameOrientationTaskRows(model, data, torso, s.v, ref, A, b);
  EXPECT_EQ(b, b_free);
  for (const double bad : {0.0, -1.0}) {
    ref.max_acceleration = bad;
    EXPECT_THROW(frameOrientationTaskRows(model, data, torso, s.v, ref, A, b), std::invalid_argument) << bad;
  }
}

TEST_F(KinematicRows, SwingFootCouplingFollowsTheAffineAcceleration) {
  const FrameIndex foot = model.frameId("r_sole");
  for (int trial = 0; trial < 4; ++trial) {
    const State s = cycle();
    const Eigen::MatrixXd B = Eigen::MatrixXd::Random(3, 2) * 5.0;
    const Eigen::Vector3d c(0.5, -1.0, 2.0);
    const Eigen::Vector2d step(0.12, -0.2);
    Eigen::MatrixXd A_qdd(3, model.nv), A_y(3, 2);
    Eigen::VectorXd rhs(3);
    swingFootCouplingRows(model, data, foot, B, c, A_qdd, A_y, rhs);
    EXPECT_TRUE(A_y.isApprox(-B));
    // Rows A_qdd q̈ = rhs − A_y y for the chosen footstep y.
    const Eigen::VectorXd qdd = satisfy(A_qdd, rhs - A_y * step, s.a);
    const Vector6 acc = frameAccelerationFD(model, oracle, s.q, s.v, qdd, foot);
    const Vector3 expected = B * step + c;
    EXPECT_LT((acc.head<3>() - expected).norm(), 5e-5) << acc.head<3>().transpose();
  }
  // No footstep variable: a fixed target acceleration.
  cycle();
  Eigen::MatrixXd A_qdd(3, model.nv), A_y(3, 0);
  Eigen::VectorXd rhs(3);
  swingFootCouplingRows(model, data, foot, Eigen::MatrixXd(3, 0), Eigen::Vector3d::Zero(), A_qdd, A_y, rhs);
  EXPECT_TRUE(rhs.isApprox(-data.frame_bias[static_cast<std::size_t>(foot)].head<3>()));
}

}  // namespace
}  // namespace stride::wholebody::test
