// computeCycleTerms against the separate algorithms, the actuated/unactuated views, and frame accelerations.
#include <vector>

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
