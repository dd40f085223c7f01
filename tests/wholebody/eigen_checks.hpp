#pragma once
// Forced-included into the allocation test: turns Eigen's assertions (and with EIGEN_RUNTIME_NO_MALLOC its
// "heap allocation is forbidden" check) into a hard failure even in Release builds, where assert() is compiled out.
#include <cstdio>
#include <cstdlib>

#define eigen_assert(x)                                                                         \
  do {                                                                                          \
    if (!(x)) {                                                                                 \
      std::fprintf(stderr, "Eigen check failed: %s (%s:%d)\n", #x, __FILE__, __LINE__);         \
      std::abort();                                                                             \
    }                                                                                           \
  } while (false)
