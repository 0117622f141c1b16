// The plan selector: the twin's belief until dt-opt's plan on the learner's
// own belief measures better in hindsight (the gate's rule: from half the
// window on, the 95% CI of the rounds' mean difference above 0), the twin's
// again once the mean falls to 0; a new run starts untrusted; a checkpoint
// carries its state.
#include "dtec/learner/plan_selector.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "../support/stepped_env.hpp"

namespace dtec::learner {
namespace {

constexpr int kUsers = 4;

/// One slot, its measured view the twin's; two allocations, one of which
/// scores more on it.
struct Slots : test::SteppedEnv {
  DecidedSlot slot{config, 8, kUsers};
  model::Allocation better{kUsers}, worse{kUsers};
  Slots() : SteppedEnv(kUsers, 50) {
    env.twin().conditions(env.slot(), slot.view);
    slot.measured_gain = slot.view.channel_gain;
    slot.measured_rate_bias = slot.view.rate_bias;
    PlannedRiskSolve planned(config);
    planned.new_slot();
    better = planned.at(slot.view);
    env.map_action(std::vector<float>(4 * kUsers, -0.8f), worse);
  }
  /// A round of 100 slots with the own belief's plan `own`, the twin's `twin`.
  void round(PlanSelector& s, const model::Allocation& own, const model::Allocation& twin) {
    slot.own_plan = own;
    slot.twin_plan = twin;
    for (int i = 0; i < 100; ++i) s.record(slot);
    s.end_round();
  }
};

TEST(PlanSelector, TrustsTheOwnBeliefOnlyOnceItsPlanMeasuresBetter) {
  Slots t;
  oracle::SlotEvaluator evaluator{model::SystemParams(t.config.system)};
  model::SlotConditions scratch(kUsers);
  ASSERT_GT(measured_reward(evaluator, scratch, t.slot, t.better),
            measured_reward(evaluator, scratch, t.slot, t.worse));
  const LearnerConfig learner = t.config.agent.gated.learner;  // a window of 20 rounds
  PlanSelector s(t.config, learner);
  for (int r = 0; r < 9; ++r) t.round(s, t.better, t.worse);
  EXPECT_FALSE(s.trusts_own()) << "it decides from half its window (10 rounds) on";
  t.round(s, t.better, t.worse);
  EXPECT_TRUE(s.trusts_own());
  EXPECT_GT(s.mean_advantage(), 0);
  // Worse from now on: trusted while the window's mean stays above 0.
  for (int r = 0; r < 9; ++r) t.round(s, t.worse, t.better);
  EXPECT_TRUE(s.trusts_own());
  t.round(s, t.worse, t.better);  // 10 rounds of each: a mean of 0, give or take rounding
  t.round(s, t.worse, t.better);
  EXPECT_FALSE(s.trusts_own()) << "the mean has fallen below 0";
  s.reset();
  EXPECT_FALSE(s.trusts_own());
  EXPECT_EQ(s.mean_advantage(), 0);
}

TEST(PlanSelector, AnOwnBeliefThatPlansWorseIsNeverTrusted) {
  Slots t;
  PlanSelector s(t.config, t.config.agent.gated.learner);
  for (int r = 0; r < 40; ++r) {
    t.round(s, t.worse, t.better);
    ASSERT_FALSE(s.trusts_own()) << "round " << r;
  }
  EXPECT_LT(s.mean_advantage(), 0);
}

TEST(PlanSelector, ACheckpointCarriesItsState) {
  Slots t;
  const LearnerConfig learner = t.config.agent.gated.learner;
  PlanSelector a(t.config, learner);
  for (int r = 0; r < 12; ++r) t.round(a, r % 3 == 0 ? t.worse : t.better, t.better);
  for (int i = 0; i < 30; ++i) a.record(t.slot);  // a round in progress
  std::stringstream saved;
  a.save(saved);
  PlanSelector b(t.config, learner);
  b.load(saved);
  EXPECT_EQ(b.trusts_own(), a.trusts_own());
  for (int r = 0; r < 15; ++r) {
    t.round(a, t.better, r % 2 == 0 ? t.worse : t.better);
    t.round(b, t.better, r % 2 == 0 ? t.worse : t.better);
    ASSERT_EQ(a.trusts_own(), b.trusts_own()) << "round " << r;
    ASSERT_EQ(a.mean_advantage(), b.mean_advantage()) << "round " << r;
  }
  std::stringstream torn(saved.str().substr(0, 10));
  PlanSelector c(t.config, learner);
  EXPECT_ANY_THROW(c.load(torn));
}

}  // namespace
}  // namespace dtec::learner
