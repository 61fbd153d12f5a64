// Counts every heap allocation of the test executable while a CountAllocations is alive: the C
// allocators (malloc, calloc, realloc, aligned_alloc, posix_memalign, memalign, valloc, pvalloc),
// which Eigen and the C library use, and every form of operator new and new[] (plain, nothrow,
// aligned). allocation_counter.cpp defines them all, forwarding to glibc's own (__libc_malloc and
// friends), so the executable that links it replaces the allocators of the whole process.
//
// Under AddressSanitizer the sanitizer owns the allocators (defining malloc beside it breaks
// both), and off glibc there is nothing to forward to: there the counter is not built, and
// allocation_counting_unavailable() says why, so that the tests that need it skip.
#pragma once

#include <string>

namespace vofleet_test {

/// Empty when allocations are counted in this build, else why not.
std::string allocation_counting_unavailable();

/// Counts the allocations of every thread from construction to destruction (not nested).
class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  /// Calls to an allocator so far (every realloc counts, whatever it does with the block).
  long count() const;
};

}  // namespace vofleet_test

/// In a TEST: skips it, with the reason, where allocations cannot be counted.
#define VOFLEET_REQUIRE_ALLOCATION_COUNTING()                                        \
  do {                                                                              \
    const std::string why_not = ::vofleet_test::allocation_counting_unavailable();  \
    if (!why_not.empty()) GTEST_SKIP() << why_not;                                  \
  } while (false)
