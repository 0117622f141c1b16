#pragma once
// The counters of tests/support/counting_new.hpp, for tests in a binary
// that includes that header in one of its files.
#include <atomic>

namespace dtec::test {
extern std::atomic<bool> g_count_allocations;
extern std::atomic<long> g_allocations;

/// Counts allocations between construction and count().
class CountAllocations {
public:
  CountAllocations() {
    g_allocations = 0;
    g_count_allocations = true;
  }
  ~CountAllocations() { g_count_allocations = false; }
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  long count() const { return g_allocations.load(); }
};
}  // namespace dtec::test
