// ODE against our own dynamics (stride::Model): in zero gravity, without contacts, one dWorldStep of
// semi-implicit Euler gives (v⁺ − v)/h = H⁻¹(τ − h(q, v)) + O(h).

#include "sim_test_support.hpp"

#include <stride/model/dynamics.hpp>
#include <stride/model/urdf.hpp>
#include <stride/sim/ode_world.hpp>

#include <gtest/gtest.h>

namespace stride::sim {
namespace {

/// Our generalized coordinates in the model's joint order from those of the ODE world (mapped by name).
struct JointMap {
  std::vector<int> model_of_ode;  // model joint index of each ODE joint
  JointMap(const Model& model, const OdeWorld& world) {
    for (const std::string& name : world.jointNames()) model_of_ode.push_back(model.jointIndex(name));
  }
  Eigen::VectorXd toModel(const Eigen::VectorXd& x, int base) const {
    Eigen::VectorXd out = x;
    for (std::size_t i = 0; i < model_of_ode.size(); ++i) out[base + model_of_ode[i]] = x[base + static_cast<int>(i)];
    return out;
  }
};

struct Sample {
  Eigen::VectorXd q, v, tau;  // ODE joint order; tau has nj entries
};

/// Steps the weightless, contact-free world from s for t_compare seconds with step h, then returns
/// ‖(v⁺ − v)/h − H⁻¹(τ − h(q, v))‖∞ / ‖H⁻¹(τ − h)‖∞ over the next step, (q, v) read from ODE.
double relativeError(const std::string& urdf, const Sample& s, double h, double cfm, double t_compare) {
  OdeSettings settings;
  settings.gravity.setZero();
  settings.ground = false;
  settings.time_step = h;
  settings.cfm = cfm;
  OdeWorld world = OdeWorld::fromUrdfFile(urdf, settings);
  Model model = loadUrdf(urdf);
  model.gravity.setZero();
  Data data(model);
  const JointMap map(model, world);

  world.setState(s.q, s.v);
  world.applyTorques(s.tau);
  const long warm_up = std::lround(t_compare / h);
  for (long k = 0; k < warm_up; ++k) world.step();
  Eigen::VectorXd q0(world.nq()), v0(world.nv()), q1(world.nq()), v1(world.nv());
  world.getState(q0, v0);
  world.step();
  world.getState(q1, v1);
  const Eigen::VectorXd a_ode = map.toModel((v1 - v0) / h, 6);

  Eigen::VectorXd tau_full = Eigen::VectorXd::Zero(6 + model.nj);
  tau_full.tail(model.nj) = s.tau;
  tau_full = map.toModel(tau_full, 6);
  const Eigen::VectorXd a_model = forwardDynamics(model, data, map.toModel(q0, 7), map.toModel(v0, 6), tau_full);
  return (a_ode - a_model).cwiseAbs().maxCoeff() / a_model.cwiseAbs().maxCoeff();
}

/// A state near `nominal` (joints ± 0.3 rad, random orientation), velocities in [−speed, speed], and torques
/// τ_j = 5 u H_jj (u ∈ [−1, 1]) that give every joint an acceleration of a few rad/s², wrists included.
Sample randomSample(const std::string& urdf, std::uint32_t seed, double speed) {
  const Model model = loadUrdf(urdf);
  Data data(model);
  const OdeWorld world = OdeWorld::fromUrdfFile(urdf);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Sample s;
  test::randomState(rng, world.nj(), s.q, s.v);
  if (test::hrp2Available() && urdf == test::hrp2Urdf()) {
    const Eigen::Vector4d quat = s.q.segment<4>(3);
    s.q = test::hrp2HalfSitting(world.jointNames());
    s.q.segment<4>(3) = quat;
    for (int i = 0; i < world.nj(); ++i) s.q[7 + i] += 0.3 * u(rng);
  }
  s.v *= speed;
  const JointMap map(model, world);
  crba(model, data, map.toModel(s.q, 7));
  s.tau.resize(world.nj());
  for (int i = 0; i < world.nj(); ++i) {
    const int j = 6 + map.model_of_ode[static_cast<std::size_t>(i)];
    s.tau[i] = 5.0 * u(rng) * data.H(j, j);
  }
  return s;
}

std::string robotUrdf() { return test::hrp2Available() ? test::hrp2Urdf() : test::dataFile("tree.urdf"); }

TEST(OdeVersusModel, SameJointOrderAndMassesAsTheModel) {
  // Both walk the URDF depth first in urdfdom's child order, so the coordinates need no permutation
  // (the other tests map by name all the same).
  for (const std::string& urdf : {test::dataFile("tree.urdf"), robotUrdf()}) {
    const Model model = loadUrdf(urdf);
    const OdeWorld world = OdeWorld::fromUrdfFile(urdf);
    ASSERT_EQ(world.nj(), model.nj) << urdf;
    for (int j = 0; j < model.nj; ++j) EXPECT_EQ(world.jointNames()[static_cast<std::size_t>(j)], model.joints[static_cast<std::size_t>(j)].name) << urdf;
    EXPECT_NEAR(world.totalMass(), totalMass(model), 1e-12) << urdf;
  }
}

TEST(OdeVersusModel, ZeroGravityAccelerationFromRest) {
  // v = 0: no velocity terms, so with hard joints (CFM = 0) only the round-off of the LCP solve remains,
  // amplified by the conditioning of the system (1e-4 kg·m² wrists on a 58 kg robot): measured 3.5e-10,
  // 2.5e-9, 4.9e-9 relative on HRP-2 (3 seeds). Tolerance 2e-8.
  const std::string urdf = robotUrdf();
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    const Sample s = randomSample(urdf, seed, 0.0);
    const double e = relativeError(urdf, s, 1e-4, 0.0, 0.0);
    EXPECT_LT(e, 2e-8) << "seed " << seed;
    std::printf("from rest, seed %u: relative error %.2e\n", seed, e);
  }
}

TEST(OdeVersusModel, ZeroGravityFreeFlightWithTorquesIsFirstOrderInH) {
  // Moving (|v| ≤ 1 per coordinate), torques as in randomSample, default settings. ODE enforces the joints
  // at velocity level, J v⁺ = −(ERP/h)·(position error), without the J̇v term: on the first step after
  // setState the centripetal part of the accelerations is missing (an O(1) error, 15% relative here,
  // whatever h). Stepping on, the position error builds up until the ERP correction supplies that term
  // (time constant h/ERP = 5 steps), after which the difference is the O(h) error of the method. So the
  // comparison is made 20 ms after setState. Measured on HRP-2 (3 seeds): 1.2e-3 … 2.8e-3 at h = 1e-3,
  // 1.7e-4 … 3.6e-4 at h = 1e-4 (one seed at h = 1e-5: 2.1e-5), i.e. 7-10× less per decade of h.
  // Asserted: ≤ 6e-4 at h = 1e-4 and a ratio ≥ 5 between h = 1e-3 and 1e-4. (With dBodySetGyroscopicMode off the error stays at 6e-3 for
  // every h: ODE then drops ω × Iω altogether.)
  const std::string urdf = robotUrdf();
  for (std::uint32_t seed : {4u, 5u, 6u}) {
    const Sample s = randomSample(urdf, seed, 1.0);
    const double e3 = relativeError(urdf, s, 1e-3, 1e-10, 0.02);
    const double e4 = relativeError(urdf, s, 1e-4, 1e-10, 0.02);
    std::printf("moving, seed %u: relative error %.2e (h = 1e-3), %.2e (h = 1e-4)\n", seed, e3, e4);
    EXPECT_LT(e4, 6e-4) << "seed " << seed;
    EXPECT_GT(e3 / e4, 5.0) << "seed " << seed << ": not first order in h";
  }
}

}  // namespace
}  // namespace stride::sim
