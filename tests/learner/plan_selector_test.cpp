// The plan selector: the twin's belief until dt-opt's plan on the learner's
// own belief, executed on a probe share of the plan slots, measures better
// (the gate's rule: from half the window on, the 95% CI of the rounds' mean
// difference above 0), the twin's again once the mean falls to 0; a new run
// starts untrusted; a checkpoint carries its state and its draws.
#include "dtec/learner/plan_selector.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "../support/stepped_env.hpp"

namespace dtec::learner {
namespace {

constexpr int kUsers = 4;

/// One slot behind a closed gate, priced the same every time: the
/// selector's y is the physical reward minus a constant.
struct Slots : test::SteppedEnv {
  DecidedSlot slot{config, 8, kUsers};
  Rng noise{7, 1};
  Slots() : SteppedEnv(kUsers, 50) {
    env.twin().conditions(env.slot(), slot.view);
    slot.measured_gain = slot.view.channel_gain;
    slot.measured_rate_bias = slot.view.rate_bias;
    slot.proposal_executed = false;
    slot.own_belief = true;
    env.map_action(std::vector<float>(4 * kUsers, 0.0f), slot.twin_plan);  // y's constant
  }
  /// A round of 100 slots, each executing the plan the selector trusts or,
  /// where it probes, the other; the own belief's plan scores `advantage`
  /// more, both with unit noise. The share of slots that executed the own plan.
  double round(PlanSelector& s, double advantage) {
    int own = 0;
    for (int i = 0; i < 100; ++i) {
      slot.own_trusted = s.trusts_own();
      slot.plan_probe = s.probes();
      const bool executes_own = slot.own_trusted != slot.plan_probe;
      own += executes_own ? 1 : 0;
      slot.physical_reward = 50.0 + (executes_own ? advantage : 0.0) + noise.normal();
      s.record(slot);
    }
    s.end_round();
    return own / 100.0;
  }
};

TEST(PlanSelector, TrustsTheOwnBeliefOnlyOnceItsPlanMeasuresBetter) {
  Slots t;
  const LearnerConfig learner = t.config.agent.gated.learner;  // a window of 20 rounds
  PlanSelector s(t.config, learner, 1);
  double share = 0;
  for (int r = 0; r < 9; ++r) share += t.round(s, 1.0);
  EXPECT_FALSE(s.trusts_own()) << "it decides from half its window (10 rounds) on";
  EXPECT_NEAR(share / 9, learner.gate_probe_share, 0.03) << "untrusted: only the probes";
  t.round(s, 1.0);
  EXPECT_TRUE(s.trusts_own());
  EXPECT_NEAR(s.mean_advantage(), 1.0, 0.3);
  share = 0;
  for (int r = 0; r < 10; ++r) share += t.round(s, 1.0);
  EXPECT_NEAR(share / 10, 1 - learner.gate_probe_share, 0.03) << "trusted: all but the probes";
  // Worse from now on: untrusted once the window's mean falls to 0.
  int rounds = 0;
  while (s.trusts_own() && rounds < 40) {
    t.round(s, -1.0);
    ++rounds;
  }
  EXPECT_FALSE(s.trusts_own());
  EXPECT_GE(rounds, 5) << "a mean of +1 does not fall to 0 at once";
  // Slots that executed neither plan (the learner's action, or the guard's) count for nothing.
  PlanSelector fresh(t.config, learner, 1);
  t.slot.proposal_executed = true;
  for (int r = 0; r < 20; ++r) t.round(fresh, 5.0);
  EXPECT_FALSE(fresh.trusts_own());
  t.slot.proposal_executed = false;
  s.reset();
  EXPECT_FALSE(s.trusts_own());
  EXPECT_EQ(s.mean_advantage(), 0);
}

TEST(PlanSelector, AnOwnBeliefThatPlansWorseIsNeverTrusted) {
  Slots t;
  PlanSelector s(t.config, t.config.agent.gated.learner, 2);
  for (int r = 0; r < 40; ++r) {
    t.round(s, -0.5);
    ASSERT_FALSE(s.trusts_own()) << "round " << r;
  }
  EXPECT_LT(s.mean_advantage(), 0);
}

TEST(PlanSelector, ACheckpointCarriesItsStateAndItsDraws) {
  Slots t;
  const LearnerConfig learner = t.config.agent.gated.learner;
  PlanSelector a(t.config, learner, 3);
  for (int r = 0; r < 12; ++r) t.round(a, 0.8);
  for (int i = 0; i < 30; ++i) {  // a round in progress
    t.slot.plan_probe = a.probes();
    a.record(t.slot);
  }
  std::stringstream saved;
  a.save(saved);
  PlanSelector b(t.config, learner, 99);
  b.load(saved);
  EXPECT_EQ(b.trusts_own(), a.trusts_own());
  const Rng::State noise = t.noise.state();
  Slots u;
  u.noise.set_state(noise);
  for (int r = 0; r < 15; ++r) {
    ASSERT_EQ(t.round(a, r % 2 == 0 ? -0.4 : 0.6), u.round(b, r % 2 == 0 ? -0.4 : 0.6));
    ASSERT_EQ(a.trusts_own(), b.trusts_own()) << "round " << r;
    ASSERT_EQ(a.mean_advantage(), b.mean_advantage()) << "round " << r;
  }
  std::stringstream torn(saved.str().substr(0, 10));
  PlanSelector c(t.config, learner, 3);
  EXPECT_ANY_THROW(c.load(torn));
}

}  // namespace
}  // namespace dtec::learner
