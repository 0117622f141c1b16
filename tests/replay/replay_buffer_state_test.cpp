// The replay buffer's state: the same seed draws the same samples, and a
// saved buffer loads back to draw identically, or is refused whole.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dtec/replay/replay_buffer.hpp"
#include "replay_test_util.hpp"

namespace dtec::replay {
namespace {

using testing::add_numbered;
using testing::config_of;
using testing::kActionDim;
using testing::kStateDim;
TEST(ReplayBuffer, SameSeedSameSamples) {
  for (const auto kind : {ReplayKind::kUniform, ReplayKind::kPrioritized, ReplayKind::kFreshness}) {
    auto run = [kind](std::uint64_t seed) {
      ReplayBuffer buffer(config_of(kind, 64), kStateDim, kActionDim);
      for (int k = 0; k < 100; ++k) add_numbered(buffer, k);
      Rng rng(seed, static_cast<std::uint64_t>(RngStream::kReplay));
      SampleBatch out;
      std::vector<std::uint32_t> drawn;
      for (int call = 0; call < 50; ++call) {
        buffer.sample(16, rng, out);
        drawn.insert(drawn.end(), out.indices.begin(), out.indices.end());
        std::vector<float> td(16);
        for (std::size_t b = 0; b < 16; ++b) td[b] = static_cast<float>(rng.normal());
        buffer.update_priorities(out.indices, td);
      }
      return drawn;
    };
    EXPECT_EQ(run(42), run(42));
    EXPECT_NE(run(42), run(43));
  }
}

std::string saved(const ReplayBuffer& buffer) {
  std::ostringstream os(std::ios::binary);
  buffer.save(os);
  return os.str();
}

TEST(ReplayBuffer, ACopyHoldsTheRowsWrittenAndDrawsAlike) {
  // The rows not yet written are never touched (nor copied); those written are.
  ReplayBuffer buffer(config_of(ReplayKind::kFreshness, 64), kStateDim, kActionDim);
  for (int k = 0; k < 5; ++k) add_numbered(buffer, k);
  ReplayBuffer copy = buffer;
  ASSERT_EQ(copy.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(copy.store().state(i)[0], static_cast<float>(i));
    EXPECT_EQ(copy.store().reward(i), buffer.store().reward(i));
  }
  EXPECT_EQ(saved(copy), saved(buffer));
  ReplayBuffer assigned(config_of(ReplayKind::kFreshness, 64), kStateDim, kActionDim);
  assigned = copy;
  add_numbered(copy, 5);  // the copies are independent
  EXPECT_EQ(saved(assigned), saved(buffer));
  EXPECT_NE(saved(copy), saved(buffer));
}

void expect_same_batches(const SampleBatch& a, const SampleBatch& b) {
  EXPECT_EQ(a.indices, b.indices);
  EXPECT_EQ(a.weights, b.weights);
  EXPECT_EQ(a.states, b.states);
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.next_states, b.next_states);
  EXPECT_EQ(a.terminated, b.terminated);
}

TEST(ReplayBuffer, SaveLoadRoundTripGivesIdenticalSamples) {
  for (const auto kind : {ReplayKind::kUniform, ReplayKind::kPrioritized, ReplayKind::kFreshness}) {
    for (const int added : {30, 130}) {  // partly filled, and wrapped
      ReplayConfig c = config_of(kind, 50);
      c.importance_anneal_steps = 100;
      c.importance_exponent_final = 1.0;
      ReplayBuffer original(c, kStateDim, kActionDim);
      Rng rng(14);
      SampleBatch out;
      for (int k = 0; k < added; ++k) {
        add_numbered(original, k);
        original.sample(8, rng, out);
        std::vector<float> td(8);
        for (auto& x : td) x = static_cast<float>(rng.normal());
        original.update_priorities(out.indices, td);
      }
      const std::string bytes = saved(original);
      ReplayBuffer restored(c, kStateDim, kActionDim);
      std::istringstream is(bytes, std::ios::binary);
      restored.load(is);
      EXPECT_EQ(saved(restored), bytes);
      EXPECT_EQ(restored.size(), original.size());
      EXPECT_EQ(restored.store().next_slot(), original.store().next_slot());
      EXPECT_EQ(restored.sample_calls(), original.sample_calls());
      EXPECT_EQ(restored.max_priority(), original.max_priority());
      Rng r1(99), r2(99);
      SampleBatch a, b;
      for (int call = 0; call < 5; ++call) {
        original.sample(32, r1, a);
        restored.sample(32, r2, b);
        expect_same_batches(a, b);
        std::vector<float> td(32);
        for (auto& x : td) x = static_cast<float>(r1.normal());
        original.update_priorities(a.indices, td);
        restored.update_priorities(b.indices, td);
        r2.set_state(r1.state());
        add_numbered(original, 1000 + call);
        add_numbered(restored, 1000 + call);
      }
      EXPECT_EQ(saved(restored), saved(original));
    }
  }
}

TEST(ReplayBuffer, LoadRejectsMismatchesAndLeavesTheBufferUnchanged) {
  ReplayConfig c = config_of(ReplayKind::kFreshness, 16);
  ReplayBuffer source(c, kStateDim, kActionDim);
  for (int k = 0; k < 10; ++k) add_numbered(source, k);
  const std::string bytes = saved(source);

  auto expect_rejected = [&](ReplayBuffer& target, const std::string& data, const char* what) {
    const std::string before = saved(target);
    std::istringstream is(data, std::ios::binary);
    EXPECT_THROW(target.load(is), std::runtime_error) << what;
    EXPECT_EQ(saved(target), before) << what;
  };
  ReplayBuffer target(c, kStateDim, kActionDim);
  add_numbered(target, 77);
  expect_rejected(target, bytes.substr(0, bytes.size() / 2), "truncated rows");
  expect_rejected(target, bytes.substr(0, bytes.size() - 1), "truncated priorities");
  expect_rejected(target, std::string(bytes.size(), 'x'), "bad magic");
  expect_rejected(target, "", "empty");

  ReplayBuffer wider(c, kStateDim + 1, kActionDim);
  expect_rejected(wider, bytes, "state_dim");
  ReplayBuffer bigger(config_of(ReplayKind::kFreshness, 17), kStateDim, kActionDim);
  expect_rejected(bigger, bytes, "capacity");
  ReplayBuffer per(config_of(ReplayKind::kPrioritized, 16), kStateDim, kActionDim);
  expect_rejected(per, bytes, "kind");
  ReplayConfig other_beta1 = c;
  other_beta1.priority_exponent = 0.5;
  ReplayBuffer b1(other_beta1, kStateDim, kActionDim);
  expect_rejected(b1, bytes, "priority_exponent");
}

}  // namespace
}  // namespace dtec::replay
