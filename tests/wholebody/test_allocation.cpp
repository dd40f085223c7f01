// Every term is allocation-free once the blocks exist: the library sources are compiled into this test with
// EIGEN_RUNTIME_NO_MALLOC, so any heap allocation by Eigen inside them aborts the test.
#include "support.hpp"

namespace stride::wholebody::test {
namespace {

struct NoMalloc {
  NoMalloc() { Eigen::internal::set_is_malloc_allowed(false); }
  ~NoMalloc() { Eigen::internal::set_is_malloc_allowed(true); }
};

TEST(Allocation, EveryTermRunsWithoutHeapAllocation) {
  const Model& model = hrp2();
  Data data(model);
  std::mt19937 rng(1);
  const State s = randomState(model, rng);
  const std::vector<FrameIndex> frames = cycleFrames(model);
  const std::vector<Contact> contacts = soles(model);
  computeCycleTerms(model, data, s.q, s.v, frames);
  const Eigen::VectorXd w = randomWrenches(rng, 2);
  const Eigen::VectorXd q_ref = Eigen::VectorXd::Zero(model.nj), kp = Eigen::VectorXd::Ones(model.nj);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Ones(3, 2);
  const Eigen::VectorXd c = Eigen::VectorXd::Ones(3);
  const std::vector<JointIndex> subset{0, 3, 7};
  const Eigen::VectorXd ones3 = Eigen::VectorXd::Ones(3);
  // A level-sized matrix the rows are written into, as a host does.
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(80, 100);
  Eigen::VectorXd lb = Eigen::VectorXd::Zero(80), ub = Eigen::VectorXd::Zero(80), tau(model.nj), gf(model.nv);
  const Eigen::Index nv = model.nv, nj = model.nj;
  const Eigen::VectorXd previous_tau = Eigen::VectorXd::Zero(nj);
  {
    NoMalloc guard;
    newtonEulerRows(model, data, contacts, A.block(0, 0, 6, nv), A.block(0, nv, 6, 14), lb.segment(0, 6));
    contactWrenchRows(contacts[0].parameters, A.block(6, nv, 6, 7), lb.segment(6, 6), ub.segment(6, 6));
    coneCoefficientBounds(lb.segment(12, 4), ub.segment(12, 4));
    torqueLimitRows(model, data, contacts, A.block(16, 0, nj, nv), A.block(16, nv, nj, 14), lb.segment(16, nj),
                    ub.segment(16, nj));
    contactMaintenanceRows(model, data, contacts[1].frame, A.block(46, 0, 6, nv), lb.segment(46, 6));
    comCouplingRows(model, data, A.block(52, 0, 2, nv), A.block(52, nv + 14, 2, 2), lb.segment(52, 2));
    comHeightRow(model, data, s.v, ComHeightReference{}, A.block(54, 0, 1, nv), lb.segment(54, 1));
    framePositionTaskRows(model, data, frames[2], s.v, PositionReference{}, PositionGains{25, 10, 0.5, 10},
                          A.block(55, 0, 3, nv), lb.segment(55, 3));
    frameOrientationTaskRows(model, data, frames[3], s.v, OrientationReference{}, A.block(58, 0, 3, nv),
                             lb.segment(58, 3));
    swingFootCouplingRows(model, data, frames[0], B, c, A.block(61, 0, 3, nv), A.block(61, nv + 16, 3, 2),
                          lb.segment(61, 3));
    jointPDRows(model, subset, s.q, s.v, ones3, ones3, ones3, A.block(64, 0, 3, nv), lb.segment(64, 3));
    jointAccelerationBounds(model, s.q, s.v, JointLimitParameters{0.1, 50.0}, lb.segment(0, nj), ub.segment(0, nj));
    jointTorques(model, data, contacts, s.a, w, tau);
    guardTorques(model, previous_tau, TorqueGuardParameters{.max_rate = 100.0}, 0.005, tau);
    contactGeneralizedForce(model, data, contacts, w, gf);
  }
  Eigen::MatrixXd Ajp(nj, nv);
  Eigen::VectorXd bjp(nj);
  {
    NoMalloc guard;
    jointPDRows(model, s.q, s.v, q_ref, kp, kp, Ajp, bjp);
  }
  EXPECT_TRUE(tau.allFinite());
  EXPECT_TRUE(A.allFinite());
}

}  // namespace
}  // namespace stride::wholebody::test
