#pragma once
/// \file
/// Counts heap allocations of the whole test program while an AllocationCounter is alive.
///
/// Linking stride_testing interposes malloc, calloc, realloc, memalign, aligned_alloc and
/// posix_memalign (forwarding to glibc's __libc_* functions), so every allocation is seen: ours, operator
/// new (which calls malloc), Eigen's and those of third-party libraries (ODE, spdlog, ...). free is
/// forwarded and not counted. The interposer lives in the same object file as this class, so using the
/// class is what links it in.

namespace stride::testing {

/// Counts the malloc-family calls of every thread from construction to destruction.
///
/// Not nestable: at most one counter may be alive at a time (constructing a second one aborts the
/// program with a message). To count several separate stretches, use one counter per stretch and add up.
/// \code
///   stride::testing::AllocationCounter counter;
///   cycle();
///   EXPECT_EQ(counter.count(), 0);
/// \endcode
class AllocationCounter {
 public:
  /// Starts counting from zero.
  AllocationCounter();
  /// Stops counting.
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  /// Allocations seen since construction (count() itself does not allocate).
  long count() const;
};

}  // namespace stride::testing
