#include "dtec/twin/digital_twin.hpp"

#include <gtest/gtest.h>

#include "../support/trace_fixture.hpp"

namespace dtec::twin {
namespace {

TEST(Twin, PerfectAndLaggedAttention) {
  Config c = default_config();
  c.system.slots_per_round = 10;
  const model::SystemParams p(c.system);
  world::PhysicalWorld w(p, c.world, test::table3_trace(4, 100), 1);
  DigitalTwin perfect(p, c.twin);
  c.twin.attention_prediction = AttentionPrediction::kLag;
  c.twin.attention_lag_slots = 3;
  DigitalTwin lagged(p, c.twin);
  perfect.begin_round(2, w.attention());
  lagged.begin_round(2, w.attention());
  for (int t = 20; t < 30; ++t) {
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(perfect.tiles(t, k), w.attention_data(t, k));
      EXPECT_EQ(lagged.tiles(t, k), w.attention_data(t - 3, k));
    }
  }
  EXPECT_THROW(perfect.tiles(30, 0), std::out_of_range);
}

/// Four users with equal shares of Table III's budgets.
model::Allocation equal_shares() {
  model::Allocation a(4);
  for (int k = 0; k < 4; ++k) {
    a.resolution[k] = {0.2, 0.4, 1};
    a.bandwidth_hz[k] = 2.5e6;
    a.cpu_hz[k] = 3.75e9;
  }
  return a;
}

TEST(Twin, BiasEstimateIsThePreviousRoundsMeanFeedback) {
  Config c = default_config();
  c.system.slots_per_round = 10;
  const model::SystemParams p(c.system);
  world::PhysicalWorld w(p, c.world, test::table3_trace(4, 100), 1);
  DigitalTwin twin(p, c.twin);
  twin.begin_round(0, w.attention());
  EXPECT_EQ(twin.rate_bias_estimate(0), 0.0);  // no feedback yet
  const model::Allocation a = equal_shares();
  model::SlotOutcome out(4);
  double rate_sum = 0, cpu_sum = 0;
  for (int t = 0; t < 10; ++t) {
    w.begin_slot(t);
    w.execute(a, out);
    twin.record_feedback(w.feedback());
    rate_sum += w.rate_bias_fraction(1);
    cpu_sum += w.cpu_bias_fraction(1);
  }
  twin.begin_round(1, w.attention());
  EXPECT_NEAR(twin.rate_bias_estimate(1), rate_sum / 10, 1e-15);
  EXPECT_NEAR(twin.cpu_bias_estimate(1), cpu_sum / 10, 1e-15);

  c.twin.bias_estimator = BiasEstimator::kNone;
  DigitalTwin blind(p, c.twin);
  blind.record_feedback(w.feedback());
  blind.begin_round(1, w.attention());
  EXPECT_EQ(blind.rate_bias_estimate(1), 0.0);
}

// The EWMA estimator follows every slot's feedback at once, ρ̂ ← ρ̂ + w(ρ − ρ̂)
// from 0, and a round's start leaves it where it is (w = 1: the last slot).
TEST(Twin, EwmaBiasEstimatorFollowsEverySlot) {
  Config c = default_config();
  c.system.slots_per_round = 10;
  const model::SystemParams p(c.system);
  world::PhysicalWorld w(p, c.world, test::table3_trace(4, 100), 1);
  c.twin.bias_estimator = BiasEstimator::kEwma;
  c.twin.bias_ewma_weight = 0.25;
  DigitalTwin ewma(p, c.twin);
  c.twin.bias_ewma_weight = 1.0;
  DigitalTwin last(p, c.twin);
  ewma.begin_round(0, w.attention());
  last.begin_round(0, w.attention());
  const model::Allocation a = equal_shares();
  model::SlotOutcome out(4);
  double expected = 0;
  for (int t = 0; t < 10; ++t) {
    w.begin_slot(t);
    w.execute(a, out);
    ewma.record_feedback(w.feedback());
    last.record_feedback(w.feedback());
    expected += 0.25 * (w.rate_bias_fraction(2) - expected);
    ASSERT_NEAR(ewma.rate_bias_estimate(2), expected, 1e-15);
    ASSERT_EQ(last.cpu_bias_estimate(2), w.cpu_bias_fraction(2));
  }
  ewma.begin_round(1, w.attention());
  EXPECT_NEAR(ewma.rate_bias_estimate(2), expected, 1e-15);
}

/// A world on Table III's tiles (rounds of 10 slots) and its twin, synced at
/// the start of round 0, whose channel gain estimate is `gain_estimate`.
struct TwinAtRoundZero {
  explicit TwinAtRoundZero(double gain_estimate)
      : c(config(gain_estimate)), p(c.system), w(p, c.world, test::table3_trace(4, 100), 1),
        twin(p, c.twin) {
    twin.begin_round(0, w.attention());
  }
  static Config config(double gain_estimate) {
    Config c = default_config();
    c.system.slots_per_round = 10;
    c.twin.channel_gain_estimate = gain_estimate;
    return c;
  }
  Config c;
  model::SystemParams p;
  world::PhysicalWorld w;
  DigitalTwin twin;
};

TEST(Twin, PredictsWithTheGainEstimateAndItsBiases) {
  TwinAtRoundZero setup(0.8);
  const model::SystemParams& p = setup.p;
  world::PhysicalWorld& w = setup.w;
  DigitalTwin& twin = setup.twin;
  model::Allocation a(4);
  for (int k = 0; k < 4; ++k) {
    a.resolution[k] = {0.25, 0.5, 1};
    a.bandwidth_hz[k] = 2e6 + k * 1e5;
    a.cpu_hz[k] = 3e9 + k * 1e8;
  }
  model::SlotOutcome out(4);
  twin.predict(3, a, out);
  for (int k = 0; k < 4; ++k) {
    const auto e = model::evaluate_user(p, k, w.attention_data(3, k), a.resolution[k],
                                        a.bandwidth_hz[k], a.cpu_hz[k], 0.8, 0, 0);
    EXPECT_DOUBLE_EQ(out.users[k].t_total_s, e.t_total_s);
    EXPECT_DOUBLE_EQ(twin.expected_rate_bps(k, a.bandwidth_hz[k]), e.rate_bps);
  }
}

TEST(Twin, PredictIsEvaluateSlotOfItsConditions) {
  TwinAtRoundZero setup(0.9);
  const model::SystemParams& p = setup.p;
  world::PhysicalWorld& w = setup.w;
  DigitalTwin& twin = setup.twin;
  const model::Allocation a = equal_shares();
  model::SlotOutcome out(4), want(4);
  for (int t = 0; t < 10; ++t) {
    w.begin_slot(t);
    w.execute(a, out);
    twin.record_feedback(w.feedback());
  }
  twin.begin_round(1, w.attention());  // nonzero bias estimates from here
  model::SlotConditions cond;
  twin.conditions(12, cond);
  ASSERT_EQ(cond.users(), 4);
  EXPECT_EQ(cond.bias_unit, model::BiasUnit::kFraction);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(cond.tiles[k], twin.tiles(12, k));
    EXPECT_EQ(cond.channel_gain[k], 0.9);
    EXPECT_EQ(cond.rate_bias[k], twin.rate_bias_estimate(k));
    EXPECT_EQ(cond.cpu_bias[k], twin.cpu_bias_estimate(k));
    EXPECT_GT(cond.rate_bias[k], 0.0);
  }
  model::evaluate_slot(p, cond, a, want);
  twin.predict(12, a, out);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(out.users[k].t_total_s, want.users[k].t_total_s);
    EXPECT_EQ(out.users[k].qoe, want.users[k].qoe);
    EXPECT_EQ(twin.expected_cpu_hz(k, a.cpu_hz[k]),
              model::effective_amount(a.cpu_hz[k], twin.cpu_bias_estimate(k)));
  }
  EXPECT_EQ(out.qoe_sum, want.qoe_sum);
}

}  // namespace
}  // namespace dtec::twin
