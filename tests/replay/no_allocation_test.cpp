// sample(), update_priorities() and add() must not touch the heap once the
// batch is sized (mlpack's sample() allocated on every call). This file
// replaces the global allocation functions of the whole test binary with
// counting versions (tests/support/counting_new.hpp).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "../support/allocation_counter.hpp"
#include "../support/counting_new.hpp"
#include "dtec/replay/replay_buffer.hpp"

namespace dtec::replay {
namespace {

using test::CountAllocations;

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
      c.importance_anneal_steps = 500;
      c.importance_exponent_final = 1.0;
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
