// The oracle on hand-built slots whose optimum is known, its constraints on
// random slots, its bound, and its place against the baselines.
#include "dtec/oracle/oracle.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "dtec/baseline/policy.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/model/equations.hpp"
#include "oracle_fixture.hpp"
#include "../support/allocation_counter.hpp"

namespace dtec::oracle {
namespace {

void expect_valid(const model::SystemParams& p, const model::Allocation& a) {
  double sb = 0, sf = 0;
  for (int k = 0; k < a.users(); ++k) {
    EXPECT_GE(a.bandwidth_hz[k], 0.0);
    EXPECT_GE(a.cpu_hz[k], 0.0);
    sb += a.bandwidth_hz[k];
    sf += a.cpu_hz[k];
    for (int l = 0; l < 3; ++l) {
      EXPECT_GE(a.resolution[k][l], p.resolution_lo(l)) << "user " << k << " level " << l;
      EXPECT_LE(a.resolution[k][l], p.resolution_hi(l)) << "user " << k << " level " << l;
    }
  }
  EXPECT_LE(sb, p.config.bandwidth_max_hz);
  EXPECT_LE(sf, p.config.cpu_max_hz);
}

/// The avg2k baseline's allocation (uniform shares, r = 4/9 everywhere).
void average_shares_2k(const model::SystemParams& p, model::Allocation& a) {
  baseline::average_shares(p, a);
  for (auto& r : a.resolution) r = {4.0 / 9, 4.0 / 9, 4.0 / 9};
}

/// Per user, the QoE with uniform shares and the best resolutions for them.
double uniform_qoe(const model::SystemParams& p, const model::SlotConditions& t, int k) {
  const int users = p.users();
  const double bw = p.config.bandwidth_max_hz / users, cpu = p.config.cpu_max_hz / users;
  const double raw = model::user_rate_bps(p, k, bw, t.channel_gain[k]);
  const double rate = model::effective_amount(raw, t.rate_bias[k]);
  bool feasible = false;
  const auto r = model::max_qoe_resolutions(p, t.tiles[k], rate,
                                            model::effective_amount(cpu, t.cpu_bias[k]),
                                            p.config.deadline_s, &feasible);
  const auto o = model::evaluate_user(p, k, t.tiles[k], r, bw, cpu, t.channel_gain[k],
                                      t.rate_bias[k] * raw,
                                      t.cpu_bias[k] * cpu);
  return o.qoe;
}

TEST(Oracle, OneUserFeasibleAtTheTopGetsEverything) {
  const Config c = test::oracle_config(1);
  const model::SystemParams p(c.system);
  model::SlotConditions t(1);
  t.tiles[0] = {4, 11, 1};
  t.rate_bias[0] = 0.05;
  t.cpu_bias[0] = 0.05;
  SlotOracle o(p);
  model::Allocation a(1);
  o.solve(t, nullptr, a);
  expect_valid(p, a);
  EXPECT_NEAR(a.bandwidth_hz[0], c.system.bandwidth_max_hz, 1e-9 * c.system.bandwidth_max_hz);
  EXPECT_NEAR(a.cpu_hz[0], c.system.cpu_max_hz, 1e-9 * c.system.cpu_max_hz);
  EXPECT_DOUBLE_EQ(a.resolution[0][0], 0.25);
  EXPECT_DOUBLE_EQ(a.resolution[0][1], 0.5);
  SlotEvaluator ev(p);
  ev.reward(t, a, nullptr);
  EXPECT_TRUE(ev.outcome().users[0].delivered);
  EXPECT_TRUE(o.stats().proven);
}

TEST(Oracle, OneUserOnTheDeadlineTakesTheBestPointOfAFineGrid) {
  Config c = test::oracle_config(1);
  model::SlotConditions t(1);
  t.tiles[0] = {4, 11, 1};
  t.channel_gain[0] = 0.7;
  t.rate_bias[0] = 0.08;
  t.cpu_bias[0] = 0.03;
  // A deadline the top of the ranges misses by half even with every
  // resource, while the bottom meets it.
  auto latency = [&](const model::SystemParams& p, const std::array<double, 3>& r) {
    const double bw = p.config.bandwidth_max_hz, cpu = p.config.cpu_max_hz;
    const double rate = model::user_rate_bps(p, 0, bw, t.channel_gain[0]);
    return model::evaluate_user(p, 0, t.tiles[0], r, bw, cpu, t.channel_gain[0],
                                t.rate_bias[0] * rate, t.cpu_bias[0] * cpu);
  };
  c.system.deadline_s = latency(model::SystemParams(c.system), {0.25, 0.5, 1.0}).t_total_s / 1.5;
  const model::SystemParams p(c.system);
  ASSERT_FALSE(latency(p, {0.25, 0.5, 1.0}).delivered);
  ASSERT_TRUE(latency(p, {0.125, 0.25, 1.0}).delivered);

  SlotOracle o(p);
  model::Allocation a(1);
  o.solve(t, nullptr, a);
  expect_valid(p, a);
  EXPECT_NEAR(a.bandwidth_hz[0], c.system.bandwidth_max_hz, 1e-9 * c.system.bandwidth_max_hz);
  EXPECT_NEAR(a.cpu_hz[0], c.system.cpu_max_hz, 1e-9 * c.system.cpu_max_hz);
  const auto got = latency(p, a.resolution[0]);
  EXPECT_TRUE(got.delivered);
  EXPECT_GT(got.t_total_s, c.system.deadline_s * (1 - 1e-6));  // on the deadline

  double best = 0;
  const int n = 1000;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const auto u = latency(p, {0.125 + 0.125 * i / n, 0.25 + 0.25 * j / n, 1.0});
      if (u.delivered) best = std::max(best, u.qoe);
    }
  }
  EXPECT_GE(got.qoe, best - 1e-9);
  EXPECT_LE(got.qoe, best + 2e-3);  // a grid step of eq. 3 at this spacing
}

TEST(Oracle, TwoIdenticalUsersSplitSymmetrically) {
  for (double deadline : {0.150, 0.050}) {
    Config c = test::oracle_config(2);
    c.system.user_positions_m = {{20, 0}, {20, 0}};
    c.system.deadline_s = deadline;
    const model::SystemParams p(c.system);
    model::SlotConditions t(2);
    t.tiles = {{4, 11, 1}, {4, 11, 1}};
    t.channel_gain = {0.8, 0.8};
    t.rate_bias = {0.04, 0.04};
    t.cpu_bias = {0.06, 0.06};
    SlotOracle o(p);
    model::Allocation a(2);
    o.solve(t, nullptr, a);
    expect_valid(p, a);
    EXPECT_NEAR(a.bandwidth_hz[0], a.bandwidth_hz[1], 1e-7 * a.bandwidth_hz[0]);
    EXPECT_NEAR(a.cpu_hz[0], a.cpu_hz[1], 1e-7 * a.cpu_hz[0]);
    EXPECT_NEAR(a.bandwidth_hz[0] + a.bandwidth_hz[1], c.system.bandwidth_max_hz,
                1e-9 * c.system.bandwidth_max_hz);
    for (int l = 0; l < 3; ++l) EXPECT_NEAR(a.resolution[0][l], a.resolution[1][l], 1e-7);
    SlotEvaluator ev(p);
    ev.reward(t, a, nullptr);
    EXPECT_TRUE(ev.outcome().users[0].delivered);
    EXPECT_TRUE(ev.outcome().users[1].delivered);
    if (deadline < 0.1) {
      // The tight deadline binds: below the top, exactly on it.
      EXPECT_LT(a.resolution[0][1], 0.5);
      EXPECT_GT(ev.outcome().users[0].t_total_s, deadline * (1 - 1e-6));
    } else {
      EXPECT_DOUBLE_EQ(a.resolution[0][1], 0.5);
    }
  }
}

TEST(Oracle, UserThatCannotMeetTheDeadlineGetsNothing) {
  const Config c = test::oracle_config(4);
  const model::SystemParams p(c.system);
  model::SlotConditions t(4);
  // Heavy FoVs, so that uniform shares cannot put the others at the top.
  t.tiles = {{4, 11, 1}, {0, 13, 3}, {1, 12, 3}, {0, 12, 4}};
  t.channel_gain = {1e-25, 0.9, 0.6, 0.4};  // user 0's link is dead
  SlotOracle o(p);
  model::Allocation a(4);
  o.solve(t, nullptr, a);
  expect_valid(p, a);
  EXPECT_LE(a.bandwidth_hz[0], 1e-9 * c.system.bandwidth_max_hz);
  EXPECT_LE(a.cpu_hz[0], 1e-9 * c.system.cpu_max_hz);
  SlotEvaluator ev(p);
  const double r = ev.reward(t, a, nullptr);
  EXPECT_FALSE(ev.outcome().users[0].delivered);
  double others = 0, others_uniform = 0;
  for (int k = 1; k < 4; ++k) {
    EXPECT_TRUE(ev.outcome().users[k].delivered);
    others += ev.outcome().users[k].qoe;
    others_uniform += uniform_qoe(p, t, k);
  }
  EXPECT_GT(others, others_uniform + 0.1);
  EXPECT_LE(r, o.stats().upper_bound + 1e-9);
}

TEST(Oracle, TableIIIFirstSlotPutsEveryUserAtTheTop) {
  // Our validation target (docs/oracle.md): with mean gain and no bias, the
  // best possible allocation (all users at the top of their ranges,
  // bandwidth and CPU moved to the heavy users) gives a QoE sum of about 54.3.
  const Config c = test::oracle_config(4);
  const model::SystemParams p(c.system);
  model::SlotConditions t(4);
  t.tiles = {{0, 13, 3}, {4, 11, 1}, {7, 8, 1}, {11, 4, 1}};
  SlotOracle o(p);
  model::Allocation a(4);
  o.solve(t, nullptr, a);
  expect_valid(p, a);
  SlotEvaluator ev(p);
  ev.reward(t, a, nullptr);
  double uniform = 0;
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(a.resolution[k][0], 0.25);
    EXPECT_DOUBLE_EQ(a.resolution[k][1], 0.5);
    EXPECT_TRUE(ev.outcome().users[k].delivered);
    uniform += uniform_qoe(p, t, k);
  }
  EXPECT_NEAR(ev.outcome().qoe_sum, 54.32, 0.01);
  EXPECT_GT(a.bandwidth_hz[0], a.bandwidth_hz[3]);  // moved to the heavy user
  EXPECT_GT(ev.outcome().qoe_sum, uniform);
  // With the 2K stream allowed, user 4 (11,4,1) takes it: QoE 10.29 at 2K
  // against 9.73 at the top of the ranges, above QoE_th.
  OracleOptions with_2k;
  with_2k.twok_stream = true;
  SlotOracle o2k(p, with_2k);
  model::Allocation a2k(4);
  o2k.solve(t, nullptr, a2k);
  SlotEvaluator ev2k(p);
  const double r2k = ev2k.reward(t, a2k, nullptr);
  EXPECT_EQ(o2k.stats().twok, 1);
  EXPECT_NEAR(a2k.resolution[3][0], 4.0 / 9, 1e-15);
  EXPECT_GT(r2k, o.stats().reward + 2.0);  // + the QoE penalty it avoids
  std::printf("Table III slot 1: oracle QoE sum %.4f (reward %.4f), uniform shares (margin 0) "
              "%.4f; with the 2K stream: QoE sum %.4f (reward %.4f)\n",
              ev.outcome().qoe_sum, o.stats().reward, uniform, ev2k.outcome().qoe_sum, r2k);
}

TEST(Oracle, RandomSlotsRespectBudgetsRangesAndTheBound) {
  Rng rng(21);
  for (NoiseMode mode : {NoiseMode::kTotal, NoiseMode::kPsd}) {
    for (int users : {1, 2, 3, 4, 6, 16}) {
      Config c = test::oracle_config(users);
      c.system.noise_mode = mode;
      const model::SystemParams p(c.system);
      SlotOracle o(p);
      SlotEvaluator ev(p);
      model::SlotConditions t(users);
      model::Allocation a(users);
      model::HorizonFairness f(users, c.system.hfqoe_horizon, c.system.hfqoe_window_slots);
      for (int i = 0; i < 20; ++i) {
        test::random_truth(rng, t);
        test::warm_fairness(rng, users, static_cast<int>(rng.uniform_index(30)), f);
        o.solve(t, &f, a);
        expect_valid(p, a);
        const double r = ev.reward(t, a, &f);
        EXPECT_NEAR(r, o.stats().reward, 1e-9 * std::max(1.0, std::abs(r)));
        // Every user given resources is delivered: the oracle knows the truth.
        for (int k = 0; k < users; ++k) {
          if (a.bandwidth_hz[k] > 0) {
            EXPECT_TRUE(ev.outcome().users[k].delivered) << k;
          }
        }
        if (mode == NoiseMode::kTotal) {
          EXPECT_LE(ev.reward_without_hfqoe(), o.stats().upper_bound + 1e-9 * std::abs(r));
          if (users <= 4) {
            EXPECT_TRUE(o.stats().proven);
          }
        }
      }
    }
  }
}

/// Runs the oracle in the environment for 400 slots and compares it, slot
/// by slot, with the baselines' decisions evaluated under the same truth.
void compare_with_baselines(bool twok_stream) {
  Config c = test::oracle_config(4);
  c.system.slots_per_round = 50;
  Rng rng(8);
  auto trace = std::make_shared<gaze::AttentionTrace>();
  trace->users = 4;
  trace->slots = 400;
  for (int i = 0; i < 4 * 400; ++i) {
    const auto n3 = static_cast<std::uint16_t>(1 + rng.uniform_index(4));
    const auto n2 = static_cast<std::uint16_t>(4 + rng.uniform_index(10));
    trace->counts.push_back({static_cast<std::uint16_t>(16 - n2 - n3), n2, n3});
  }
  env::DtecEnv env(c, trace);
  env.reset(3);
  OracleOptions options;
  options.twok_stream = twok_stream;
  OraclePolicy oracle(c, env, options);
  baseline::TwoKAverage avg2k(c.baseline);
  baseline::AdaptiveAverage avg(c.baseline);
  SlotEvaluator ev(env.params());
  model::SlotConditions t(4);
  model::Allocation a(4), b(4);
  double sum_oracle = 0, sum_avg2k = 0, sum_avg = 0;
  int below_avg2k = 0;
  for (int s = 0; s < 400; ++s) {
    env.world().conditions(t);
    const auto* fair = &env.fairness();
    avg2k.decide(env, b);
    const double r2k = ev.reward(t, b, fair);
    avg.decide(env, b);
    const double ravg = ev.reward(t, b, fair);
    oracle.decide(env, a);
    const double ro = ev.reward(t, a, fair);
    EXPECT_GE(ro, ravg - 1e-9) << "slot " << s;
    if (twok_stream) {
      EXPECT_GE(ro, r2k - 1e-9) << "slot " << s;
    }
    below_avg2k += ro < r2k - 1e-9;
    const auto step = env.step_allocation(a);
    // The evaluator predicts exactly what the physical world then measures.
    EXPECT_NEAR(step.info->physical_reward, ro, 1e-9 * std::abs(ro)) << "slot " << s;
    sum_oracle += ro;
    sum_avg2k += r2k;
    sum_avg += ravg;
  }
  // Within the ranges the oracle can lose a slot to avg2k (whose level-1
  // tiles, at r = 4/9, lie above the range), never on average.
  EXPECT_GT(sum_oracle, sum_avg2k);
  std::printf("2K stream %s: mean reward over 400 slots: oracle %.3f, avg2k %.3f, avg %.3f; "
              "slots below avg2k: %d\n",
              twok_stream ? "allowed" : "not allowed", sum_oracle / 400, sum_avg2k / 400,
              sum_avg / 400, below_avg2k);
}

TEST(Oracle, BeatsAvgSlotBySlotAndAvg2kOnAverage) { compare_with_baselines(false); }

TEST(Oracle, WithThe2KStreamBeatsBothBaselinesSlotBySlot) { compare_with_baselines(true); }

TEST(Oracle, WithThe2KStreamResolutionsAreInRangeOrThe2KStream) {
  Rng rng(31);
  for (int users : {2, 4, 8}) {
    const Config c = test::oracle_config(users);
    const model::SystemParams p(c.system);
    OracleOptions options;
    options.twok_stream = true;
    SlotOracle o(p, options);
    SlotEvaluator ev(p);
    model::SlotConditions t(users);
    model::Allocation a(users), b(users);
    baseline::TwoKAverage avg2k(c.baseline);
    int twok = 0;
    for (int i = 0; i < 40; ++i) {
      test::random_truth(rng, t);
      o.solve(t, nullptr, a);
      twok += o.stats().twok;
      double sb = 0, sf = 0;
      for (int k = 0; k < users; ++k) {
        sb += a.bandwidth_hz[k];
        sf += a.cpu_hz[k];
        const bool stream = a.resolution[k] == std::array<double, 3>{4.0 / 9, 4.0 / 9, 4.0 / 9};
        if (stream) continue;
        for (int l = 0; l < 3; ++l) {
          EXPECT_GE(a.resolution[k][l], p.resolution_lo(l));
          EXPECT_LE(a.resolution[k][l], p.resolution_hi(l));
        }
      }
      EXPECT_LE(sb, c.system.bandwidth_max_hz);
      EXPECT_LE(sf, c.system.cpu_max_hz);
      // The avg2k allocation is one the oracle could have chosen.
      average_shares_2k(p, b);
      EXPECT_GE(ev.reward(t, a, nullptr), ev.reward(t, b, nullptr) - 1e-9);
    }
    EXPECT_GT(twok, 0) << "K = " << users;
  }
}

TEST(Oracle, RejectsBiasesInAbsoluteUnits) {
  const model::SystemParams p(test::oracle_config(2).system);
  model::SlotConditions t(2);
  t.bias_unit = model::BiasUnit::kAbsolute;  // `dtec eval`'s unit: not what the world gives
  SlotOracle o(p);
  model::Allocation a(2);
  EXPECT_THROW(o.solve(t, nullptr, a), std::invalid_argument);
}

TEST(Oracle, DecideDoesNotAllocateAfterWarmUp) {
  for (NoiseMode mode : {NoiseMode::kTotal, NoiseMode::kPsd}) {
    for (int users : {4, 16}) {
      Config c = test::oracle_config(users);
      c.system.noise_mode = mode;
      c.system.slots_per_round = 20;
      Rng rng(9);
      auto trace = std::make_shared<gaze::AttentionTrace>();
      trace->users = users;
      trace->slots = 200;
      for (int i = 0; i < users * 200; ++i) {
        const auto n3 = static_cast<std::uint16_t>(rng.uniform_index(5));
        const auto n2 = static_cast<std::uint16_t>(4 + rng.uniform_index(10));
        trace->counts.push_back({static_cast<std::uint16_t>(16 - n2 - n3), n2, n3});
      }
      env::DtecEnv env(c, trace);
      env.reset(1);
      OraclePolicy oracle(c, env);
      model::Allocation a(users);
      // K = 16 (not every user fits) costs ~100 times more per slot: fewer slots.
      const int warm = users > 4 ? 5 : 20, end = users > 4 ? 40 : 200;
      for (int s = 0; s < warm; ++s) {
        oracle.decide(env, a);
        env.step_allocation(a);
      }
      long during = 0;
      for (int s = warm; s < end; ++s) {
        test::g_allocations = 0;
        test::g_count_allocations = true;
        oracle.decide(env, a);
        test::g_count_allocations = false;
        during += test::g_allocations.load();
        env.step_allocation(a);
      }
      EXPECT_EQ(during, 0) << "K = " << users;
    }
  }
}

}  // namespace
}  // namespace dtec::oracle
