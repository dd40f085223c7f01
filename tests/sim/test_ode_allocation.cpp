// Once built and settled, stepping the HRP-2 world (state read, torques, step with 8 contacts) does not
// touch the heap: every malloc-family call is counted (the executable interposes them, forwarding to
// glibc), which covers ODE's own allocations as well as ours.

#include "sim_test_support.hpp"

#include <stride/sim/ode_world.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
void count() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  count();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t s) {
  count();
  return __libc_calloc(n, s);
}
void* realloc(void* p, std::size_t n) {
  count();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t a, std::size_t n) {
  count();
  return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  count();
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  count();
  *out = __libc_memalign(a, n);
  return *out ? 0 : 12;  // ENOMEM
}
void free(void* p) { __libc_free(p); }
}

namespace stride::sim {
namespace {

TEST(OdeAllocation, CounterSeesAllocations) {
  counting = true;
  allocations = 0;
  void* p = std::malloc(16);
  counting = false;
  std::free(p);
  EXPECT_EQ(allocations.load(), 1);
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
  counting = true;
  allocations = 0;
  for (int k = 0; k < 300; ++k) cycle();
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
  EXPECT_EQ(w.footContacts()[0].points + w.footContacts()[1].points, 8);
}

}  // namespace
}  // namespace stride::sim
