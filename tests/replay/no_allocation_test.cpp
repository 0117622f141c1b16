// sample(), update_priorities() and add() must not touch the heap once the
// batch is sized (mlpack's sample() allocated on every call). This file
// replaces the global operator new/delete of the whole test binary with a
// counting version; it counts only while g_counting is set.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "dtec/replay/replay_buffer.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* counted_malloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

void* counted_aligned(std::size_t size, std::align_val_t align) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  const auto a = static_cast<std::size_t>(align);
  // aligned_alloc wants a positive size that is a multiple of the alignment.
  const std::size_t rounded = size == 0 ? a : (size + a - 1) / a * a;
  if (void* p = std::aligned_alloc(a, rounded)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return counted_malloc(size); }
void* operator new[](std::size_t size) { return counted_malloc(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_malloc(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_malloc(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t align) { return counted_aligned(size, align); }
void* operator new[](std::size_t size, std::align_val_t align) {
  return counted_aligned(size, align);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace dtec::replay {
namespace {

class CountAllocations {
public:
  CountAllocations() {
    g_allocations.store(0);
    g_counting.store(true);
  }
  ~CountAllocations() { g_counting.store(false); }
  long count() const { return g_allocations.load(); }
};

void* volatile g_sink = nullptr;

TEST(NoAllocation, TheCounterSeesAllocations) {
  // Guards against a hook that never counts (the test below would pass
  // vacuously).
  long counted = 0;
  {
    CountAllocations scope;
    auto* v = new std::vector<float>(100);
    g_sink = v;
    delete v;
    counted = scope.count();
  }
  EXPECT_GE(counted, 2);
}

TEST(NoAllocation, SampleUpdateAndAddAfterWarmUp) {
  constexpr std::size_t kState = 24, kAction = 8, kBatch = 64;
  for (const auto kind : {ReplayKind::kUniform, ReplayKind::kPrioritized, ReplayKind::kFreshness}) {
    for (const bool stratified : {true, false}) {
      ReplayConfig c;
      c.kind = kind;
      c.capacity = 10000;
      c.stratified = stratified;
      c.beta2_anneal_steps = 500;
      c.beta2_final = 1.0;
      ReplayBuffer buffer(c, kState, kAction);
      std::vector<float> state(kState, 0.25f), action(kAction, -0.5f), next_state(kState, 0.75f);
      for (int k = 0; k < 12000; ++k) buffer.add(state, action, 1.0f, next_state, false);
      Rng rng(21);
      SampleBatch out;
      buffer.sample(kBatch, rng, out);  // sizes the batch once
      std::vector<float> td(kBatch);
      long allocations = 0;
      {
        CountAllocations scope;
        for (int step = 0; step < 1000; ++step) {
          buffer.sample(kBatch, rng, out);
          for (std::size_t b = 0; b < kBatch; ++b) td[b] = static_cast<float>(rng.normal());
          buffer.update_priorities(out.indices, td);
          state[0] = static_cast<float>(step);
          buffer.add(state, action, 0.5f, next_state, step % 7 == 0);
        }
        allocations = scope.count();
      }
      EXPECT_EQ(allocations, 0) << to_string(kind) << " stratified=" << stratified;
    }
  }
}

}  // namespace
}  // namespace dtec::replay
