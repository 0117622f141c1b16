// The deployment gate: closed (dt-opt's plan) until the learner's measured
// outcome is better with 95% confidence, open then, closed again once its
// mean advantage falls to 0; a probe share of the slots always executes the
// other plan; its state survives a checkpoint.
#include "dtec/learner/deployment_gate.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include "../support/trace_fixture.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/learner/planned_risk.hpp"

namespace dtec::learner {
namespace {

constexpr int kUsers = 4;

/// One slot of a twin's view, priced the same every time: the gate's y is
/// the physical reward minus a constant, so its d is the two plans' offsets.
struct Slots {
  Config config = default_config();
  env::DtecEnv env{config, test::table3_trace(kUsers, 50)};
  DecidedSlot slot{config, 8, kUsers};
  Rng noise{7, 1};
  LearnerConfig learner = config.agent.gated.learner;
  Slots() {
    env.reset(3);
    env.twin().conditions(env.slot(), slot.view);
    slot.measured_gain = slot.view.channel_gain;
    slot.measured_rate_bias = slot.view.rate_bias;
    env.map_action(std::vector<float>(4 * kUsers, 0.0f), slot.baseline);
  }
  /// A round of 100 slots; the learner's action scores `advantage` more
  /// than dt-opt's plan, both with unit noise. The share of slots that
  /// executed the learner's action.
  double round(DeploymentGate& gate, double advantage) {
    int learner = 0;
    for (int i = 0; i < 100; ++i) {
      slot.proposal_executed = gate.learner_executes();
      learner += slot.proposal_executed ? 1 : 0;
      slot.physical_reward = 50.0 + (slot.proposal_executed ? advantage : 0.0) + noise.normal();
      gate.record(slot);
    }
    gate.end_round();
    return learner / 100.0;
  }
};

TEST(DeploymentGate, StartsClosedAndOpensOnlyOnEvidenceThatTheLearnerIsBetter) {
  Slots s;
  DeploymentGate gate(s.learner, model::SystemParams(s.config.system), 1);
  EXPECT_FALSE(gate.open());
  double share = 0;
  for (int r = 0; r < 9; ++r) share += s.round(gate, 1.0);
  EXPECT_FALSE(gate.open()) << "it decides from half its window (10 rounds) on";
  EXPECT_NEAR(share / 9, s.learner.gate_probe_share, 0.03) << "closed: only the probes";
  s.round(gate, 1.0);
  EXPECT_TRUE(gate.open()) << "an advantage of 1 against unit noise: mean " << gate.mean_advantage()
                           << " ± " << gate.advantage_ci95();
  EXPECT_NEAR(gate.mean_advantage(), 1.0, 0.3);
  share = 0;
  for (int r = 0; r < 10; ++r) share += s.round(gate, 1.0);
  EXPECT_TRUE(gate.open());
  EXPECT_NEAR(share / 10, 1 - s.learner.gate_probe_share, 0.03) << "open: dt-opt's plan probed";
}

TEST(DeploymentGate, AWorseLearnerStaysBehindItAndAFallingOneIsWithdrawn) {
  Slots s;
  DeploymentGate worse(s.learner, model::SystemParams(s.config.system), 2);
  for (int r = 0; r < 200; ++r) {
    s.round(worse, -0.2);
    ASSERT_FALSE(worse.open()) << "round " << r;
  }
  DeploymentGate falling(s.learner, model::SystemParams(s.config.system), 3);
  for (int r = 0; r < 20; ++r) s.round(falling, 1.0);
  ASSERT_TRUE(falling.open());
  int rounds = 0;
  while (falling.open() && rounds < 40) {
    s.round(falling, -1.0);
    ++rounds;
  }
  EXPECT_FALSE(falling.open());
  EXPECT_LE(rounds, 11) << "closed once the window's mean is no longer above 0";
}

TEST(DeploymentGate, ACheckpointCarriesItsStateAndItsDraws) {
  Slots s;
  DeploymentGate a(s.learner, model::SystemParams(s.config.system), 4);
  for (int r = 0; r < 12; ++r) s.round(a, 0.5);
  for (int i = 0; i < 37; ++i) {  // mid-round
    s.slot.proposal_executed = a.learner_executes();
    s.slot.physical_reward = 50.0;
    a.record(s.slot);
  }
  std::stringstream bytes;
  a.save(bytes);
  DeploymentGate b(s.learner, model::SystemParams(s.config.system), 99);
  b.load(bytes);
  EXPECT_EQ(b.open(), a.open());
  EXPECT_EQ(b.mean_advantage(), a.mean_advantage());
  for (int i = 0; i < 500; ++i) {
    const bool x = a.learner_executes();
    ASSERT_EQ(b.learner_executes(), x) << "draw " << i;
    s.slot.proposal_executed = x;
    s.slot.physical_reward = 50.0 + (x ? 0.3 : 0.0) + 0.01 * (i % 7);
    a.record(s.slot);
    b.record(s.slot);
    if (i % 100 == 62) {
      a.end_round();
      b.end_round();
      ASSERT_EQ(b.open(), a.open());
      ASSERT_EQ(b.mean_advantage(), a.mean_advantage());
    }
  }
  std::stringstream truncated(bytes.str().substr(0, 20));
  EXPECT_ANY_THROW(b.load(truncated));
}

// A slot its hfQoE guard gave to dt-opt is not one of its randomised
// comparisons: recording it changes nothing, however it scored.
TEST(DeploymentGate, ItDoesNotRecordTheSlotsItsHfqoeGuardDecided) {
  Slots s;
  const model::SystemParams params(s.config.system);
  DeploymentGate plain(s.learner, params, 4);
  DeploymentGate guarded(s.learner, params, 4);
  for (int r = 0; r < 20; ++r) {
    for (int i = 0; i < 100; ++i) {
      s.slot.proposal_executed = plain.learner_executes();
      ASSERT_EQ(guarded.learner_executes(), s.slot.proposal_executed) << "the same draws";
      s.slot.guarded = false;
      s.slot.physical_reward = 50.0 + (s.slot.proposal_executed ? 1.0 : 0.0) + s.noise.normal();
      plain.record(s.slot);
      guarded.record(s.slot);
      s.slot.guarded = true;
      s.slot.proposal_executed = false;
      s.slot.physical_reward = -1e6;
      guarded.record(s.slot);
    }
    plain.end_round();
    guarded.end_round();
    ASSERT_EQ(guarded.open(), plain.open()) << "round " << r;
    ASSERT_EQ(guarded.mean_advantage(), plain.mean_advantage()) << "round " << r;
  }
  EXPECT_TRUE(plain.open());
}

// A slot that executed dt-opt's plan labels the learner's own action by its
// eq. (13) on the measured view, whatever the executed plan scored.
TEST(DeploymentGate, ASlotThatExecutedDtOptsPlanLabelsTheLearnersActionInHindsight) {
  Slots s;
  PlannedRiskSolve planned(s.config);
  planned.new_slot();
  s.slot.baseline = planned.at(s.slot.view);
  s.env.map_action(std::vector<float>(4 * kUsers, 0.5f), s.slot.proposed);
  const auto label = make_reward_label(s.learner, model::SystemParams(s.config.system),
                                       s.config.twin, planned);
  oracle::SlotEvaluator evaluator{model::SystemParams(s.config.system)};
  model::SlotConditions scratch(kUsers);
  const double hindsight = measured_reward(evaluator, scratch, s.slot, s.slot.proposed) -
                           measured_reward(evaluator, scratch, s.slot, s.slot.baseline);
  s.slot.proposal_executed = false;
  s.slot.executed = s.slot.baseline;
  s.slot.physical_reward = 1e6;  // the plan's outcome: not the learner's action's
  EXPECT_DOUBLE_EQ(label->value(s.slot), hindsight);
  EXPECT_NE(hindsight, 0.0) << "the two allocations differ";
  s.slot.proposal_executed = true;
  s.slot.executed = s.slot.proposed;
  s.slot.physical_reward = 40.0;
  EXPECT_DOUBLE_EQ(label->value(s.slot),
                   40.0 - measured_reward(evaluator, scratch, s.slot, s.slot.baseline));
}

// A learner with a channel belief of its own is tested against, and behind a
// closed gate executes, dt-opt's plan on the belief its plan selector
// trusts: the twin's until the own belief's plan measures better.
TEST(DeploymentGate, ItsPlanIsDtOptsOnTheBeliefThePlanSelectorTrusts) {
  Slots s;
  PlannedRiskSolve planned(s.config);
  planned.new_slot();
  const model::Allocation on_view = planned.at(s.slot.view);
  s.env.map_action(std::vector<float>(4 * kUsers, 0.5f), s.slot.twin_plan);
  s.env.map_action(std::vector<float>(4 * kUsers, -0.5f), s.slot.own_plan);
  const auto label = make_reward_label(s.learner, model::SystemParams(s.config.system),
                                       s.config.twin, planned);
  s.slot.own_belief = true;
  label->decided(s.slot);
  EXPECT_EQ(s.slot.baseline.bandwidth_hz, s.slot.twin_plan.bandwidth_hz);
  EXPECT_EQ(s.slot.baseline.resolution, s.slot.twin_plan.resolution);
  s.slot.own_trusted = true;
  label->decided(s.slot);
  EXPECT_EQ(s.slot.baseline.bandwidth_hz, s.slot.own_plan.bandwidth_hz);
  EXPECT_EQ(s.slot.baseline.resolution, s.slot.own_plan.resolution);
  s.slot.own_belief = false;  // the twin's belief: dt-opt's plan on the view
  label->decided(s.slot);
  EXPECT_EQ(s.slot.baseline.bandwidth_hz, on_view.bandwidth_hz);
  EXPECT_EQ(s.slot.baseline.resolution, on_view.resolution);
}

// Where the twin's attention lags the world's, the gate's labels wait for the
// round's end and price the slot on its own tiles, from the report of the
// slot the lag later; the last slots of a round, whose reports come with the
// next, keep the tiles they were decided on. Without the gate nothing waits.
TEST(DeploymentGate, ALaggedTwinsCounterfactualLabelIsPricedOnTheSlotsReportedTiles) {
  Config config = default_config();
  config.twin.attention_prediction = AttentionPrediction::kLag;
  config.twin.attention_lag_slots = 2;
  env::DtecEnv env(config, test::table3_trace(kUsers, 100));
  env.reset(3);
  PlannedRiskSolve planned(config);
  const model::SystemParams params(config.system);
  const auto label = make_reward_label(config.agent.gated.learner, params, config.twin, planned);
  ASSERT_TRUE(label->waits_for_round_end());
  EXPECT_FALSE(
      make_reward_label(config.agent.feedback.learner, params, config.twin, planned)
          ->waits_for_round_end())
      << "feedback's labels are the executed slots': they need no hindsight";

  // A round of decisions, each on the tiles its report carried: slot i's
  // report is {i + 1, 2, 3}, so slot t's own tiles are {t + 3, 2, 3}.
  std::vector<DecidedSlot> round;
  round.reserve(static_cast<std::size_t>(config.system.slots_per_round));
  for (int i = 0; i < config.system.slots_per_round; ++i) {
    DecidedSlot& slot = round.emplace_back(config, 8, kUsers);
    env.twin().conditions(env.slot(), slot.view);
    slot.slot = 100 + i;  // the second round
    slot.view.tiles.assign(kUsers, {static_cast<std::uint16_t>(i + 1), 2, 3});
    planned.new_slot();
    label->decided(slot);
  }
  for (DecidedSlot& slot : round) label->round_ended(env, slot);
  for (int i = 0; i < config.system.slots_per_round; ++i) {
    const auto own = static_cast<std::uint16_t>(i + 2 < 100 ? i + 3 : i + 1);
    for (const auto& t : round[static_cast<std::size_t>(i)].view.tiles) {
      ASSERT_EQ(t, (gaze::TileCounts{own, 2, 3}))
          << "slot " << i
          << (i + 2 < 100 ? ": its report's tiles" : ": its report is the next round's");
    }
  }
}

}  // namespace
}  // namespace dtec::learner
