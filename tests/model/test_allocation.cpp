// No heap allocation once Data exists: every malloc-family call is counted while the algorithms run.
// The program links the shared malloc-family interposer, which also catches operator new and Eigen.
#include <vector>

#include <stride/testing/allocation_counter.hpp>

#include "test_support.hpp"

namespace stride {
namespace {

TEST(Allocation, CounterSeesAllocations) {
  std::vector<double>* v = nullptr;
  Eigen::VectorXd x;
  long allocations = 0;
  {
    stride::testing::AllocationCounter counter;
    v = new std::vector<double>(100);
    x.resize(50);
    allocations = counter.count();
  }
  delete v;
  EXPECT_GE(allocations, 3);  // the hook is live: new, vector storage, Eigen storage
  x.setZero();
}

TEST(Allocation, AlgorithmsDoNotAllocateAfterDataConstruction) {
  const std::string path = test::hrp2Urdf().empty() ? test::dataFile("floating_tree.urdf") : test::hrp2Urdf();
  const Model model = loadUrdf(path);
  Data data(model);
  std::mt19937 rng(31);
  const Eigen::VectorXd q = randomConfiguration(model, rng);
  const Eigen::VectorXd v = test::randomVector(model.nv, rng, 1.0);
  const Eigen::VectorXd a = test::randomVector(model.nv, rng, 1.0);
  const Eigen::VectorXd tau = test::randomVector(model.nv, rng, 10.0);
  Eigen::VectorXd q_next(model.nq), dv(model.nv);
  Matrix6X J(6, model.nv);
  const std::vector<FrameIndex> frames{0, model.frameCount() - 1, model.frameCount() / 2};
  forwardDynamics(model, data, q, v, tau);  // warm-up (first use of every buffer)
  stride::testing::AllocationCounter counter;
  forwardKinematics(model, data, q);
  forwardKinematics(model, data, q, v);
  forwardKinematics(model, data, q, v, a);
  frameJacobian(model, data, frames[1], J);
  frameAccelerationBias(model, data, frames[1]);
  computeFrameJacobian(model, data, q, frames[2]);
  centerOfMass(model, data, q);
  jacobianCenterOfMass(model, data, q);
  centerOfMassAccelerationBias(model, data, q, v);
  crba(model, data, q);
  nonLinearEffects(model, data, q, v);
  rnea(model, data, q, v, a);
  computeCycleTerms(model, data, q, v, frames);
  forwardDynamics(model, data, q, v, tau);
  integrate(model, q, v, 0.001, q_next);
  difference(model, q, q_next, dv);
  frameVelocity(model, data, frames[0]);
  factorizeInertia(model, data);
  solveInertia(model, data, dv);
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
}  // namespace stride
