// Replay operations at capacities 10^4, 10^5, 10^6 (full buffers) for each
// variant, at the DTEC dimensions for K = 4 (state 57, action 16): insert
// (add), sample of a batch of 64, and the priority update of that batch.
// Prioritised kinds should grow as O(log M) (tree depth); the
// capacity-dependent part of the uniform kind is cache misses only.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>
#include <vector>

#include "dtec/replay/replay_buffer.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::replay {
namespace {

constexpr std::size_t kState = 57, kAction = 16, kBatch = 64;

struct Filled {
  ReplayBuffer buffer;
  Rng rng{5};
  std::vector<float> s = std::vector<float>(kState), a = std::vector<float>(kAction);
  SampleBatch batch;
  std::vector<float> td = std::vector<float>(kBatch);

  Filled(ReplayKind kind, std::size_t capacity) : buffer(config(kind, capacity), kState, kAction) {
    for (float& x : s) x = static_cast<float>(rng.uniform(-1, 1));
    for (float& x : a) x = static_cast<float>(rng.uniform(-1, 1));
    for (std::size_t i = 0; i < capacity; ++i) buffer.add(s, a, 1.0f, s, false);
    // Spread the priorities so that sampling walks the whole tree.
    for (int r = 0; r < 200; ++r) {
      buffer.sample(kBatch, rng, batch);
      for (float& d : td) d = static_cast<float>(rng.uniform(-2, 2));
      buffer.update_priorities(batch.indices, td);
    }
  }
  static ReplayConfig config(ReplayKind kind, std::size_t capacity) {
    ReplayConfig c;
    c.kind = kind;
    c.capacity = capacity;
    return c;
  }
};

void label(benchmark::State& state) {
  const auto kind = static_cast<ReplayKind>(state.range(0));
  state.SetLabel(std::string(to_string(kind)));
}

void BM_Replay_Insert(benchmark::State& state) {
  Filled f(static_cast<ReplayKind>(state.range(0)), static_cast<std::size_t>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(f.buffer.add(f.s, f.a, 1.0f, f.s, false));
  label(state);
}

void BM_Replay_Sample(benchmark::State& state) {
  Filled f(static_cast<ReplayKind>(state.range(0)), static_cast<std::size_t>(state.range(1)));
  for (auto _ : state) {
    f.buffer.sample(kBatch, f.rng, f.batch);
    benchmark::DoNotOptimize(f.batch.states.data());
  }
  label(state);
}

void BM_Replay_UpdatePriorities(benchmark::State& state) {
  Filled f(static_cast<ReplayKind>(state.range(0)), static_cast<std::size_t>(state.range(1)));
  // Fresh batches, drawn outside the timing, so that each update writes
  // slots spread over the tree (not the same 64 leaves, hot in cache).
  std::vector<SampleBatch> batches(64);
  for (SampleBatch& b : batches) f.buffer.sample(kBatch, f.rng, b);
  std::size_t i = 0;
  for (auto _ : state) {
    f.buffer.update_priorities(batches[i++ % batches.size()].indices, f.td);
  }
  label(state);
}

void replay_args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"replay", "M"});
  for (const ReplayKind k : {ReplayKind::kUniform, ReplayKind::kPrioritized, ReplayKind::kFreshness}) {
    for (const long m : {10'000L, 100'000L, 1'000'000L}) b->Args({static_cast<long>(k), m});
  }
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_Replay_Insert)->Apply(replay_args);
BENCHMARK(BM_Replay_Sample)->Apply(replay_args);
BENCHMARK(BM_Replay_UpdatePriorities)->Apply(replay_args);

}  // namespace
}  // namespace dtec::replay
