#include "dtec/replay/replay_buffer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "replay_test_util.hpp"

namespace dtec::replay {
namespace {

using testing::add_numbered;
using testing::chi_square;
using testing::chi_square_quantile_999;
using testing::config_of;
using testing::kActionDim;
using testing::kStateDim;

constexpr int kSlots = 20;

// TD errors of the hand-built buffer: distinct, 0.37 … 7.4.
std::vector<float> hand_built_td_errors() {
  std::vector<float> td(kSlots);
  for (int i = 0; i < kSlots; ++i) td[i] = 0.37f * static_cast<float>(i + 1);
  return td;
}

std::vector<std::uint32_t> all_slots(std::size_t n) {
  std::vector<std::uint32_t> slots(n);
  for (std::size_t i = 0; i < n; ++i) slots[i] = static_cast<std::uint32_t>(i);
  return slots;
}

// A buffer of kSlots transitions with priorities from hand_built_td_errors().
ReplayBuffer hand_built_buffer(ReplayConfig config) {
  config.capacity = kSlots;
  ReplayBuffer buffer(config, kStateDim, kActionDim);
  for (int k = 0; k < kSlots; ++k) add_numbered(buffer, k);
  buffer.update_priorities(all_slots(kSlots), hand_built_td_errors());
  return buffer;
}

// P(m) = (|δ|+ε2)^β1 / Σ (|δ|+ε2)^β1, written out here independently.
std::vector<double> expected_probabilities(double priority_exponent, double priority_epsilon) {
  const auto td = hand_built_td_errors();
  std::vector<double> p(kSlots);
  double total = 0.0;
  for (int i = 0; i < kSlots; ++i)
    total += p[i] = std::pow(std::abs(double{td[i]}) + priority_epsilon, priority_exponent);
  for (double& x : p) x /= total;
  return p;
}

std::vector<long> draw_counts(ReplayBuffer& buffer, std::uint64_t seed, int calls, std::size_t batch) {
  Rng rng(seed);
  SampleBatch out;
  std::vector<long> counts(buffer.size(), 0);
  for (int c = 0; c < calls; ++c) {
    buffer.sample(batch, rng, out);
    for (const auto i : out.indices) ++counts.at(i);
  }
  return counts;
}

const std::vector<double> kUniformP(kSlots, 1.0 / kSlots);

TEST(ReplayBuffer, PrioritizedFrequenciesMatchP) {
  ReplayConfig c = config_of(ReplayKind::kPrioritized, kSlots);
  c.stratified = false;  // i.i.d. draws: the multinomial χ² applies exactly
  ReplayBuffer buffer = hand_built_buffer(c);
  const auto counts = draw_counts(buffer, 101, 2000, 100);  // 2·10^5 draws
  const double threshold = chi_square_quantile_999(kSlots - 1);
  // Tabulated χ²_{19, 0.999} = 43.82; Wilson–Hilferty is within 0.3% here.
  EXPECT_NEAR(threshold, 43.82, 0.005 * 43.82);
  EXPECT_LT(chi_square(counts, expected_probabilities(0.9, c.priority_epsilon)), threshold);
  // The test has power: the same counts are far from P ∝ p (α multiplied
  // instead of raised, mlpack's bug) and from uniform.
  EXPECT_GT(chi_square(counts, expected_probabilities(1.0, c.priority_epsilon)), threshold);
  EXPECT_GT(chi_square(counts, kUniformP), threshold);
}

TEST(ReplayBuffer, StratifiedFrequenciesMatchP) {
  // Stratification draws each segment once: per slot, the count's variance
  // is at most the multinomial one, so the same threshold is conservative.
  ReplayConfig c = config_of(ReplayKind::kPrioritized, kSlots);
  c.stratified = true;
  ReplayBuffer buffer = hand_built_buffer(c);
  const auto counts = draw_counts(buffer, 102, 2000, 100);
  EXPECT_LT(chi_square(counts, expected_probabilities(0.9, c.priority_epsilon)),
            chi_square_quantile_999(kSlots - 1));
}

TEST(ReplayBuffer, Beta1ZeroIsUniform) {
  ReplayConfig c = config_of(ReplayKind::kPrioritized, kSlots);
  c.stratified = false;
  c.priority_exponent = 0.0;
  ReplayBuffer buffer = hand_built_buffer(c);
  const auto counts = draw_counts(buffer, 103, 2000, 100);
  EXPECT_LT(chi_square(counts, kUniformP), chi_square_quantile_999(kSlots - 1));
  Rng rng(1);
  SampleBatch out;
  buffer.sample(64, rng, out);
  for (const float w : out.weights) EXPECT_EQ(w, 1.0f);
}

TEST(ReplayBuffer, UniformKindIsUniformWithUnitWeights) {
  ReplayBuffer buffer = hand_built_buffer(config_of(ReplayKind::kUniform, kSlots));
  const auto counts = draw_counts(buffer, 104, 2000, 100);
  EXPECT_LT(chi_square(counts, kUniformP), chi_square_quantile_999(kSlots - 1));
  Rng rng(2);
  SampleBatch out;
  buffer.sample(64, rng, out);
  for (const float w : out.weights) EXPECT_EQ(w, 1.0f);
  for (std::size_t i = 0; i < buffer.size(); ++i) EXPECT_EQ(buffer.sampling_weight_at(i), 1.0);
}

TEST(ReplayBuffer, ImportanceWeightsByHand) {
  // β1 = 0.5, β2 = 1, ε2 = 0.5 and δ = 0.5, 3.5, 15.5 give p = 1, 4, 16,
  // leaves p^β1 = 1, 2, 4, total 7, P = 1/7, 2/7, 4/7, M = 3:
  // (M·P)^−1 = 7/3, 7/6, 7/12; divided by the largest, 7/3: 1, 1/2, 1/4.
  ReplayConfig c = config_of(ReplayKind::kPrioritized, 3);
  c.priority_exponent = 0.5;
  c.importance_exponent = 1.0;
  c.priority_epsilon = 0.5;
  ReplayBuffer buffer(c, kStateDim, kActionDim);
  for (int k = 0; k < 3; ++k) add_numbered(buffer, k);
  const std::vector<float> td = {0.5f, -3.5f, 15.5f};
  buffer.update_priorities(all_slots(3), td);
  EXPECT_EQ(buffer.sampling_weight_at(0), 1.0);
  EXPECT_EQ(buffer.sampling_weight_at(1), 2.0);
  EXPECT_EQ(buffer.sampling_weight_at(2), 4.0);
  const float expected[] = {1.0f, 0.5f, 0.25f};
  Rng rng(3);
  SampleBatch out;
  buffer.sample(200, rng, out);
  std::vector<int> seen(3, 0);
  for (std::size_t b = 0; b < out.batch_size; ++b) {
    EXPECT_FLOAT_EQ(out.weights[b], expected[out.indices[b]]);
    ++seen[out.indices[b]];
  }
  for (const int s : seen) EXPECT_GT(s, 0);  // every weight was checked
}

TEST(ReplayBuffer, ImportanceWeightsMatchTheFormula) {
  // Paper defaults β1 = 0.9, β2 = 0.8 on a partly filled buffer (M = size).
  ReplayConfig c = config_of(ReplayKind::kPrioritized, 100);
  ReplayBuffer buffer(c, kStateDim, kActionDim);
  const std::vector<float> td = {0.2f, -1.0f, 3.0f, 0.05f, 7.5f, -0.6f};
  for (int k = 0; k < 6; ++k) add_numbered(buffer, k);
  buffer.update_priorities(all_slots(6), td);
  std::vector<double> prob(6);
  double total = 0.0;
  for (int i = 0; i < 6; ++i) total += prob[i] = std::pow(std::abs(double{td[i]}) + 1e-3, 0.9);
  for (double& p : prob) p /= total;
  const double m = 6.0;
  const double max_w = std::pow(m * *std::min_element(prob.begin(), prob.end()), -0.8);
  Rng rng(4);
  SampleBatch out;
  buffer.sample(5000, rng, out);  // the rarest slot has P ≈ 0.006
  std::vector<int> seen(6, 0);
  for (std::size_t b = 0; b < out.batch_size; ++b) {
    const std::uint32_t i = out.indices[b];
    const double expected = std::pow(m * prob[i], -0.8) / max_w;
    EXPECT_NEAR(out.weights[b], expected, 1e-6 * expected);
    EXPECT_GT(out.weights[b], 0.0f);
    EXPECT_LE(out.weights[b], 1.0f);
    ++seen[i];
  }
  for (const int s : seen) EXPECT_GT(s, 0);
  // One weight per sample, not a batch average: they differ.
  EXPECT_NE(*std::min_element(out.weights.begin(), out.weights.end()),
            *std::max_element(out.weights.begin(), out.weights.end()));
}

TEST(ReplayBuffer, Beta2ZeroGivesUnitWeights) {
  ReplayConfig c = config_of(ReplayKind::kFreshness, kSlots);
  c.importance_exponent = 0.0;
  ReplayBuffer buffer = hand_built_buffer(c);
  Rng rng(5);
  SampleBatch out;
  buffer.sample(256, rng, out);
  for (const float w : out.weights) EXPECT_EQ(w, 1.0f);
}

TEST(ReplayBuffer, AnnealedBeta2IsCappedInTheWeights) {
  ReplayConfig c = config_of(ReplayKind::kPrioritized, kSlots);
  c.importance_exponent = 0.4;
  c.importance_exponent_final = 1.0;
  c.importance_anneal_steps = 10;
  ReplayBuffer buffer = hand_built_buffer(c);
  Rng rng(6);
  SampleBatch out;
  EXPECT_EQ(buffer.current_importance_exponent(), 0.4);
  for (int i = 0; i < 50; ++i) buffer.sample(8, rng, out);
  EXPECT_EQ(buffer.sample_calls(), 50u);
  EXPECT_EQ(buffer.current_importance_exponent(), 1.0);
  // With β2 = 1 the normalised weight is P_min / P(m).
  const auto prob = expected_probabilities(0.9, c.priority_epsilon);
  const double p_min = *std::min_element(prob.begin(), prob.end());
  buffer.sample(64, rng, out);
  for (std::size_t b = 0; b < out.batch_size; ++b)
    EXPECT_NEAR(out.weights[b], p_min / prob[out.indices[b]], 1e-6);
}

TEST(ReplayBuffer, NewTransitionsGetTheMaxPriority) {
  ReplayConfig c = config_of(ReplayKind::kPrioritized, 10);
  ReplayBuffer buffer(c, kStateDim, kActionDim);
  for (int k = 0; k < 3; ++k) add_numbered(buffer, k);
  EXPECT_EQ(buffer.max_priority(), 1.0);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(buffer.sampling_weight_at(k), 1.0);  // 1^β1
  const std::vector<std::uint32_t> one = {1};
  buffer.update_priorities(one, std::vector<float>{4.0f});
  EXPECT_DOUBLE_EQ(buffer.max_priority(), 4.001);
  EXPECT_DOUBLE_EQ(buffer.sampling_weight_at(1), std::pow(4.001, 0.9));
  // A smaller later priority does not lower the maximum.
  buffer.update_priorities(one, std::vector<float>{0.5f});
  EXPECT_DOUBLE_EQ(buffer.max_priority(), 4.001);
  EXPECT_DOUBLE_EQ(buffer.sampling_weight_at(1), std::pow(0.501, 0.9));
  const std::size_t slot = add_numbered(buffer, 3);
  EXPECT_EQ(slot, 3u);
  EXPECT_DOUBLE_EQ(buffer.sampling_weight_at(slot), std::pow(4.001, 0.9));
}

TEST(ReplayBuffer, WrapsAroundAtCapacity) {
  ReplayConfig c = config_of(ReplayKind::kPrioritized, 3);
  ReplayBuffer buffer(c, kStateDim, kActionDim);
  std::vector<std::size_t> slots;
  for (int k = 0; k < 3; ++k) slots.push_back(add_numbered(buffer, k));
  // Slot 0 gets a high then a low priority; its overwrite must not inherit it.
  const std::vector<std::uint32_t> zero = {0};
  buffer.update_priorities(zero, std::vector<float>{9.0f});
  buffer.update_priorities(zero, std::vector<float>{0.0f});
  for (int k = 3; k < 5; ++k) slots.push_back(add_numbered(buffer, k));
  EXPECT_EQ(slots, (std::vector<std::size_t>{0, 1, 2, 0, 1}));
  EXPECT_EQ(buffer.size(), 3u);
  EXPECT_EQ(buffer.store().next_slot(), 2u);
  const TransitionStore& store = buffer.store();
  const float expected_k[] = {3, 4, 2};  // the oldest (0, 1) were overwritten
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(store.state(i)[0], expected_k[i]);
    EXPECT_EQ(store.state(i)[1], -expected_k[i]);
    EXPECT_EQ(store.action(i)[0], 0.5f * expected_k[i]);
    EXPECT_EQ(store.reward(i), expected_k[i]);
    EXPECT_EQ(store.next_state(i)[0], expected_k[i] + 1);
    EXPECT_EQ(store.terminated(i), static_cast<int>(expected_k[i]) % 3 == 0 ? 1.0f : 0.0f);
  }
  EXPECT_DOUBLE_EQ(buffer.sampling_weight_at(0), std::pow(9.001, 0.9));
  Rng rng(7);
  SampleBatch out;
  for (int i = 0; i < 100; ++i) {
    buffer.sample(16, rng, out);
    for (const auto idx : out.indices) ASSERT_LT(idx, 3u);
  }
}

TEST(ReplayBuffer, SampleGathersTheRows) {
  for (const auto kind : {ReplayKind::kUniform, ReplayKind::kPrioritized, ReplayKind::kFreshness}) {
    ReplayBuffer buffer(config_of(kind, 50), kStateDim, kActionDim);
    for (int k = 0; k < 70; ++k) add_numbered(buffer, k);
    Rng rng(8);
    SampleBatch out;
    buffer.sample(32, rng, out);
    ASSERT_EQ(out.states.size(), 32 * kStateDim);
    ASSERT_EQ(out.actions.size(), 32 * kActionDim);
    ASSERT_EQ(out.next_states.size(), 32 * kStateDim);
    const TransitionStore& store = buffer.store();
    for (std::size_t b = 0; b < 32; ++b) {
      const std::uint32_t i = out.indices[b];
      ASSERT_LT(i, 50u);
      for (std::size_t d = 0; d < kStateDim; ++d) {
        EXPECT_EQ(out.states[b * kStateDim + d], store.state(i)[d]);
        EXPECT_EQ(out.next_states[b * kStateDim + d], store.next_state(i)[d]);
      }
      EXPECT_EQ(out.actions[b], store.action(i)[0]);
      EXPECT_EQ(out.rewards[b], store.reward(i));
      EXPECT_EQ(out.terminated[b], store.terminated(i));
      // The row is the transition whose number is its first state entry.
      const float k = out.states[b * kStateDim];
      EXPECT_EQ(out.rewards[b], k);
      EXPECT_EQ(out.next_states[b * kStateDim], k + 1);
    }
  }
}

TEST(ReplayBuffer, FreshnessCountersIncrementPerAppearanceAndResetOnOverwrite) {
  ReplayConfig c = config_of(ReplayKind::kFreshness, 4);
  ReplayBuffer buffer(c, kStateDim, kActionDim);
  for (int k = 0; k < 4; ++k) add_numbered(buffer, k);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(buffer.store().replay_count(i), 0u);
  Rng rng(9);
  SampleBatch out;
  std::vector<std::uint32_t> appearances(4, 0);
  for (int call = 0; call < 3; ++call) {
    buffer.sample(64, rng, out);  // 64 draws from 4 slots: repeats in a batch
    for (const auto i : out.indices) ++appearances[i];
  }
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(buffer.store().replay_count(i), appearances[i]);
    EXPECT_GT(appearances[i], 1u);
  }
  // Overwriting slot 0 resets its counter only.
  EXPECT_EQ(add_numbered(buffer, 4), 0u);
  EXPECT_EQ(buffer.store().replay_count(0), 0u);
  for (std::size_t i = 1; i < 4; ++i) EXPECT_EQ(buffer.store().replay_count(i), appearances[i]);
}

TEST(ReplayBuffer, SlotDrawnTwiceInABatchCountsTwice) {
  ReplayBuffer buffer(config_of(ReplayKind::kFreshness, 1), kStateDim, kActionDim);
  add_numbered(buffer, 0);
  Rng rng(10);
  SampleBatch out;
  buffer.sample(5, rng, out);
  EXPECT_EQ(buffer.store().replay_count(0), 5u);
}

TEST(ReplayBuffer, FreshnessUpdateUsesMuToTheReplayCount) {
  ReplayConfig c = config_of(ReplayKind::kFreshness, 5);
  ReplayBuffer buffer(c, kStateDim, kActionDim);
  for (int k = 0; k < 5; ++k) add_numbered(buffer, k);
  Rng rng(11);
  SampleBatch out;
  for (int call = 0; call < 4; ++call) buffer.sample(8, rng, out);
  const float delta = -2.0f;
  buffer.update_priorities(all_slots(5), std::vector<float>(5, delta));
  bool some_counted = false;
  for (std::size_t i = 0; i < 5; ++i) {
    const std::uint32_t n = buffer.store().replay_count(i);
    some_counted |= n > 1;
    // p(m) = μ^{n(m)}·|δ| + ε3, leaf = p^β1, with the test's own arithmetic.
    const double p = std::pow(0.95, n) * 2.0 + 1e-3;
    EXPECT_DOUBLE_EQ(buffer.sampling_weight_at(i), std::pow(p, 0.9)) << "slot " << i;
  }
  EXPECT_TRUE(some_counted);
  // PER under the same history ignores the counter.
  ReplayBuffer per(config_of(ReplayKind::kPrioritized, 5), kStateDim, kActionDim);
  for (int k = 0; k < 5; ++k) add_numbered(per, k);
  Rng rng2(11);
  for (int call = 0; call < 4; ++call) per.sample(8, rng2, out);
  per.update_priorities(all_slots(5), std::vector<float>(5, delta));
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_DOUBLE_EQ(per.sampling_weight_at(i), std::pow(2.001, 0.9));
}

TEST(ReplayBuffer, PrioritiesStayFiniteAndPositive) {
  for (const auto kind : {ReplayKind::kPrioritized, ReplayKind::kFreshness}) {
    ReplayBuffer buffer(config_of(kind, 4), kStateDim, kActionDim);
    for (int k = 0; k < 4; ++k) add_numbered(buffer, k);
    const std::vector<float> td = {0.0f, FLT_MAX, -FLT_MAX, -0.0f};
    buffer.update_priorities(all_slots(4), td);
    EXPECT_DOUBLE_EQ(buffer.sampling_weight_at(0), std::pow(1e-3, 0.9));
    EXPECT_DOUBLE_EQ(buffer.sampling_weight_at(3), std::pow(1e-3, 0.9));
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_TRUE(std::isfinite(buffer.sampling_weight_at(i)));
      EXPECT_GT(buffer.sampling_weight_at(i), 0.0);
    }
    EXPECT_TRUE(std::isfinite(buffer.max_priority()));
    Rng rng(12);
    SampleBatch out;
    buffer.sample(64, rng, out);
    for (const float w : out.weights) {
      EXPECT_TRUE(std::isfinite(w));
      EXPECT_GE(w, 0.0f);
      EXPECT_LE(w, 1.0f);
    }
  }
}

TEST(ReplayBuffer, NonFiniteTdErrorThrowsAndChangesNothing) {
  for (const auto kind : {ReplayKind::kUniform, ReplayKind::kPrioritized, ReplayKind::kFreshness}) {
    ReplayBuffer buffer(config_of(kind, 8), kStateDim, kActionDim);
    for (int k = 0; k < 8; ++k) add_numbered(buffer, k);
    std::vector<double> before(8);
    for (std::size_t i = 0; i < 8; ++i) before[i] = buffer.sampling_weight_at(i);
    const std::vector<std::uint32_t> slots = {2, 5, 6};
    for (const float bad : {std::nanf(""), INFINITY, -INFINITY}) {
      try {
        buffer.update_priorities(slots, std::vector<float>{3.0f, bad, 1.0f});
        ADD_FAILURE() << "accepted a non-finite TD error";
      } catch (const std::domain_error& e) {
        EXPECT_NE(std::string(e.what()).find("td_errors[1] (slot 5)"), std::string::npos)
            << e.what();
      }
    }
    EXPECT_THROW(buffer.update_priorities(std::vector<std::uint32_t>{8}, std::vector<float>{1}),
                 std::out_of_range);
    EXPECT_THROW(buffer.update_priorities(slots, std::vector<float>{1, 2}), std::invalid_argument);
    for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(buffer.sampling_weight_at(i), before[i]);
    EXPECT_EQ(buffer.max_priority(), 1.0);
  }
}

TEST(ReplayBuffer, RejectsMisuse) {
  EXPECT_THROW(ReplayBuffer(config_of(ReplayKind::kPrioritized, 0), kStateDim, kActionDim),
               std::invalid_argument);
  EXPECT_THROW(ReplayBuffer(config_of(ReplayKind::kPrioritized, 4), 0, kActionDim),
               std::invalid_argument);
  ReplayBuffer buffer(config_of(ReplayKind::kPrioritized, 4), kStateDim, kActionDim);
  Rng rng(13);
  SampleBatch out;
  EXPECT_THROW(buffer.sample(4, rng, out), std::logic_error);  // empty
  add_numbered(buffer, 0);
  EXPECT_THROW(buffer.sample(0, rng, out), std::invalid_argument);
  const std::vector<float> s2 = {1, 2}, s3 = {1, 2, 3}, a1 = {1};
  EXPECT_THROW(buffer.add(s3, a1, 0, s2, false), std::invalid_argument);
  EXPECT_THROW(buffer.add(s2, s2, 0, s2, false), std::invalid_argument);
  EXPECT_THROW(buffer.add(s2, a1, 0, s3, false), std::invalid_argument);
  EXPECT_EQ(buffer.size(), 1u);
}

}  // namespace
}  // namespace dtec::replay
