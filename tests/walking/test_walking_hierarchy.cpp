// The assembled 5-level HRP-2 walking hierarchy (configs/hrp2_walking.xml) through the Controller:
// problem sizes in double and single support, the solution against the equations of motion (eq. 1-2)
// and the contact constraint (eq. 8) rebuilt from the model, and a closed loop on an ideal integrator.
#include <stride/core/controller.hpp>
#include <stride/core/robot_model.hpp>
#include <stride/model/configuration.hpp>
#include <stride/model/data.hpp>
#include <stride/model/dynamics.hpp>
#include <stride/plugins/support_state.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace sc = stride::core;

namespace {

std::string config(const char* name) { return std::string(STRIDE_SOURCE_DIR) + "/configs/" + name; }

struct Sizes {
  int n = 0, equalities = 0, inequalities = 0, bounds = 0;
};

Sizes sizes(const sc::Controller& c) {
  Sizes s;
  s.n = c.lastResult().variables;
  for (const auto& L : c.levels()) {
    s.equalities += L.equalities;
    s.inequalities += L.inequalities;
    s.bounds += L.bounds;
  }
  return s;
}

/// World wrench [f; n] (moment about the sole origin) of a support from its 7 variables [λ (4); μ (3)]:
/// f = R G λ with the 4 cone edges (μ cos θ, μ sin θ, 1)/√(1+μ²), θ = 225°, 315°, 45°, 135°; n = R μ.
Eigen::Matrix<double, 6, 1> worldWrench(const Eigen::Matrix3d& R, const Eigen::Ref<const Eigen::VectorXd>& w,
                                        double mu) {
  Eigen::Vector3d f_local = Eigen::Vector3d::Zero();
  const double deg = M_PI / 180.0, angles[4] = {225 * deg, 315 * deg, 45 * deg, 135 * deg};
  for (int k = 0; k < 4; ++k)
    f_local += w(k) * Eigen::Vector3d(mu * std::cos(angles[k]), mu * std::sin(angles[k]), 1.0) / std::sqrt(1 + mu * mu);
  Eigen::Matrix<double, 6, 1> out;
  out << R * f_local, R * w.segment<3>(4);
  return out;
}

/// Checks one solved cycle: eq. 2 (base rows of eq. 1), eq. 8 and the torques through forward dynamics.
void checkPhysics(const sc::Controller& c, const sc::RobotState& s) {
  const auto& robot = c.component<sc::RobotModel>("robot");
  const auto& ss = c.component<stride::plugins::SupportState>("schedule");
  const stride::Model& m = robot.model();
  const stride::Data& d = robot.data();
  const Eigen::VectorXd qdd = c.value("qdd"), wrench = c.value("wrench"), tau = c.output("contacts.tau");
  ASSERT_EQ(tau.size(), m.nj);
  Eigen::VectorXd contact = Eigen::VectorXd::Zero(m.nv);
  int k = 0;
  for (int i = 0; i < ss.surfaceCount(); ++i) {
    if (!ss.inSupport(i)) continue;
    const auto f = m.frameId(ss.surface(i).frame);
    const Eigen::Matrix<double, 6, 1> w = worldWrench(d.frame_rotation[f], wrench.segment(7 * k, 7), 0.3);
    contact += d.frame_jacobian[f].transpose() * w;
    // eq. 8: the support sole does not accelerate.
    const Eigen::Matrix<double, 6, 1> a = d.frame_jacobian[f] * qdd + d.frame_bias[f];
    EXPECT_LT(a.norm(), 1e-8) << ss.surface(i).name;
    EXPECT_GT(w(2), 0.0) << "the support pushes";
    ++k;
  }
  ASSERT_EQ(wrench.size(), 7 * k);
  // eq. 2: H₂ q̈ + h₂ = J_{c,2}ᵀ f (the 6 unactuated rows of eq. 1).
  const Eigen::VectorXd residual = d.H * qdd + d.h - contact;
  EXPECT_LT(residual.head<6>().norm(), 1e-8);
  // The torques reproduce q̈ through forward dynamics: q̈ = FD(q, v, [0; τ] + J_cᵀ f).
  Eigen::VectorXd generalized = contact;
  generalized.tail(m.nj) += tau;
  stride::Data fd(m);
  const Eigen::VectorXd qdd_fd = stride::forwardDynamics(m, fd, s.q, s.v, generalized);
  EXPECT_LT((qdd_fd - qdd).norm(), 1e-7 * (1.0 + qdd.norm()));
}

void expectWalkingSizes(const Sizes& z, const char* phase) {
  std::printf("[ sizes    ] %s: n = %d, equalities = %d, general inequalities = %d, simple bounds = %d\n", phase, z.n,
              z.equalities, z.inequalities, z.bounds);
  // The paper: "between 80 and 90" variables, about 120 equalities and 80 inequalities at N = 16.
  EXPECT_GE(z.n, 80);
  EXPECT_LE(z.n, 95);
  EXPECT_GE(z.equalities, 100);
  EXPECT_LE(z.equalities, 160);
  EXPECT_GE(z.inequalities + z.bounds, 60);
  EXPECT_LE(z.inequalities + z.bounds, 140);
}

TEST(WalkingHierarchy, DoubleSupportSizesAndPhysics) {
  sc::Controller c(config("hrp2_walking.xml"));
  const sc::RobotState s = c.initialState();
  const auto& r = c.update(s, 0.0);
  ASSERT_EQ(r.status, sc::CycleStatus::Solved) << r.message;
  expectWalkingSizes(sizes(c), "double support (t = 0)");
  checkPhysics(c, s);
  EXPECT_LT(c.signal("capturability.residual").norm(), 1e-8);
}

TEST(WalkingHierarchy, SingleSupportSizesAndPhysics) {
  sc::Controller c(config("hrp2_walking.xml"));
  const sc::RobotState s = c.initialState();
  const auto& r = c.update(s, 0.25);  // right foot supports, the left swings (lift-off 0.2 s, touchdown 0.9 s)
  ASSERT_EQ(r.status, sc::CycleStatus::Solved) << r.message;
  const auto& ss = c.component<stride::plugins::SupportState>("schedule");
  ASSERT_EQ(ss.swingSurface(), 0);
  expectWalkingSizes(sizes(c), "single support (t = 0.25)");
  checkPhysics(c, s);
  EXPECT_LT(c.signal("swing_foot.residual").norm(), 1e-8);
}

TEST(WalkingHierarchy, ThreeLevelFileLoads) {
  sc::Controller c(config("hrp2_walking_3level.xml"));
  const sc::RobotState s = c.initialState();
  const auto& r = c.update(s, 0.25);
  ASSERT_EQ(r.status, sc::CycleStatus::Solved) << r.message;
  expectWalkingSizes(sizes(c), "3 levels, single support (t = 0.25)");
  checkPhysics(c, s);
}

}  // namespace
