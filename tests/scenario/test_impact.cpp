// The ideal engine's push is the velocity jump of eq. 23-24: H (q̇⁺ − q̇⁻) = J_cᵀ r_c + J_dᵀ r_d, J_c q̇⁺ = 0.
// Oracles: the residuals of both equations, a dense solve of the whole KKT system (full-pivot LU), and the
// momentum balance m Δċ = r_d + Σ f_c (closed form: only external impulses change the linear momentum).
#include <stride/sim/engine.hpp>
#include <stride/sim/impact.hpp>

#include <stride/model/all.hpp>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <memory>
#include <random>

namespace {

using namespace stride;

struct Fixture {
  Model model = loadUrdf(STRIDE_HRP2_URDF);
  Data data{model};
  std::vector<FrameIndex> feet{model.frameId("r_sole"), model.frameId("l_sole")};
  FrameIndex torso = model.frameId("torso");
};

Matrix6X jacobian(const Model& m, Data& d, const Eigen::VectorXd& q, FrameIndex f) {
  computeFrameJacobian(m, d, q, f);
  return d.frame_jacobian[static_cast<std::size_t>(f)];
}

/// Half-sitting-like: legs bent symmetrically, soles flat on z = 0.
Eigen::VectorXd halfSittingOnTheGround(Fixture& fx) {
  Eigen::VectorXd q = neutralConfiguration(fx.model);
  for (const char* leg : {"RLEG", "LLEG"}) {
    q[Model::idxQ(fx.model.jointIndex(std::string(leg) + "_JOINT2"))] = -0.45;
    q[Model::idxQ(fx.model.jointIndex(std::string(leg) + "_JOINT3"))] = 0.87;
    q[Model::idxQ(fx.model.jointIndex(std::string(leg) + "_JOINT4"))] = -0.42;
  }
  forwardKinematics(fx.model, fx.data, q);
  updateFramePlacement(fx.model, fx.data, fx.feet[0]);
  q[2] -= fx.data.frame_translation[static_cast<std::size_t>(fx.feet[0])].z();
  return q;
}

/// The ideal engine on the fixture's model, both soles, 1 ms steps.
std::unique_ptr<sim::Engine> idealEngine(const Fixture& fx) {
  sim::EngineSetup setup;
  setup.model = &fx.model;
  setup.feet = {"r_sole", "l_sole"};
  setup.step = 1e-3;
  return sim::makeIdealEngine(setup);
}

TEST(IdealImpact, SatisfiesTheImpactEquationsAndMatchesADenseKktSolve) {
  Fixture fx;
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 0.5);
  sim::ImpactSolver impact(fx.model, 2);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(fx.model, rng);
    Eigen::VectorXd v(fx.model.nv);
    for (int i = 0; i < v.size(); ++i) v[i] = n(rng);
    const Eigen::Vector3d r_d(n(rng) * 30, n(rng) * 30, n(rng) * 5);
    impact.solve(fx.model, fx.data, q, v, fx.feet, fx.torso, r_d);
    const Eigen::VectorXd vp = impact.velocity();
    const Eigen::VectorXd rc = impact.contactImpulse();

    crba(fx.model, fx.data, q);
    const Eigen::MatrixXd H = fx.data.H;
    Eigen::MatrixXd Jc(12, fx.model.nv);
    Jc << jacobian(fx.model, fx.data, q, fx.feet[0]), jacobian(fx.model, fx.data, q, fx.feet[1]);
    const Eigen::MatrixXd Jd = jacobian(fx.model, fx.data, q, fx.torso).topRows<3>();

    // Eq. 24 and eq. 23.
    EXPECT_LT((Jc * vp).norm(), 1e-9) << "trial " << trial;
    const Eigen::VectorXd residual = H * (vp - v) - Jc.transpose() * rc - Jd.transpose() * r_d;
    EXPECT_LT(residual.norm(), 1e-8 * (1 + r_d.norm())) << "trial " << trial;

    // Dense KKT: [H −Jcᵀ; Jc 0] [v⁺; r_c] = [H v⁻ + Jdᵀ r_d; 0].
    const int nv = fx.model.nv;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nv + 12, nv + 12);
    K.topLeftCorner(nv, nv) = H;
    K.topRightCorner(nv, 12) = -Jc.transpose();
    K.bottomLeftCorner(12, nv) = Jc;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nv + 12);
    rhs.head(nv) = H * v + Jd.transpose() * r_d;
    const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
    EXPECT_LT((sol.head(nv) - vp).norm(), 1e-8 * (1 + vp.norm())) << "trial " << trial;
    EXPECT_LT((sol.tail(12) - rc).norm(), 1e-7 * (1 + rc.norm())) << "trial " << trial;

    // Linear momentum: m Δċ = r_d + f_r + f_l.
    jacobianCenterOfMass(fx.model, fx.data, q);
    const Eigen::Vector3d dp = fx.data.mass * (fx.data.com_jacobian * (vp - v));
    const Eigen::Vector3d external = r_d + rc.segment<3>(0) + rc.segment<3>(6);
    EXPECT_LT((dp - external).norm(), 1e-8 * (1 + r_d.norm())) << "trial " << trial;
  }
}

TEST(IdealImpact, FreeFlightMomentumChangeEqualsTheImpulse) {
  Fixture fx;
  std::mt19937 rng(3);
  sim::ImpactSolver impact(fx.model, 2);
  const Eigen::VectorXd q = randomConfiguration(fx.model, rng);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(fx.model.nv);
  const Eigen::Vector3d r_d(0, 15, 0);
  impact.solve(fx.model, fx.data, q, v, {}, fx.torso, r_d);
  jacobianCenterOfMass(fx.model, fx.data, q);
  const Eigen::Vector3d dp = fx.data.mass * (fx.data.com_jacobian * impact.velocity());
  EXPECT_LT((dp - r_d).norm(), 1e-10);
  // The CoM velocity jump of the whole robot is r_d / m (58 kg: 0.26 m/s for 15 N·s).
  EXPECT_NEAR((dp / fx.data.mass).y(), 15.0 / totalMass(fx.model), 1e-12);
}

TEST(IdealImpact, WithoutPushIsTheInertiaWeightedProjection) {
  // r_d = 0: q̇⁺ minimises ‖q̇⁺ − q̇⁻‖_H subject to J_c q̇⁺ = 0, so H (q̇⁺ − q̇⁻) ⟂ null(J_c): ∃ r_c, H Δ = J_cᵀ r_c,
  // and a second projection changes nothing.
  Fixture fx;
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 0.5);
  sim::ImpactSolver impact(fx.model, 2);
  const Eigen::VectorXd q = randomConfiguration(fx.model, rng);
  Eigen::VectorXd v(fx.model.nv);
  for (int i = 0; i < v.size(); ++i) v[i] = n(rng);
  impact.solve(fx.model, fx.data, q, v, fx.feet, -1, Eigen::Vector3d::Zero());
  const Eigen::VectorXd once = impact.velocity();
  impact.solve(fx.model, fx.data, q, once, fx.feet, -1, Eigen::Vector3d::Zero());
  EXPECT_LT((impact.velocity() - once).norm(), 1e-10);
  EXPECT_LT(impact.contactImpulse().norm(), 1e-8);
}

TEST(IdealEngine, PushOnAStandingRobotKeepsTheFeetStillAndReportsTheImpulse) {
  Fixture fx;
  Eigen::VectorXd q = halfSittingOnTheGround(fx);

  auto engine = idealEngine(fx);
  engine->reset(q, Eigen::VectorXd::Zero(fx.model.nv));
  sim::Push push;
  push.time = 0.002;
  push.body = "torso";
  push.impulse = Eigen::Vector3d(0, 15, 0);
  push.duration = 1e-3;  // one step: a single impact
  engine->addPush(push);
  const Eigen::VectorXd qdd = Eigen::VectorXd::Zero(fx.model.nv), tau;
  // Three steps of 1 ms: the push is applied at the start of the third (t = 2 ms), where the stance is
  // decided at rest; q̈ = 0 is not a command that keeps feet down afterwards, so stop there.
  engine->advance(qdd, tau, 0.003);

  Eigen::VectorXd q1, v1;
  engine->state(q1, v1);
  ASSERT_EQ(engine->pushReports().size(), 1u);
  EXPECT_TRUE(engine->pushReports()[0].done);
  EXPECT_EQ(engine->pushReports()[0].delivered, push.impulse);
  EXPECT_TRUE(engine->feetInContact()[0] && engine->feetInContact()[1]);
  forwardKinematics(fx.model, fx.data, q1, v1);
  for (auto f : fx.feet) {
    updateFramePlacement(fx.model, fx.data, f);
    EXPECT_LT(frameVelocity(fx.model, fx.data, f).norm(), 1e-9);
  }
  // The robot moves toward +y (the exact balance with the contact impulses is checked above).
  jacobianCenterOfMass(fx.model, fx.data, q1);
  EXPECT_GT(fx.data.mass * (fx.data.com_jacobian * v1).y(), 0.0);
}

TEST(IdealEngine, ABodyOtherThanAFootAtTheGroundIsANonFootContact) {
  // The ideal engine has no ground geometry; a knee at the ground must still count as a fall. Standing in
  // half-sitting no body but the feet is near the ground; the same posture 0.3 m lower puts the knees
  // (0.3 m above the soles) there.
  Fixture fx;
  Eigen::VectorXd q = halfSittingOnTheGround(fx);
  auto engine = idealEngine(fx);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(fx.model.nv), tau;
  engine->reset(q, zero);
  engine->advance(zero, tau, 0.002);
  EXPECT_FALSE(engine->nonFootContact());
  EXPECT_EQ(engine->nonFootContactLink(), "");
  q[2] -= 0.3;
  engine->reset(q, zero);
  engine->advance(zero, tau, 0.002);
  EXPECT_TRUE(engine->nonFootContact());
  EXPECT_NE(engine->nonFootContactLink().find("LEG_LINK"), std::string::npos) << engine->nonFootContactLink();
}

TEST(IdealEngine, APulseIsItsImpulseSpreadEvenlyOverTheSubStepsItLasts) {
  // A 10 ms pulse is the same as ten 1 ms impacts of a tenth each, one per sub-step; its report counts what
  // was delivered so far. Free flight (no stance foot), q̈ = 0: nothing else changes the velocity.
  Fixture fx;
  Eigen::VectorXd q = neutralConfiguration(fx.model);
  q[2] += 1.0;
  const Eigen::Vector3d impulse(4, -10, 2);
  auto pulse = idealEngine(fx), impacts = idealEngine(fx);
  pulse->reset(q, Eigen::VectorXd::Zero(fx.model.nv));
  impacts->reset(q, Eigen::VectorXd::Zero(fx.model.nv));
  pulse->addPush(sim::Push{0.0, "torso", impulse, 0.01});
  for (int i = 0; i < 10; ++i) impacts->addPush(sim::Push{1e-3 * i, "torso", impulse / 10, 1e-3});
  const Eigen::VectorXd qdd = Eigen::VectorXd::Zero(fx.model.nv), tau;
  pulse->advance(qdd, tau, 0.005);
  EXPECT_FALSE(pulse->pushReports()[0].done);
  EXPECT_LT((pulse->pushReports()[0].delivered - 0.5 * impulse).norm(), 1e-12);
  pulse->advance(qdd, tau, 0.01);
  impacts->advance(qdd, tau, 0.015);
  EXPECT_TRUE(pulse->pushReports()[0].done);
  EXPECT_LT((pulse->pushReports()[0].delivered - impulse).norm(), 1e-12);
  Eigen::VectorXd q1, v1, q2, v2;
  pulse->state(q1, v1);
  impacts->state(q2, v2);
  EXPECT_LT((v1 - v2).norm(), 1e-12);
  EXPECT_LT((q1 - q2).norm(), 1e-12);
  EXPECT_GT(v1.norm(), 0.1);  // it did move
}

}  // namespace

namespace {

TEST(IdealCop, AtRestAndUnderUniformVerticalAccelerationIsTheCoMProjection) {
  // Closed form: when every body has the same linear acceleration a ẑ and no rotation, the ground reaction
  // is m (g + a) ẑ through the CoM, so the CoP is the CoM's ground projection.
  Fixture fx;
  std::mt19937 rng(5);
  const Eigen::VectorXd q = randomConfiguration(fx.model, rng);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(fx.model.nv);
  centerOfMass(fx.model, fx.data, q);
  const Eigen::Vector2d com = fx.data.com.head<2>();
  for (double a : {0.0, 2.0, -4.0}) {
    Eigen::VectorXd qdd = Eigen::VectorXd::Zero(fx.model.nv);
    qdd[2] = a;
    Eigen::Vector2d cop;
    ASSERT_TRUE(sim::groundReactionCop(fx.model, fx.data, q, v, qdd, cop));
    EXPECT_LT((cop - com).norm(), 1e-10) << "a = " << a;
  }
  // Free fall (a = −g): no support.
  Eigen::VectorXd qdd = Eigen::VectorXd::Zero(fx.model.nv);
  qdd[2] = -9.81;
  Eigen::Vector2d cop;
  EXPECT_FALSE(sim::groundReactionCop(fx.model, fx.data, q, v, qdd, cop));
}

TEST(IdealCop, HorizontalCoMAccelerationShiftsTheCopByTheLipFormula) {
  // Linear acceleration a x̂ of the whole robot, no rotation: F = m (a, 0, g), moment about the CoM zero,
  // so the CoP is c_x − c_z a / g (the linear-inverted-pendulum relation, exact here).
  Fixture fx;
  std::mt19937 rng(9);
  Eigen::VectorXd q = randomConfiguration(fx.model, rng);
  q[2] = 0.7;
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(fx.model.nv);
  centerOfMass(fx.model, fx.data, q);
  const Eigen::Vector3d c = fx.data.com;
  Eigen::VectorXd qdd = Eigen::VectorXd::Zero(fx.model.nv);
  qdd[0] = 1.5;
  Eigen::Vector2d cop;
  ASSERT_TRUE(sim::groundReactionCop(fx.model, fx.data, q, v, qdd, cop));
  EXPECT_NEAR(cop.x(), c.x() - c.z() * 1.5 / 9.81, 1e-10);
  EXPECT_NEAR(cop.y(), c.y(), 1e-10);
}

}  // namespace
