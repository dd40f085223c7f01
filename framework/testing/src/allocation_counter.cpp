// The malloc-family interposer and the scoped counter, in one object file: a program that uses
// AllocationCounter links this object, and with it the interposer (under AddressSanitizer: its hooks).
#include "stride/testing/allocation_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstdlib>

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
void count() {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer the allocator is the sanitizer's, and a second malloc would bypass its checks:
// count through the hooks its runtime calls on every allocation instead (sanitizer/allocator_interface.h,
// not installed by Debian's GCC 12, hence the declaration).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void onMalloc(const volatile void*, std::size_t) { count(); }
void onFree(const volatile void*) {}
[[maybe_unused]] const int hooks_installed = __sanitizer_install_malloc_and_free_hooks(onMalloc, onFree);
}  // namespace
#else
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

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
  return *out ? 0 : ENOMEM;
}
void free(void* p) { __libc_free(p); }
}

#endif

namespace stride::testing {

AllocationCounter::AllocationCounter() {
  if (counting.load()) {
    std::fputs("stride::testing::AllocationCounter: a counter is already alive (counters do not nest)\n", stderr);
    std::abort();
  }
  allocations.store(0);
  counting.store(true);
}

AllocationCounter::~AllocationCounter() { counting.store(false); }

long AllocationCounter::count() const { return allocations.load(); }

}  // namespace stride::testing
