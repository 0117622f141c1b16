#include "dtec/world/physical_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "../support/trace_fixture.hpp"

namespace dtec::world {
namespace {

TEST(World, FadingIsUnitMeanExponentialAndBiasesStayInRange) {
  Config c = default_config();
  c.world.rate_regime_rate_per_slot = 0.01;
  c.world.cpu_regime_rate_per_slot = 0.01;
  c.world.rate_bias_noise_std = 0.2;  // large noise: the clamp must hold
  const model::SystemParams p(c.system);
  PhysicalWorld w(p, c.world, test::table3_trace(4, 50000), 7);
  double sum = 0, sum_sq = 0;
  int n = 0;
  for (int t = 0; t < 50000; ++t) {
    w.begin_slot(t);
    for (int k = 0; k < 4; ++k) {
      const double h = w.channel_gain(k);
      ASSERT_GT(h, 0.0);
      sum += h;
      sum_sq += h * h;
      ++n;
      ASSERT_GE(w.rate_bias_fraction(k), 0.0);
      ASSERT_LE(w.rate_bias_fraction(k), c.world.bias_max);
      ASSERT_GE(w.cpu_bias_fraction(k), 0.0);
      ASSERT_LE(w.cpu_bias_fraction(k), c.world.bias_max);
    }
  }
  const double mean = sum / n, var = sum_sq / n - mean * mean;
  EXPECT_NEAR(mean, 1.0, 0.01);  // Exp(1): mean 1, variance 1; σ/√n ≈ 0.002
  EXPECT_NEAR(var, 1.0, 0.03);
}

TEST(World, DriftFollowsItsRegime) {
  Config c = default_config();
  c.world.rate_regime_rate_per_slot = 0;
  c.world.cpu_regime_rate_per_slot = 0;
  c.world.rate_bias_mean = 0.07;
  c.world.rate_bias_noise_std = 0.01;
  const model::SystemParams p(c.system);
  PhysicalWorld w(p, c.world, test::table3_trace(4, 40000), 3);
  double sum = 0, sum_sq = 0;
  for (int t = 0; t < 40000; ++t) {
    w.begin_slot(t);
    sum += w.rate_bias_fraction(0);
    sum_sq += w.rate_bias_fraction(0) * w.rate_bias_fraction(0);
  }
  const double mean = sum / 40000, sd = std::sqrt(sum_sq / 40000 - mean * mean);
  EXPECT_NEAR(mean, 0.07, 0.003);
  EXPECT_NEAR(sd, 0.01, 0.002);
}

TEST(World, StreamsAreIndependent) {
  // Changing the CPU drift's parameters must not change the fading draws.
  Config a = default_config(), b = default_config();
  b.world.cpu_regime_rate_per_slot = 0.5;
  b.world.cpu_bias_noise_std = 0.05;
  const model::SystemParams pa(a.system), pb(b.system);
  PhysicalWorld wa(pa, a.world, test::table3_trace(4, 100), 5);
  PhysicalWorld wb(pb, b.world, test::table3_trace(4, 100), 5);
  for (int t = 0; t < 100; ++t) {
    wa.begin_slot(t);
    wb.begin_slot(t);
    for (int k = 0; k < 4; ++k) {
      ASSERT_EQ(wa.channel_gain(k), wb.channel_gain(k));
      ASSERT_EQ(wa.rate_bias_fraction(k), wb.rate_bias_fraction(k));
    }
  }
}

TEST(World, ExecuteUsesTrueGainAndBiases) {
  const Config c = default_config();
  const model::SystemParams p(c.system);
  PhysicalWorld w(p, c.world, test::table3_trace(4, 10), 5);
  w.begin_slot(0);
  model::Allocation a(4);
  for (int k = 0; k < 4; ++k) {
    a.resolution[k] = {0.2, 0.4, 1.0};
    a.bandwidth_hz[k] = 2.5e6;
    a.cpu_hz[k] = 3.75e9;
  }
  model::SlotOutcome out(4);
  w.execute(a, out);
  for (int k = 0; k < 4; ++k) {
    const double h = w.channel_gain(k);
    const double rate = model::user_rate_bps(p, k, 2.5e6, h);
    const auto expected = model::evaluate_user(p, k, w.tiles(k), a.resolution[k], 2.5e6, 3.75e9, h,
                                               w.rate_bias_fraction(k) * rate,
                                               w.cpu_bias_fraction(k) * 3.75e9);
    EXPECT_DOUBLE_EQ(out.users[k].t_total_s, expected.t_total_s);
    EXPECT_DOUBLE_EQ(w.feedback().rate_bias_fraction[k], w.rate_bias_fraction(k));
  }
}

TEST(World, ExecuteIsEvaluateSlotOfItsConditions) {
  const Config c = default_config();
  const model::SystemParams p(c.system);
  PhysicalWorld w(p, c.world, test::table3_trace(4, 30), 5);
  model::Allocation a(4);
  model::SlotConditions cond;
  model::SlotOutcome out(4), want(4);
  for (int t = 0; t < 30; ++t) {
    w.begin_slot(t);
    for (int k = 0; k < 4; ++k) {
      a.resolution[k] = {0.125 + 0.004 * t, 0.25 + 0.008 * k, 1.0};
      a.bandwidth_hz[k] = 1e6 + 2e5 * ((k + t) % 4);
      a.cpu_hz[k] = 2e9 + 5e8 * ((k * t) % 3);
    }
    w.conditions(cond);
    ASSERT_EQ(cond.users(), 4);
    EXPECT_EQ(cond.bias_unit, model::BiasUnit::kFraction);
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(cond.tiles[k], w.tiles(k));
      EXPECT_EQ(cond.channel_gain[k], w.channel_gain(k));
      EXPECT_EQ(cond.rate_bias[k], w.rate_bias_fraction(k));
      EXPECT_EQ(cond.cpu_bias[k], w.cpu_bias_fraction(k));
    }
    model::evaluate_slot(p, cond, a, want);
    w.execute(a, out);
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(out.users[k].t_total_s, want.users[k].t_total_s);
      EXPECT_EQ(out.users[k].qoe, want.users[k].qoe);
      EXPECT_EQ(w.feedback().channel_gain[k], cond.channel_gain[k]);
      EXPECT_EQ(w.feedback().cpu_bias_fraction[k], cond.cpu_bias[k]);
    }
    EXPECT_EQ(out.qoe_sum, want.qoe_sum);
  }
}

TEST(World, StateRoundTripContinuesIdentically) {
  const Config c = default_config();
  const model::SystemParams p(c.system);
  PhysicalWorld a(p, c.world, test::table3_trace(4, 200), 5);
  for (int t = 0; t < 100; ++t) a.begin_slot(t);
  PhysicalWorld b(p, c.world, test::table3_trace(4, 200), 99);
  std::stringstream bytes;
  bin::ArchiveWriter out(bytes, "test");
  a.save_state(out);
  bin::ArchiveReader in(bytes, "test");
  b.load_state(in);
  for (int t = 100; t < 200; ++t) {
    a.begin_slot(t);
    b.begin_slot(t);
    ASSERT_EQ(a.channel_gain(2), b.channel_gain(2));
    ASSERT_EQ(a.cpu_bias_fraction(1), b.cpu_bias_fraction(1));
  }
}

TEST(World, SlotsMustAdvanceInOrder) {
  const Config c = default_config();
  const model::SystemParams p(c.system);
  PhysicalWorld w(p, c.world, test::table3_trace(4, 3), 5);
  EXPECT_THROW(w.begin_slot(1), std::logic_error);
  w.begin_slot(0);
  w.begin_slot(1);
  w.begin_slot(2);
  EXPECT_THROW(w.begin_slot(3), std::out_of_range);
}

}  // namespace
}  // namespace dtec::world
