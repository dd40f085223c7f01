// HRP-2 standing in half-sitting on the ground for 2 s under a joint PD around half-sitting plus the
// static-equilibrium feedforward of our model. Checks: no fall, both feet keep their four contacts, each
// foot's measured centre of pressure lies inside its sole, and in the settled state the total ground
// reaction equals the weight and its centre of pressure is the ground projection of the CoM (static
// equilibrium: the ZMP is under the CoM).

#include "sim_test_support.hpp"

#include <stride/model/dynamics.hpp>
#include <stride/model/kinematics.hpp>
#include <stride/model/urdf.hpp>
#include <stride/sim/ode_world.hpp>

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace stride::sim {
namespace {

/// Joint torques (model order) that hold q at rest with the weight spread over both soles:
/// g(q) = Sᵀτ + J_rᵀ w_r + J_lᵀ w_l. The unactuated rows fix the sole wrenches (minimum norm among the
/// solutions of J_uᵀ w = g_u), the actuated rows then give τ = g_a − J_aᵀ w.
Eigen::VectorXd staticFeedforward(const Model& model, Data& data, const Eigen::VectorXd& q) {
  const Eigen::VectorXd g = nonLinearEffects(model, data, q, Eigen::VectorXd::Zero(model.nv));
  Eigen::MatrixXd jt(model.nv, 12);
  int col = 0;
  for (const char* sole : {"r_sole", "l_sole"}) {
    const FrameIndex f = model.frameId(sole);
    computeFrameJacobian(model, data, q, f);
    jt.middleCols(col, 6) = data.frame_jacobian[static_cast<std::size_t>(f)].transpose();
    col += 6;
  }
  const Eigen::MatrixXd a = jt.topRows(6);
  const Eigen::VectorXd w = a.transpose() * (a * a.transpose()).ldlt().solve(g.head(6));
  return g.tail(model.nj) - jt.bottomRows(model.nj) * w;
}

TEST(OdeStanding, Hrp2StandsInHalfSittingForTwoSeconds) {
  if (!test::hrp2Available()) GTEST_SKIP() << "no " << test::hrp2Urdf();
  const std::string urdf = test::hrp2Urdf();
  OdeWorld w = OdeWorld::fromUrdfFile(urdf);
  const Model model = loadUrdf(urdf);
  Data data(model);
  const int nj = w.nj();
  std::vector<int> model_joint(static_cast<std::size_t>(nj));
  for (int i = 0; i < nj; ++i) model_joint[static_cast<std::size_t>(i)] = model.jointIndex(w.jointNames()[static_cast<std::size_t>(i)]);

  const Eigen::VectorXd q_ref = test::hrp2HalfSitting(w.jointNames());
  Eigen::VectorXd q_ref_model = q_ref;
  for (int i = 0; i < nj; ++i) q_ref_model[7 + model_joint[static_cast<std::size_t>(i)]] = q_ref[7 + i];
  const Eigen::VectorXd tau_model = staticFeedforward(model, data, q_ref_model);
  crba(model, data, q_ref_model);

  // Gains: the legs carry the robot through their feet, so they get stiff fixed gains; every other joint
  // gets kp = ω² H_jj, kd = 2 ω H_jj (ω = 30 rad/s, critically damped on the inertia it moves), which
  // keeps the explicit PD stable on the 1e-4 kg·m² wrists (kd h / H_jj = 0.06).
  Eigen::VectorXd tau_ff(nj), kp(nj), kd(nj);
  for (int i = 0; i < nj; ++i) {
    const int j = model_joint[static_cast<std::size_t>(i)];
    tau_ff[i] = tau_model[j];
    const std::string& name = w.jointNames()[static_cast<std::size_t>(i)];
    const bool leg = name.rfind("RLEG", 0) == 0 || name.rfind("LLEG", 0) == 0;
    const double omega = 30.0, inertia = data.H(6 + j, 6 + j);
    kp[i] = leg ? 2000.0 : omega * omega * inertia;
    kd[i] = leg ? 40.0 : 2.0 * omega * inertia;
  }

  w.setState(q_ref, Eigen::VectorXd::Zero(w.nv()));
  const Eigen::Vector3d com0 = w.centerOfMass();
  Eigen::VectorXd q(w.nq()), v(w.nv());
  const int steps = 2000;
  ASSERT_EQ(w.footContacts().size(), 2u);
  int first_both = -1, lost_after_first = 0;
  double worst_cop_margin = 1.0;  // smallest distance of a foot CoP to its sole boundary [m]
  Eigen::Vector3d force_sum = Eigen::Vector3d::Zero(), moment_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_sum = Eigen::Vector3d::Zero();
  int averaged = 0;
  for (int k = 0; k < steps; ++k) {
    w.getState(q, v);
    const Eigen::VectorXd tau = tau_ff + kp.cwiseProduct(q_ref.tail(nj) - q.tail(nj)) - kd.cwiseProduct(v.tail(nj));
    w.applyTorques(tau);
    w.step();
    bool both = true;
    for (const FootContact& foot : w.footContacts()) {
      both = both && foot.in_contact && foot.points == 4;
      if (!foot.in_contact) continue;
      const bool right = foot.link == "RLEG_LINK5";
      const Eigen::Vector3d local = w.linkPose(right ? "r_sole" : "l_sole").inverse() * foot.cop;
      const double y_min = right ? -0.075 : -0.056, y_max = right ? 0.056 : 0.075;
      worst_cop_margin = std::min({worst_cop_margin, local.x() + 0.100, 0.130 - local.x(), local.y() - y_min, y_max - local.y()});
    }
    if (both && first_both < 0) first_both = k;
    if (!both && first_both >= 0) ++lost_after_first;
    if (k >= steps - 500) {  // the last 0.5 s: settled
      for (const FootContact& foot : w.footContacts()) {
        force_sum += foot.force;
        moment_sum += foot.moment;
      }
      com_sum += w.centerOfMass();
      ++averaged;
    }
  }
  w.getState(q, v);
  EXPECT_FALSE(w.fallen());
  EXPECT_TRUE(w.events().empty());
  // Half-sitting leaves the sole spheres 2e-7 m above the ground (rounding of the published angles): the
  // contacts start within the first steps and must never be lost afterwards.
  EXPECT_GE(first_both, 0);
  EXPECT_LE(first_both, 5);
  EXPECT_EQ(lost_after_first, 0);
  EXPECT_GT(worst_cop_margin, 0.0) << "a foot's centre of pressure left its sole";
  EXPECT_LT((w.centerOfMass() - com0).norm(), 2e-3);
  EXPECT_LT((q.tail(nj) - q_ref.tail(nj)).cwiseAbs().maxCoeff(), 0.01);
  EXPECT_LT(v.cwiseAbs().maxCoeff(), 1e-3);

  const Eigen::Vector3d force = force_sum / averaged, moment = moment_sum / averaged, com = com_sum / averaged;
  const double weight = w.totalMass() * 9.81;
  EXPECT_NEAR(force.z(), weight, 1e-3 * weight);
  EXPECT_LT(force.head<2>().norm(), 1e-3 * weight);
  // Measured: f_z = 568.978 N for a weight of 568.980 N, |f_xy| = 0.035 N, CoP − CoM = 6e-5 m, CoM drift
  // 0.18 mm, joint errors ≤ 1.5e-4 rad, every foot CoP ≥ 16 mm inside its sole.
  // Total CoP of both feet, (−n_y/f_z, n_x/f_z), against the CoM projection.
  const Eigen::Vector2d cop(-moment.y() / force.z(), moment.x() / force.z());
  EXPECT_LT((cop - com.head<2>()).norm(), 1e-3) << "CoP " << cop.transpose() << ", CoM " << com.head<2>().transpose();
  // By symmetry each foot carries half the weight.
  for (const FootContact& foot : w.footContacts()) EXPECT_NEAR(foot.force.z(), 0.5 * weight, 0.05 * weight) << foot.link;
  // Each foot in static equilibrium: ankle-roll wrench + ground wrench + weight = 0, moments about the
  // ankle anchor (the F/T-sensor reading balances the ground reaction and the foot's weight). Measured
  // 4.4e-7 N and 2.6e-8 N·m (the foot's m·a in the settled state); tolerances 1e-4 N, 1e-5 N·m.
  for (const FootContact& foot : w.footContacts()) {
    const bool right = foot.link == "RLEG_LINK5";
    const JointWrench& ankle = w.jointWrench(w.jointIndex(right ? "RLEG_JOINT5" : "LLEG_JOINT5"));
    const Body& body = model.bodies[static_cast<std::size_t>(model.joints[static_cast<std::size_t>(model.jointIndex(right ? "RLEG_JOINT5" : "LLEG_JOINT5"))].child)];
    const Eigen::Vector3d weight_force = body.mass * Eigen::Vector3d(0, 0, -9.81);
    const Eigen::Vector3d com_foot = w.linkPose(foot.link) * body.com;
    const Eigen::Vector3d force_residual = ankle.force + foot.force + weight_force;
    const Eigen::Vector3d moment_residual = ankle.moment + (foot.moment - ankle.point.cross(foot.force)) +
                                            (com_foot - ankle.point).cross(weight_force);
    std::printf("%s foot balance: |ΣF| = %.2e N, |ΣM| = %.2e N·m (ankle force %.1f N)\n", foot.link.c_str(),
                force_residual.norm(), moment_residual.norm(), ankle.force.norm());
    EXPECT_LT(force_residual.norm(), 1e-4) << foot.link;
    EXPECT_LT(moment_residual.norm(), 1e-5) << foot.link;
  }
  std::printf("settled: f = (%.3f %.3f %.3f) N (weight %.3f), CoP - CoM = (%.2e %.2e) m, CoP margin %.4f m, "
              "CoM drift %.2e m, max joint error %.2e rad\n",
              force.x(), force.y(), force.z(), weight, cop.x() - com.x(), cop.y() - com.y(), worst_cop_margin,
              (w.centerOfMass() - com0).norm(), (q.tail(nj) - q_ref.tail(nj)).cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace stride::sim
