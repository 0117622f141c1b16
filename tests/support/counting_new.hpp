#pragma once
// Counting of every heap allocation. Include it in exactly one source file
// of a test binary; tests turn counting on around a hot path and assert
// zero. Eigen allocates with std::malloc, not operator new, so malloc is
// counted too:
// - without a sanitizer (glibc): malloc/calloc/realloc and the global
//   operator new are replaced by counting ones that forward to glibc's
//   (glibc lets the executable replace them);
// - under AddressSanitizer, which owns malloc and operator new: nothing is
//   replaced (ASan keeps checking new/delete pairs) and its allocator calls
//   a hook on every allocation, malloc and new alike.
// Either way the counter sees both, so no test needs to skip.
#include <atomic>
#include <cstdlib>
#include <new>

namespace dtec::test {
std::atomic<bool> g_count_allocations{false};
std::atomic<long> g_allocations{0};
inline void note_allocation() {
  if (g_count_allocations.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
}
}  // namespace dtec::test

#if defined(__SANITIZE_ADDRESS__)
#define DTEC_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
#define DTEC_TEST_SANITIZED 1
#endif
#endif

#if defined(DTEC_TEST_SANITIZED)
#include <sanitizer/allocator_interface.h>

namespace dtec::test {
inline void count_malloc_hook(const volatile void*, std::size_t) { note_allocation(); }
inline void ignore_free_hook(const volatile void*) {}
// Installed before main; the sanitizer takes both hooks or neither.
const int g_allocation_hooks =
    __sanitizer_install_malloc_and_free_hooks(count_malloc_hook, ignore_free_hook);
}  // namespace dtec::test
#define DTEC_TEST_COUNTS_MALLOC 1
#elif defined(__GLIBC__)
#define DTEC_TEST_COUNTS_MALLOC 1
#define DTEC_TEST_REPLACES_ALLOCATORS 1
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void __libc_free(void* pointer);
void* malloc(std::size_t size) noexcept {
  dtec::test::note_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  dtec::test::note_allocation();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) noexcept {
  dtec::test::note_allocation();
  return __libc_realloc(pointer, size);
}
void free(void* pointer) noexcept { __libc_free(pointer); }
}
#else
#error "counting_new.hpp counts malloc only on glibc or under a sanitizer's allocator hooks"
#endif

#if defined(DTEC_TEST_REPLACES_ALLOCATORS)
namespace dtec::test {
inline void* counted_new(std::size_t n) {
  note_allocation();
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
inline void* counted_aligned_new(std::size_t n, std::align_val_t align) {
  note_allocation();
  const auto a = static_cast<std::size_t>(align);
  // aligned_alloc wants a positive size that is a multiple of the alignment.
  const std::size_t rounded = n == 0 ? a : (n + a - 1) / a * a;
  if (void* p = std::aligned_alloc(a, rounded)) return p;
  throw std::bad_alloc();
}
}  // namespace dtec::test

void* operator new(std::size_t n) { return dtec::test::counted_new(n); }
void* operator new[](std::size_t n) { return dtec::test::counted_new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return dtec::test::counted_new(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return dtec::test::counted_new(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t n, std::align_val_t a) { return dtec::test::counted_aligned_new(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) {
  return dtec::test::counted_aligned_new(n, a);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#endif  // DTEC_TEST_REPLACES_ALLOCATORS
