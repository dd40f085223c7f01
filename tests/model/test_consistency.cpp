// computeCycleTerms against the separate algorithms, the actuated/unactuated views, and frame accelerations.
#include <vector>

#include <Eigen/Cholesky>

#include "test_support.hpp"

namespace stride {
namespace {

std::vector<std::string> modelsUnderTest() {
  std::vector<std::string> paths{test::dataFile("floating_tree.urdf")};
  if (!test::hrp2Urdf().empty()) paths.push_back(test::hrp2Urdf());
  return paths;
}

TEST(CycleTerms, MatchTheSeparateAlgorithms) {
  for (const std::string& path : modelsUnderTest()) {
    SCOPED_TRACE(path);
    const Model model = loadUrdf(path);
    Data cycle(model), ref(model);
    std::vector<FrameIndex> frames;
    for (FrameIndex f = 0; f < model.frameCount(); f += 2) frames.push_back(f);
    std::mt19937 rng(21);
    for (int k = 0; k < 10; ++k) {
      const Eigen::VectorXd q = randomConfiguration(model, rng);
      const Eigen::VectorXd v = test::randomVector(model.nv, rng, 1.0);
      computeCycleTerms(model, cycle, q, v, frames);
      EXPECT_LT(test::relativeError(cycle.H, crba(model, ref, q)), 1e-14);
      EXPECT_LT(test::relativeError(cycle.h, nonLinearEffects(model, ref, q, v)), 1e-14);
      EXPECT_LT(test::relativeError(cycle.com_jacobian, jacobianCenterOfMass(model, ref, q)), 1e-14);
      EXPECT_LT(test::relativeError(cycle.com, ref.com), 1e-14);
      EXPECT_LT(test::relativeError(cycle.com_bias, centerOfMassAccelerationBias(model, ref, q, v)), 1e-12);
      forwardKinematics(model, ref, q, v);
      for (const FrameIndex f : frames) {
        Matrix6X J(6, model.nv);
        frameJacobian(model, ref, f, J);
        EXPECT_LT(test::relativeError(cycle.frame_jacobian[f], J), 1e-14);
        EXPECT_LT(test::relativeError(cycle.frame_bias[f], frameAccelerationBias(model, ref, f)), 1e-14);
      }
      // Actuated rows are the last nj, unactuated the first 6.
      EXPECT_EQ(actuatedInertiaRows(model, cycle).rows(), model.nj);
      EXPECT_EQ((actuatedInertiaRows(model, cycle) - cycle.H.bottomRows(model.nj)).norm(), 0.0);
      EXPECT_EQ((unactuatedInertiaRows(cycle) - cycle.H.topRows(6)).norm(), 0.0);
      EXPECT_EQ((actuatedBias(model, cycle) - cycle.h.tail(model.nj)).norm(), 0.0);
      EXPECT_EQ((unactuatedBias(cycle) - cycle.h.head(6)).norm(), 0.0);
    }
  }
}

// a_frame = J a + J̇q̇, with the frame acceleration from forwardKinematics(q, v, a) taken at the frame origin.
TEST(FrameAcceleration, IsJacobianTimesAccelerationPlusBias) {
  for (const std::string& path : modelsUnderTest()) {
    SCOPED_TRACE(path);
    const Model model = loadUrdf(path);
    Data data(model), withAcc(model);
    std::mt19937 rng(22);
    for (int k = 0; k < 10; ++k) {
      const Eigen::VectorXd q = randomConfiguration(model, rng);
      const Eigen::VectorXd v = test::randomVector(model.nv, rng, 1.0);
      const Eigen::VectorXd a = test::randomVector(model.nv, rng, 1.0);
      forwardKinematics(model, data, q, v);
      forwardKinematics(model, withAcc, q, v, a);
      for (FrameIndex f = 0; f < model.frameCount(); ++f) {
        Matrix6X J(6, model.nv);
        frameJacobian(model, data, f, J);
        const Vector6 expected = J * a + frameAccelerationBias(model, data, f);
        EXPECT_LT(test::relativeError(frameAccelerationBias(model, withAcc, f), expected), 1e-13);
      }
    }
  }
}

}  // namespace
}  // namespace stride

namespace stride {
namespace {

// At rest the root rows of h balance gravity: h₂ = [−M g; −(c − p) × M g] for every configuration.
TEST(StaticBalance, RootRowsOfGravityVector) {
  for (const std::string& path : modelsUnderTest()) {
    SCOPED_TRACE(path);
    const Model model = loadUrdf(path);
    Data data(model);
    std::mt19937 rng(23);
    const double M = totalMass(model);
    for (int k = 0; k < 10; ++k) {
      const Eigen::VectorXd q = randomConfiguration(model, rng);
      const Vector3 c = centerOfMass(model, data, q);
      nonLinearEffects(model, data, q, Eigen::VectorXd::Zero(model.nv));
      Vector6 expected;
      expected.head<3>() = -M * model.gravity;
      expected.tail<3>() = -(c - q.head<3>()).cross(M * model.gravity);
      EXPECT_LT(test::relativeError(unactuatedBias(data), expected), 1e-14);
    }
  }
}

TEST(Hrp2Model, TreeOrderAndNames) {
  if (test::hrp2Urdf().empty()) GTEST_SKIP() << "robots/hrp2/hrp2.urdf is not in the source tree";
  const Model model = loadUrdf(test::hrp2Urdf());
  EXPECT_EQ(model.nq, 37);
  EXPECT_EQ(model.nv, 36);
  EXPECT_NEAR(totalMass(model), 58.0, 1e-9);
  EXPECT_EQ(model.bodies[0].name, "BODY");
  // Depth first with urdfdom's child order: CHEST, HEAD, LARM, RARM, LLEG, RLEG.
  const std::vector<std::string> first{"CHEST_JOINT0", "CHEST_JOINT1", "HEAD_JOINT0", "HEAD_JOINT1", "LARM_JOINT0"};
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(model.joints[i].name, first[i]);
  EXPECT_EQ(model.joints.back().name, "RLEG_JOINT5");
  for (const Joint& j : model.joints) {
    EXPECT_EQ(j.type, JointType::Revolute) << j.name;
    EXPECT_GE(j.axis_index, 0) << j.name << ": HRP-2 axes are axis-aligned";
    std::string link = j.name;
    link.replace(link.find("JOINT"), 5, "LINK");
    EXPECT_EQ(model.bodies[j.child].name, link);
  }
  for (const char* frame : {"r_sole", "l_sole", "r_hand", "l_hand", "torso", "gaze", "imu"})
    EXPECT_FALSE(model.frames[model.frameId(frame)].is_body) << frame;
}

}  // namespace
}  // namespace stride

namespace stride {
namespace {

// The tree-sparse Lᵀ D L solve against Eigen's dense LDLT on the same H.
TEST(SparseFactorization, SolvesLikeDenseLdlt) {
  for (const std::string& path : modelsUnderTest()) {
    SCOPED_TRACE(path);
    const Model model = loadUrdf(path);
    Data data(model);
    std::mt19937 rng(24);
    for (int k = 0; k < 20; ++k) {
      const Eigen::VectorXd q = randomConfiguration(model, rng);
      const Eigen::VectorXd b = test::randomVector(model.nv, rng, 10.0);
      crba(model, data, q);
      factorizeInertia(model, data);
      Eigen::VectorXd x = b;
      solveInertia(model, data, x);
      const Eigen::VectorXd dense = data.H.ldlt().solve(b);
      EXPECT_LT(test::relativeError(x, dense), 1e-10);
      EXPECT_LT(test::relativeError(data.H * x, b), 1e-12);
    }
  }
}

}  // namespace
}  // namespace stride
