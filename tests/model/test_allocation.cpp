// No heap allocation once Data exists: every malloc-family call is counted while the algorithms run.
// The executable interposes malloc & co. (forwarding to glibc), which also catches operator new and Eigen.
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <vector>

#include "test_support.hpp"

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

namespace stride {
namespace {

TEST(Allocation, CounterSeesAllocations) {
  counting = true;
  allocations = 0;
  std::vector<double>* v = new std::vector<double>(100);
  Eigen::VectorXd x(50);
  counting = false;
  delete v;
  EXPECT_GE(allocations.load(), 3);  // the hook is live: new, vector storage, Eigen storage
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
  counting = true;
  allocations = 0;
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
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
}

}  // namespace
}  // namespace stride
