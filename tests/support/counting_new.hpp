#pragma once
// Counting replacement of the global allocation functions. Include it in
// exactly one source file of a test binary; tests turn counting on around a
// hot path and assert zero.
#include <atomic>
#include <cstdlib>
#include <new>

namespace dtec::test {
std::atomic<bool> g_count_allocations{false};
std::atomic<long> g_allocations{0};
}  // namespace dtec::test

void* operator new(std::size_t n) {
  if (dtec::test::g_count_allocations.load(std::memory_order_relaxed)) {
    dtec::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return ::operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
