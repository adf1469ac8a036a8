#pragma once
// Counts the global operator new calls of a test binary, for tests that check that a hot path
// does not allocate. A binary that uses it defines the counter and the replacement functions once,
// in one of its test files, with GNP_DEFINE_ALLOCATION_COUNTER() at namespace scope.
//
// Under AddressSanitizer or ThreadSanitizer the sanitizer owns operator new (and reports a
// replacement's free of memory its own nothrow or array forms gave out as a mismatch), so there
// nothing is replaced, `allocation_counting` is false and the tests that count skip, saying so;
// the release build runs them.

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define GNP_SANITIZED_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define GNP_SANITIZED_ALLOCATOR 1
#endif
#endif

namespace gnp::test_support {

#ifdef GNP_SANITIZED_ALLOCATOR
inline constexpr bool allocation_counting = false;
#else
inline constexpr bool allocation_counting = true;
#endif

std::atomic<std::size_t>& allocations();

}  // namespace gnp::test_support

#ifdef GNP_SANITIZED_ALLOCATOR
#define GNP_DEFINE_ALLOCATION_COUNTER()                        \
  std::atomic<std::size_t>& gnp::test_support::allocations() { \
    static std::atomic<std::size_t> n{0};                      \
    return n;                                                  \
  }
#else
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
#endif
