// The expected reward over the fading (model/fading.hpp, oracle/
// expected_reward.hpp) against Monte Carlo draws of the world's fading, and
// the controllers built on it (oracle/risk_planner.hpp).
#include "dtec/oracle/expected_reward.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "dtec/baseline/policy.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/model/fading.hpp"
#include "dtec/oracle/risk_planner.hpp"
#include "oracle_fixture.hpp"
#include "../support/allocation_counter.hpp"

namespace dtec::oracle {
namespace {

/// A candidate allocation of a slot: the oracle's at an assumed gain, so
/// that users sit near the deadline (neither sure nor hopeless).
void candidate(const model::SlotConditions& truth, double gain, SlotOracle& solver,
               model::Allocation& out) {
  model::SlotConditions at = truth;
  for (double& h : at.channel_gain) h = gain;
  solver.solve(at, nullptr, out);
}

TEST(Fading, DeliveredExactlyAboveTheThresholdGain) {
  const Config c = test::oracle_config(4);
  const model::SystemParams p(c.system);
  SlotOracle solver(p);
  Rng rng(3);
  model::SlotConditions truth(4);
  model::Allocation a(4);
  model::SlotOutcome out(4);
  int checked = 0;
  for (int trial = 0; trial < 50; ++trial) {
    test::random_truth(rng, truth);
    candidate(truth, rng.uniform(0.05, 1.5), solver, a);
    for (int k = 0; k < 4; ++k) {
      const double h = model::delivery_gain_threshold(p, truth, k, a);
      if (!(h > 0) || !std::isfinite(h)) continue;
      model::SlotConditions at = truth;
      at.channel_gain[k] = h * (1 + 1e-9);
      model::evaluate_slot(p, at, a, out);
      EXPECT_TRUE(out.users[k].delivered) << "trial " << trial << " user " << k;
      at.channel_gain[k] = h * (1 - 1e-9);
      model::evaluate_slot(p, at, a, out);
      EXPECT_FALSE(out.users[k].delivered) << "trial " << trial << " user " << k;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(Fading, GainQuantile) {
  EXPECT_EQ(model::rayleigh_fading().quantile(0, 0.0), 0.0);
  EXPECT_NEAR(std::exp(-model::rayleigh_fading().quantile(0, 0.01)), 0.99, 1e-15);
  EXPECT_THROW(model::rayleigh_fading().quantile(0, 1.0), std::invalid_argument);
  EXPECT_THROW(model::rayleigh_fading().quantile(0, -0.1), std::invalid_argument);
}

// E[eq. 13] against the mean reward of 40 000 slots that differ only in the
// fading drawn as the world draws it (h ~ Exp(1)), hfQoE term included.
TEST(ExpectedReward, MatchesMonteCarloOverTheFading) {
  for (int users : {4, 8}) {
    const Config c = test::oracle_config(users);
    const model::SystemParams p(c.system);
    SlotOracle solver(p);
    ExpectedReward expected(p);
    SlotEvaluator evaluator(p);
    model::HorizonFairness fairness(users, c.system.hfqoe_horizon, c.system.hfqoe_window_slots);
    Rng rng(17 + users);
    model::SlotConditions truth(users);
    model::Allocation a(users);
    for (int trial = 0; trial < 6; ++trial) {
      test::random_truth(rng, truth);
      test::warm_fairness(rng, users, 30, fairness);
      candidate(truth, rng.uniform(0.02, 0.6), solver, a);
      const double e = expected.evaluate(truth, a, &fairness);
      EXPECT_LT(expected.pruned_probability(), 1e-6);
      const int n = 40000;
      double sum = 0, sum2 = 0;
      model::SlotConditions drawn = truth;
      for (int i = 0; i < n; ++i) {
        for (double& h : drawn.channel_gain) h = rng.exponential();
        const double r = evaluator.reward(drawn, a, &fairness);
        sum += r;
        sum2 += r * r;
      }
      const double mean = sum / n, se = std::sqrt((sum2 / n - mean * mean) / n);
      EXPECT_NEAR(e, mean, 4.5 * se + 1e-9) << "K = " << users << " trial " << trial;
    }
  }
}

/// P(hfQoE penalty) the slow way: every delivery outcome depth first, as
/// ExpectedReward walks them, each with a copy of the tracker updated.
void penalty_by_copies(const model::SystemParams& p, const std::vector<double>& delivery,
                       const std::vector<double>& delivered_qoe,
                       const model::HorizonFairness& fairness, double prune, int k,
                       double probability, std::vector<double>& qoe, double& paying) {
  const int users = p.users();
  if (k == users) {
    model::HorizonFairness copy = fairness;
    if (model::hfqoe_penalty(copy.update(qoe), p.config.hfqoe_th) != 0) paying += probability;
    return;
  }
  const auto branch = [&](double q, double value) {
    if (q <= 0) return;
    if (probability * q < prune) {
      paying += probability * q;
      return;
    }
    qoe[k] = value;
    penalty_by_copies(p, delivery, delivered_qoe, fairness, prune, k + 1, probability * q, qoe,
                      paying);
  };
  branch(delivery[k], delivered_qoe[k]);
  branch(1.0 - delivery[k], 0.0);
}

// The run and round horizons' leaves are computed from per-user sums, not
// by updating a copy of the tracker: bit for bit the same result.
TEST(ExpectedReward, HfqoeTermIsBitIdenticalToUpdatingACopyPerOutcome) {
  const int users = 10;
  bool some_split = false;
  for (const FairnessHorizon horizon :
       {FairnessHorizon::kRun, FairnessHorizon::kRound, FairnessHorizon::kWindow}) {
    Config c = test::oracle_config(users);
    c.system.hfqoe_horizon = horizon;
    c.system.hfqoe_window_slots = 20;
    const model::SystemParams p(c.system);
    SlotOracle solver(p);
    ExpectedReward expected(p);
    model::HorizonFairness fairness(users, horizon, c.system.hfqoe_window_slots);
    Rng rng(5);
    model::SlotConditions truth(users);
    model::Allocation a(users);
    for (int trial = 0; trial < 12; ++trial) {
      test::random_truth(rng, truth);
      test::warm_fairness(rng, users, trial == 0 ? 0 : 1 + trial * 3, fairness);
      candidate(truth, rng.uniform(0.02, 0.6), solver, a);
      expected.evaluate(truth, a, &fairness);
      std::vector<double> delivered_qoe(users), qoe(users, 0.0);
      for (int k = 0; k < users; ++k) {
        delivered_qoe[k] = model::delivered_qoe(p, truth.tiles[k], a.resolution[k]);
      }
      double paying = 0;
      penalty_by_copies(p, expected.delivery_probabilities(), delivered_qoe, fairness, 1e-9, 0,
                        1.0, qoe, paying);
      EXPECT_EQ(expected.hfqoe_penalty_probability(), paying) << "trial " << trial;
      some_split |= paying > 1e-6 && paying < 1 - 1e-6;
    }
  }
  EXPECT_TRUE(some_split);  // the penalty is decided leaf by leaf, not all or nothing
}

// Past 16 users, subtrees whose penalty the bounds decide are counted whole:
// the same probability as the full walk (without pruning, to the rounding of
// summing leaves instead of one node), with and without the penalty in play.
TEST(ExpectedReward, BoundedSubtreesGiveTheFullWalksPenaltyProbability) {
  const int users = 18;  // 2 undecided levels above kBoundedSubtreeUsers
  static_assert(ExpectedReward::kBoundedSubtreeUsers < users);
  int decided_whole = 0;
  for (const FairnessHorizon horizon : {FairnessHorizon::kRun, FairnessHorizon::kRound}) {
    Config c = test::oracle_config(users);
    c.system.hfqoe_horizon = horizon;
    const model::SystemParams p(c.system);
    SlotOracle solver(p);
    ExpectedReward expected(p, 0.0);
    model::HorizonFairness fairness(users, horizon, c.system.hfqoe_window_slots);
    Rng rng(11);
    model::SlotConditions truth(users);
    model::Allocation a(users);
    for (int trial = 0; trial < 6; ++trial) {
      test::random_truth(rng, truth);
      test::warm_fairness(rng, users, trial < 2 ? 1 + trial : 40 * trial, fairness);
      candidate(truth, rng.uniform(0.05, 0.6), solver, a);
      expected.evaluate(truth, a, &fairness);
      std::vector<double> delivered_qoe(users), qoe(users, 0.0);
      for (int k = 0; k < users; ++k) {
        delivered_qoe[k] = model::delivered_qoe(p, truth.tiles[k], a.resolution[k]);
      }
      double paying = 0;
      penalty_by_copies(p, expected.delivery_probabilities(), delivered_qoe, fairness, 0.0, 0,
                        1.0, qoe, paying);
      EXPECT_NEAR(expected.hfqoe_penalty_probability(), paying, 1e-12) << "trial " << trial;
      decided_whole += paying < 1e-12 || paying > 1 - 1e-12;
    }
  }
  EXPECT_GT(decided_whole, 0);
}

double total(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}

TEST(RiskPlanner, NeverExpectsLessThanItsFallbackAndKeepsTheBudgets) {
  const Config c = test::oracle_config(4);
  const model::SystemParams p(c.system);
  for (bool per_user : {false, true}) {
    RiskPlannerOptions o;
    o.per_user_risks = per_user;
    RiskPlanner planner(p, OracleOptions{}, o);
    ExpectedReward expected(p);
    model::HorizonFairness fairness(4, c.system.hfqoe_horizon, c.system.hfqoe_window_slots);
    Rng rng(5);
    model::SlotConditions truth(4);
    model::Allocation twok(4), out(4);
    baseline::average_shares(p, twok);
    for (auto& r : twok.resolution) r = {4.0 / 9, 4.0 / 9, 4.0 / 9};
    double gain = 0;
    for (int trial = 0; trial < 40; ++trial) {
      test::random_truth(rng, truth);
      test::warm_fairness(rng, 4, 20, fairness);
      const model::Allocation* fallbacks[] = {&twok};
      planner.plan(truth, &fairness, fallbacks, out);
      const double e_twok = expected.evaluate(truth, twok, &fairness);
      const double e_out = expected.evaluate(truth, out, &fairness);
      EXPECT_DOUBLE_EQ(e_out, planner.stats().expected_reward);
      EXPECT_GE(e_out, e_twok) << "trial " << trial;
      EXPECT_LE(total(out.bandwidth_hz), c.system.bandwidth_max_hz * (1 + 1e-12));
      EXPECT_LE(total(out.cpu_hz), c.system.cpu_max_hz * (1 + 1e-12));
      EXPECT_EQ(planner.stats().solves, per_user ? 6 + 4 * 5 : 6);
      gain += e_out - e_twok;
    }
    EXPECT_GT(gain / 40, 0.5) << "the planner should beat 2K in expectation by a margin";
  }
}

TEST(RiskPolicies, DecideDoesNotAllocateAfterWarmUp) {
  for (int users : {4, 16}) {
    Config c = test::oracle_config(users);
    c.system.slots_per_round = 20;
    Rng rng(9);
    auto trace = std::make_shared<gaze::AttentionTrace>();
    trace->users = users;
    trace->slots = 100;
    for (int i = 0; i < users * 100; ++i) {
      const auto n3 = static_cast<std::uint16_t>(rng.uniform_index(5));
      const auto n2 = static_cast<std::uint16_t>(4 + rng.uniform_index(10));
      trace->counts.push_back({static_cast<std::uint16_t>(16 - n2 - n3), n2, n3});
    }
    env::DtecEnv env(c, trace);
    env.reset(1);
    ExpectedRewardPolicy causal(c, env);
    ExpectedRewardPolicy dt_opt(c);
    EXPECT_EQ(causal.name(), "causal");
    EXPECT_EQ(dt_opt.name(), "dt-opt");
    model::Allocation a(users), b(users);
    const int warm = 5, end = users > 4 ? 12 : 60;  // the causal bound costs ~0.5 s a slot at K = 16
    long during = 0;
    for (int s = 0; s < end; ++s) {
      if (s >= warm) {
        test::g_allocations = 0;
        test::g_count_allocations = true;
      }
      causal.decide(env, b);
      dt_opt.decide(env, a);
      test::g_count_allocations = false;
      if (s >= warm) during += test::g_allocations.load();
      env.step_allocation(a);
    }
    EXPECT_EQ(during, 0) << "K = " << users;
  }
}

}  // namespace
}  // namespace dtec::oracle
