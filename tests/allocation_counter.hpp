#pragma once
// Counts the global operator new calls of a test binary, for tests that check that a hot path
// does not allocate. A binary that uses it defines the counter and the replacement functions once,
// in one of its test files, with GNP_DEFINE_ALLOCATION_COUNTER() at namespace scope.

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace gnp::test_support {

std::atomic<std::size_t>& allocations();

}  // namespace gnp::test_support

// Not inlined: GCC would see free() meet a pointer from operator new and warn of a mismatch.
#define GNP_DEFINE_ALLOCATION_COUNTER()                                       \
  std::atomic<std::size_t>& gnp::test_support::allocations() {                \
    static std::atomic<std::size_t> n{0};                                     \
    return n;                                                                 \
  }                                                                           \
  [[gnu::noinline]] void* operator new(std::size_t size) {                    \
    gnp::test_support::allocations().fetch_add(1, std::memory_order_relaxed); \
    if (void* p = std::malloc(size == 0 ? 1 : size)) return p;                \
    throw std::bad_alloc();                                                   \
  }                                                                           \
  [[gnu::noinline]] void operator delete(void* p) noexcept {                  \
    std::free(p);                                                             \
  }                                                                           \
  [[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept {     \
    std::free(p);                                                             \
  }
