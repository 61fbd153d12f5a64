// The allocators of the test executable, counted (allocation_counter.hpp).
#include "allocation_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define VOFLEET_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VOFLEET_TEST_ASAN 1
#endif
#endif

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

namespace vofleet_test {

CountAllocations::CountAllocations() {
  g_allocations.store(0);
  g_counting.store(true);
}
CountAllocations::~CountAllocations() { g_counting.store(false); }
long CountAllocations::count() const { return g_allocations.load(); }

#if defined(VOFLEET_TEST_ASAN)
std::string allocation_counting_unavailable() {
  return "AddressSanitizer replaces the allocators, so this build does not count allocations "
         "(the normal build does)";
}
#elif !defined(__GLIBC__)
std::string allocation_counting_unavailable() {
  return "allocations are counted on glibc only (the counter forwards to __libc_malloc)";
}
#else
std::string allocation_counting_unavailable() { return {}; }
#endif

}  // namespace vofleet_test

#if !defined(VOFLEET_TEST_ASAN) && defined(__GLIBC__)

// glibc's own allocators, which its malloc, free, ... are (documented for replacing malloc).
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* block, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void* __libc_valloc(std::size_t size);
void* __libc_pvalloc(std::size_t size);
void __libc_free(void* block);
}

namespace {

inline void count_one() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}

bool valid_alignment(std::size_t alignment) {
  return alignment != 0 && (alignment & (alignment - 1)) == 0 && alignment % sizeof(void*) == 0;
}

void* new_block(std::size_t size) {
  count_one();
  return __libc_malloc(size == 0 ? 1 : size);
}

void* new_aligned_block(std::size_t size, std::align_val_t alignment) {
  count_one();
  return __libc_memalign(static_cast<std::size_t>(alignment), size == 0 ? 1 : size);
}

}  // namespace

// The C allocators. free is replaced too, as glibc asks of a replacement, though it forwards
// unchanged: every block here comes from glibc's heap.
extern "C" {
void* malloc(std::size_t size) noexcept {
  count_one();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  count_one();
  return __libc_calloc(count, size);
}
void* realloc(void* block, std::size_t size) noexcept {
  count_one();
  return __libc_realloc(block, size);
}
void free(void* block) noexcept { __libc_free(block); }
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count_one();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count_one();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  count_one();
  if (!valid_alignment(alignment)) return EINVAL;
  void* block = __libc_memalign(alignment, size);
  if (block == nullptr) return ENOMEM;
  *out = block;
  return 0;
}
void* valloc(std::size_t size) noexcept {
  count_one();
  return __libc_valloc(size);
}
void* pvalloc(std::size_t size) noexcept {
  count_one();
  return __libc_pvalloc(size);
}
}

// Every replaceable operator new and new[], counted once each (they call glibc directly, not the
// counted malloc above), and the operator deletes that go with them.
void* operator new(std::size_t size) {
  if (void* block = new_block(size)) return block;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* block = new_block(size)) return block;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return new_block(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return new_block(size); }
void* operator new(std::size_t size, std::align_val_t alignment) {
  if (void* block = new_aligned_block(size, alignment)) return block;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  if (void* block = new_aligned_block(size, alignment)) return block;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return new_aligned_block(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return new_aligned_block(size, alignment);
}
void operator delete(void* block) noexcept { __libc_free(block); }
void operator delete[](void* block) noexcept { __libc_free(block); }
void operator delete(void* block, std::size_t) noexcept { __libc_free(block); }
void operator delete[](void* block, std::size_t) noexcept { __libc_free(block); }
void operator delete(void* block, const std::nothrow_t&) noexcept { __libc_free(block); }
void operator delete[](void* block, const std::nothrow_t&) noexcept { __libc_free(block); }
void operator delete(void* block, std::align_val_t) noexcept { __libc_free(block); }
void operator delete[](void* block, std::align_val_t) noexcept { __libc_free(block); }
void operator delete(void* block, std::size_t, std::align_val_t) noexcept { __libc_free(block); }
void operator delete[](void* block, std::size_t, std::align_val_t) noexcept { __libc_free(block); }
void operator delete(void* block, std::align_val_t, const std::nothrow_t&) noexcept { __libc_free(block); }
void operator delete[](void* block, std::align_val_t, const std::nothrow_t&) noexcept { __libc_free(block); }

#endif
