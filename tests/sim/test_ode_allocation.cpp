// Once built and settled, stepping the HRP-2 world (state read, torques, step with 8 contacts) does not
// touch the heap: every malloc-family call is counted (the program links the shared interposer, forwarding
// to glibc), which covers ODE's own allocations as well as ours.

#include "sim_test_support.hpp"

#include <stride/sim/ode_world.hpp>

#include <stride/testing/allocation_counter.hpp>

#include <gtest/gtest.h>

#include <cstdlib>

namespace stride::sim {
namespace {

TEST(OdeAllocation, CounterSeesAllocations) {
  void* volatile p = nullptr;  // volatile: the compiler cannot elide the malloc/free pair
  long allocations = 0;
  {
    stride::testing::AllocationCounter counter;
    p = std::malloc(16);
    allocations = counter.count();
  }
  std::free(p);
  EXPECT_EQ(allocations, 1);
}

TEST(OdeAllocation, SteppingAStandingRobotDoesNotAllocate) {
  if (!test::hrp2Available()) GTEST_SKIP() << "no " << test::hrp2Urdf();
  OdeWorld w = OdeWorld::fromUrdfFile(test::hrp2Urdf());
  const Eigen::VectorXd q_ref = test::hrp2HalfSitting(w.jointNames());
  w.setState(q_ref, Eigen::VectorXd::Zero(w.nv()));
  const int nj = w.nj();
  Eigen::VectorXd q(w.nq()), v(w.nv()), tau(nj), kp(nj), kd(nj);
  for (int i = 0; i < nj; ++i) {
    const std::string& n = w.jointNames()[static_cast<std::size_t>(i)];
    const bool stiff = n.rfind("RLEG", 0) == 0 || n.rfind("LLEG", 0) == 0 || n.rfind("CHEST", 0) == 0;
    kp[i] = stiff ? 2000.0 : 20.0;
    kd[i] = stiff ? 40.0 : 0.05;
  }
  auto cycle = [&] {
    w.getState(q, v);
    tau = kp.cwiseProduct(q_ref.tail(nj) - q.tail(nj)) - kd.cwiseProduct(v.tail(nj));
    w.applyTorques(tau);
    w.step();
  };
  for (int k = 0; k < 200; ++k) cycle();  // contacts established, ODE's work areas sized
  long allocations = 0;
  {
    stride::testing::AllocationCounter counter;
    for (int k = 0; k < 300; ++k) cycle();
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(w.footContacts()[0].points + w.footContacts()[1].points, 8);
}

}  // namespace
}  // namespace stride::sim
