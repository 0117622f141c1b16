// The per-round latency measures of metrics.csv (docs/model.md, "Outputs of
// a run"): delivered_latency_ms and p95_latency_ms by hand, and the round
// accumulation that feeds them allocating nothing after construction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "../support/allocation_counter.hpp"
#include "../support/learner_fixture.hpp"
#include "dtec/experiment/attention_trace.hpp"
#include "dtec/experiment/policies.hpp"
#include "dtec/experiment/round_accumulator.hpp"
#include "dtec/experiment/simulation.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::experiment {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(LatencyMeasures, OneStarvedUserByHand) {
  // 20 users, one slot, T_th = 150 ms: user 1 starved (T = +∞), user 2 late
  // (0.5 s, finite but undelivered), users 3..20 delivered at 1..18 ms.
  const double deadline_s = 0.150;
  std::vector<double> t_s = {kInf, 0.5};
  double delivered_sum_s = 0;
  int delivered = 0;
  for (int i = 1; i <= 18; ++i) {
    t_s.push_back(i * 1e-3);
    delivered_sum_s += i * 1e-3;
    ++delivered;
  }
  std::vector<double> nineteen(t_s.begin(), t_s.end() - 1);  // without the 18 ms user
  // Mean of 1..18 ms: 9.5 ms; neither the starved nor the late user enters it.
  EXPECT_NEAR(delivered_latency_ms(delivered_sum_s, delivered, deadline_s), 9.5, 1e-12);
  // Nearest rank ⌈0.95·20⌉ = 19: the 19th smallest of 1..18 ms, 500 ms, +∞.
  EXPECT_EQ(p95_latency_ms(t_s), 500.0);
  // 19 users: rank ⌈18.05⌉ = 19 is the largest, the starved one: the cap.
  EXPECT_EQ(p95_latency_ms(nineteen), kLatencyCap_ms);
}

TEST(LatencyMeasures, StarvedUserOverARoundAndEdgeCases) {
  // 4 users × 5 slots, user 1 starved in every slot: 5 of 20 pairs infinite,
  // rank 19 among them, so the p95 is the cap; the mean of the others is not.
  std::vector<double> t_s;
  double sum_s = 0;
  for (int slot = 0; slot < 5; ++slot) {
    t_s.push_back(kInf);
    for (int k = 1; k < 4; ++k) {
      t_s.push_back(0.010 * k + 0.001 * slot);
      sum_s += t_s.back();
    }
  }
  EXPECT_EQ(p95_latency_ms(t_s), kLatencyCap_ms);
  EXPECT_NEAR(delivered_latency_ms(sum_s, 15, 0.150), 1e3 * sum_s / 15, 1e-12);
  // No delivered FoV: T_th, never a flattering 0.
  EXPECT_EQ(delivered_latency_ms(0.0, 0, 0.150), 150.0);
  // Finite latencies above the cap are capped too; n = 1 is that value.
  std::vector<double> one = {5000.0};
  EXPECT_EQ(p95_latency_ms(one), kLatencyCap_ms);
  std::vector<double> small = {0.002};
  EXPECT_EQ(p95_latency_ms(small), 2.0);
  EXPECT_EQ(p95_latency_ms({}), 0.0);
  // 100 values 1..100 ms in any order: rank 95.
  std::vector<double> hundred;
  for (int i = 100; i >= 1; --i) hundred.push_back(i * 1e-3);
  EXPECT_NEAR(p95_latency_ms(hundred), 95.0, 1e-9);
  std::vector<double> nan = {0.1, std::nan("")};
  EXPECT_THROW(p95_latency_ms(nan), std::logic_error);
}

Config small_config() {
  Config c = default_config();
  c.system.slots_per_round = 20;
  return c;
}

TEST(RoundAccumulator, MatchesTheMeasuresAndAllocatesNothingAfterConstruction) {
  const Config c = small_config();
  const int slots = c.system.slots_per_round, users = c.system.users;
  env::DtecEnv env(c, make_attention_trace(c, 3 * slots + 1, 5));
  env.reset(5);
  Rng rng(9);
  std::vector<std::vector<float>> actions;
  for (int i = 0; i < 3 * slots; ++i) {
    std::vector<float> a(static_cast<std::size_t>(env.action_dim()));
    for (float& x : a) x = static_cast<float>(rng.uniform(-1.0, 1.0));
    actions.push_back(std::move(a));
  }
  std::vector<double> seen_s(static_cast<std::size_t>(users * slots));
  RoundAccumulator acc(env.params().config, c.fairness.starvation_slots);
  RoundMetrics rows[3];
  double expected_delivered_ms[3] = {}, expected_p95_ms[3] = {};
  for (int round = 0; round < 3; ++round) {
    // Rounds 1 and 2 are counted: round 0 is env.step's warm-up.
    if (round == 1) {
      test::g_allocations = 0;
      test::g_count_allocations = true;
    }
    double delivered_sum_s = 0;
    int delivered = 0;
    for (int i = 0; i < slots; ++i) {
      const env::StepResult r = env.step(actions[static_cast<std::size_t>(round * slots + i)]);
      acc.add(env, *r.info);
      for (int k = 0; k < users; ++k) {
        const model::UserOutcome& u = r.info->physical->users[k];
        seen_s[static_cast<std::size_t>(i * users + k)] = u.t_total_s;
        if (u.delivered) {
          delivered_sum_s += u.t_total_s;
          ++delivered;
        }
      }
    }
    rows[round] = acc.finish(round);
    expected_delivered_ms[round] =
        delivered_latency_ms(delivered_sum_s, delivered, c.system.deadline_s);
    expected_p95_ms[round] = p95_latency_ms(seen_s);
  }
  test::g_count_allocations = false;
  EXPECT_EQ(test::g_allocations.load(), 0);
  for (int round = 0; round < 3; ++round) {
    const RoundMetrics& m = rows[round];
    EXPECT_NEAR(m.delivered_latency_ms, expected_delivered_ms[round], 1e-9) << round;
    EXPECT_EQ(m.p95_latency_ms, expected_p95_ms[round]) << round;
    EXPECT_LE(m.delivered_latency_ms, 1e3 * c.system.deadline_s) << round;
    EXPECT_GT(m.p95_latency_ms, 0.0) << round;
  }
  // One pair more than it was sized for is a bug, not a silent reallocation.
  const env::StepResult r = env.step(actions[0]);
  for (int i = 0; i < slots; ++i) acc.add(env, *r.info);
  EXPECT_THROW(acc.add(env, *r.info), std::logic_error);
}

TEST(RoundAccumulator, SimulationRoundsAllocateNothingAfterTheFirst) {
  // The whole loop of run_rounds with a baseline: the step, the policy and
  // the per-slot accumulation, counted from the end of the first round.
  const Config c = small_config();
  env::DtecEnv env(c, make_attention_trace(c, 5 * c.system.slots_per_round, 2));
  env.reset(2);
  auto policy = make_policy(registry::builtin(), "avg2k", c, {}, env);
  RunOptions o;
  o.algorithm = "avg2k";
  o.rounds = 5;
  o.seed = 2;
  RunResult result;
  run_rounds(c, o, *policy, env, result, [](int round) {
    if (round == 0) {
      test::g_allocations = 0;
      test::g_count_allocations = true;
    }
  });
  test::g_count_allocations = false;
  EXPECT_EQ(test::g_allocations.load(), 0);
  ASSERT_EQ(result.rounds.size(), 5u);
  // The counter works in this binary: it sees a vector's buffer.
  test::g_allocations = 0;
  test::g_count_allocations = true;
  auto* v = new std::vector<double>(100);
  test::g_count_allocations = false;
  delete v;
  EXPECT_GE(test::g_allocations.load(), 2);
}

TEST(RoundAccumulator, LearnerRoundsAllocateNothingAfterTheFirst) {
  // The default learner (guided, twin_expected, the dt-opt reward baseline)
  // and its hindsight variant: act, explore, plan, the expected rewards,
  // store (at once, or at the round's end) and update. Counted after the
  // round of the first update: hindsight stores its first transitions at
  // the end of round 1, so its updates (and their first-use buffers) begin
  // in round 2.
  for (const RewardSource source : {RewardSource::kTwinExpected, RewardSource::kTwinHindsight}) {
    Config c = small_config();
    AgentConfig& a = c.agent.tuned;
    a.learner.reward_source = source;
    a.learner.reward_baseline = RewardBaseline::kDtOpt;
    a.ddpg.hidden_units = 16;
    a.ddpg.batch_size = 8;
    a.ddpg.learning_starts = 10;
    const int warm = source == RewardSource::kTwinHindsight ? 2 : 1;
    env::DtecEnv env(c, make_attention_trace(c, 5 * c.system.slots_per_round, 2));
    env.reset(2);
    auto policy = test::make_tuned_fper(c, env, 2);
    const RunOptions o = test::tuned_fper_run(5, 2);
    RunResult result;
    run_rounds(c, o, *policy, env, result, [warm](int round) {
      if (round == warm - 1) {
        test::g_allocations = 0;
        test::g_count_allocations = true;
      }
    });
    test::g_count_allocations = false;
    EXPECT_EQ(test::g_allocations.load(), 0) << to_string(source);
    ASSERT_EQ(result.rounds.size(), 5u);
    EXPECT_GT(result.rounds[static_cast<std::size_t>(warm)].updates, 0u) << to_string(source);
  }
}

}  // namespace
}  // namespace dtec::experiment
