#pragma once
// The counters of tests/support/counting_new.hpp, for tests in a binary
// that includes that header in one of its files.
#include <atomic>

namespace dtec::test {
extern std::atomic<bool> g_count_allocations;
extern std::atomic<long> g_allocations;
}  // namespace dtec::test
