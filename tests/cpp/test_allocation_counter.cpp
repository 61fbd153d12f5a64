// The allocation counter of the real-time tests sees every allocator it claims to
// (allocation_counter.hpp): each one called once under a counter moves it by exactly one, an
// Eigen dynamic temporary (which allocates with std::malloc, not operator new) is seen, and
// work that allocates nothing counts nothing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>  // memalign, valloc, pvalloc
#endif

#include <Eigen/Core>

#include "allocation_counter.hpp"

namespace {

using vofleet_test::CountAllocations;

// Keeps the compiler from removing an allocation whose block is never used (it may drop a
// malloc and free pair, or a new and delete pair, altogether).
void escape(void* block) { asm volatile("" : : "g"(block) : "memory"); }

// How many allocations the counter saw while `allocate` ran (the block is released after).
template <class Allocate, class Release>
long allocations_of(Allocate allocate, Release release) {
  void* block = nullptr;
  long seen = 0;
  {
    CountAllocations counter;
    block = allocate();
    escape(block);
    seen = counter.count();
  }
  EXPECT_NE(block, nullptr);
  release(block);
  return seen;
}

void c_free(void* block) { std::free(block); }

TEST(AllocationCounter, SeesEachCAllocatorOnce) {
  VOFLEET_REQUIRE_ALLOCATION_COUNTING();
  EXPECT_EQ(allocations_of([] { return std::malloc(100); }, c_free), 1) << "malloc";
  EXPECT_EQ(allocations_of([] { return std::calloc(10, 10); }, c_free), 1) << "calloc";
  EXPECT_EQ(allocations_of([] { return std::realloc(nullptr, 100); }, c_free), 1) << "realloc of nothing";
  void* small = std::malloc(8);
  escape(small);
  EXPECT_EQ(allocations_of([&] { return std::realloc(small, 4096); }, c_free), 1) << "realloc that grows";
  EXPECT_EQ(allocations_of([] { return std::aligned_alloc(64, 128); }, c_free), 1) << "aligned_alloc";
  EXPECT_EQ(allocations_of(
                [] {
                  void* block = nullptr;
                  return posix_memalign(&block, 64, 100) == 0 ? block : nullptr;
                },
                c_free),
            1)
      << "posix_memalign";
#if defined(__GLIBC__)
  EXPECT_EQ(allocations_of([] { return memalign(64, 100); }, c_free), 1) << "memalign";
  EXPECT_EQ(allocations_of([] { return valloc(100); }, c_free), 1) << "valloc";
  EXPECT_EQ(allocations_of([] { return pvalloc(100); }, c_free), 1) << "pvalloc";
#endif
}

struct alignas(64) Wide {
  double lanes[8];
};

TEST(AllocationCounter, SeesEachOperatorNewOnce) {
  VOFLEET_REQUIRE_ALLOCATION_COUNTING();
  const std::align_val_t a64{64};
  EXPECT_EQ(allocations_of([] { return ::operator new(100); }, [](void* p) { ::operator delete(p); }), 1);
  EXPECT_EQ(allocations_of([] { return ::operator new[](100); }, [](void* p) { ::operator delete[](p); }), 1);
  EXPECT_EQ(allocations_of([] { return ::operator new(100, std::nothrow); }, [](void* p) { ::operator delete(p); }), 1);
  EXPECT_EQ(allocations_of([] { return ::operator new[](100, std::nothrow); }, [](void* p) { ::operator delete[](p); }),
            1);
  EXPECT_EQ(allocations_of([&] { return ::operator new(100, a64); }, [&](void* p) { ::operator delete(p, a64); }), 1);
  EXPECT_EQ(allocations_of([&] { return ::operator new[](100, a64); }, [&](void* p) { ::operator delete[](p, a64); }),
            1);
  EXPECT_EQ(allocations_of([&] { return ::operator new(100, a64, std::nothrow); },
                           [&](void* p) { ::operator delete(p, a64); }),
            1);
  EXPECT_EQ(allocations_of([&] { return ::operator new[](100, a64, std::nothrow); },
                           [&](void* p) { ::operator delete[](p, a64); }),
            1);
  // New expressions: a plain object, an array, and an over-aligned type (aligned new).
  EXPECT_EQ(allocations_of([] { return static_cast<void*>(new int(7)); }, [](void* p) { delete static_cast<int*>(p); }),
            1);
  EXPECT_EQ(allocations_of([] { return static_cast<void*>(new double[50]); },
                           [](void* p) { delete[] static_cast<double*>(p); }),
            1);
  EXPECT_EQ(allocations_of([] { return static_cast<void*>(new Wide{}); }, [](void* p) { delete static_cast<Wide*>(p); }),
            1);
}

TEST(AllocationCounter, SeesAnEigenDynamicTemporaryAndAGrowingVector) {
  VOFLEET_REQUIRE_ALLOCATION_COUNTING();
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(100);
  double sum = 0.0;
  long eigen = 0;
  {
    CountAllocations counter;
    const Eigen::VectorXd twice = 2.0 * ones;  // a dynamic temporary: one std::malloc
    escape(const_cast<double*>(twice.data()));
    sum = twice.sum();
    eigen = counter.count();
  }
  EXPECT_EQ(eigen, 1) << "an Eigen::VectorXd of size 100";
  EXPECT_EQ(sum, 200.0);
  long vector = 0;
  {
    CountAllocations counter;
    std::vector<int> grows;
    for (int k = 0; k < 100; ++k) grows.push_back(k);
    escape(grows.data());
    vector = counter.count();
  }
  EXPECT_GT(vector, 1) << "a vector that grows reallocates";
}

TEST(AllocationCounter, CountsNothingWhenNothingIsAllocated) {
  VOFLEET_REQUIRE_ALLOCATION_COUNTING();
  Eigen::Vector2d p(1.0, 2.0);
  std::vector<double> kept(100, 1.0);
  long seen = 0;
  {
    CountAllocations counter;
    for (int k = 0; k < 1000; ++k) {
      p = Eigen::Matrix2d::Identity() * p + Eigen::Vector2d(0.5, -0.5);  // fixed size: no heap
      kept[static_cast<std::size_t>(k % 100)] += p.x();
    }
    escape(kept.data());
    seen = counter.count();
  }
  EXPECT_EQ(seen, 0);
  EXPECT_EQ(p.x(), 501.0);
}

}  // namespace
