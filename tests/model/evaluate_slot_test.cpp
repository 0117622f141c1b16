// model::evaluate_slot, the one slot evaluator of the world, the twin, the
// oracle and `dtec eval`: bit for bit eqs. (2)–(8) per user in both bias
// units, and allocation-free once its outcome is sized. Also the linear
// latency coefficients and the effective amount.
#include <gtest/gtest.h>

#include <stdexcept>

#include "../support/allocation_counter.hpp"
#include "dtec/model/latency_coefficients.hpp"
#include "dtec/model/system.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::model {
namespace {

void random_slot(Rng& rng, const SystemParams& p, BiasUnit unit, SlotConditions& c,
                 Allocation& a) {
  c.bias_unit = unit;
  for (int k = 0; k < p.users(); ++k) {
    const auto n3 = static_cast<std::uint16_t>(rng.uniform_index(5));
    const auto n2 = static_cast<std::uint16_t>(rng.uniform_index(16 - n3 + 1));
    c.tiles[k] = {static_cast<std::uint16_t>(16 - n2 - n3), n2, n3};
    c.channel_gain[k] = rng.exponential();
    a.bandwidth_hz[k] = rng.uniform(0.5e6, 4e6);
    a.cpu_hz[k] = rng.uniform(1e9, 6e9);
    a.resolution[k] = {rng.uniform(0.1, 0.3), rng.uniform(0.2, 0.6), 1.0};
    if (unit == BiasUnit::kFraction) {
      c.rate_bias[k] = rng.uniform(0.0, 0.3);
      c.cpu_bias[k] = rng.uniform(0.0, 0.3);
    } else {
      c.rate_bias[k] = rng.uniform(-1e7, 1e8);
      c.cpu_bias[k] = rng.uniform(-1e8, 1e9);
    }
  }
  if (unit == BiasUnit::kAbsolute) c.rate_bias[0] = 1e12;  // rate below the bias: T = +∞
}

void expect_same(const UserOutcome& got, const UserOutcome& want) {
  EXPECT_EQ(got.rate_bps, want.rate_bps);
  EXPECT_EQ(got.gop_bits, want.gop_bits);
  EXPECT_EQ(got.t_download_s, want.t_download_s);
  EXPECT_EQ(got.t_render_s, want.t_render_s);
  EXPECT_EQ(got.t_total_s, want.t_total_s);
  EXPECT_EQ(got.delivered, want.delivered);
  EXPECT_EQ(got.psnr_db, want.psnr_db);
  EXPECT_EQ(got.qoe, want.qoe);
}

Config config_with(NoiseMode mode) {
  Config c = default_config();
  c.system.noise_mode = mode;
  return c;
}

TEST(EvaluateSlot, FractionsBiasTheAllocatedRateAndCpuBitForBit) {
  for (NoiseMode mode : {NoiseMode::kTotal, NoiseMode::kPsd}) {
    const SystemParams p(config_with(mode).system);
    Rng rng(4);
    SlotConditions c(p.users());
    Allocation a(p.users());
    SlotOutcome out(p.users());
    for (int i = 0; i < 200; ++i) {
      random_slot(rng, p, BiasUnit::kFraction, c, a);
      evaluate_slot(p, c, a, out);
      SlotOutcome want(p.users());
      for (int k = 0; k < p.users(); ++k) {
        // ΔR_k = ρ_R·R_k and Δf_k = ρ_f·f_k, as docs/model.md defines them.
        const double rate = user_rate_bps(p, k, a.bandwidth_hz[k], c.channel_gain[k]);
        want.users[k] = evaluate_user(p, k, c.tiles[k], a.resolution[k], a.bandwidth_hz[k],
                                      a.cpu_hz[k], c.channel_gain[k], c.rate_bias[k] * rate,
                                      c.cpu_bias[k] * a.cpu_hz[k]);
        expect_same(out.users[k], want.users[k]);
      }
      summarise(p, want);
      EXPECT_EQ(out.qoe_sum, want.qoe_sum);
      EXPECT_EQ(out.qoe_penalties, want.qoe_penalties);
    }
  }
}

TEST(EvaluateSlot, AbsoluteBiasesAreUsedAsGiven) {
  const SystemParams p(default_config().system);
  Rng rng(5);
  SlotConditions c(p.users());
  Allocation a(p.users());
  SlotOutcome out;  // sized by the call
  for (int i = 0; i < 100; ++i) {
    random_slot(rng, p, BiasUnit::kAbsolute, c, a);
    evaluate_slot(p, c, a, out);
    ASSERT_EQ(out.users.size(), static_cast<std::size_t>(p.users()));
    for (int k = 0; k < p.users(); ++k) {
      expect_same(out.users[k],
                  evaluate_user(p, k, c.tiles[k], a.resolution[k], a.bandwidth_hz[k], a.cpu_hz[k],
                                c.channel_gain[k], c.rate_bias[k], c.cpu_bias[k]));
    }
    EXPECT_EQ(out.users[0].t_download_s, std::numeric_limits<double>::infinity());
    EXPECT_FALSE(out.users[0].delivered);
  }
}

TEST(EvaluateSlot, RejectsConditionsOrAllocationForOtherUsers) {
  const SystemParams p(default_config().system);
  SlotOutcome out(p.users());
  EXPECT_THROW(evaluate_slot(p, SlotConditions(3), Allocation(p.users()), out),
               std::invalid_argument);
  EXPECT_THROW(evaluate_slot(p, SlotConditions(p.users()), Allocation(5), out),
               std::invalid_argument);
}

TEST(EvaluateSlot, AllocatesNothingOnceTheOutcomeIsSized) {
  const SystemParams p(default_config().system);
  Rng rng(6);
  SlotConditions c(p.users());
  Allocation a(p.users());
  SlotOutcome out(p.users());
  random_slot(rng, p, BiasUnit::kFraction, c, a);
  test::CountAllocations count;
  for (int i = 0; i < 10; ++i) evaluate_slot(p, c, a, out);
  EXPECT_EQ(count.count(), 0);
}

TEST(LatencyCoefficients, AreTheLinearTermsOfEqs6And7) {
  const SystemParams p(default_config().system);
  const SystemConfig& s = p.config;
  Rng rng(7);
  SlotConditions c(p.users());
  Allocation a(p.users());
  for (int i = 0; i < 100; ++i) {
    random_slot(rng, p, BiasUnit::kFraction, c, a);
    for (int k = 0; k < p.users(); ++k) {
      const LatencyCoefficients l = latency_coefficients(p, c.tiles[k]);
      const double rate = user_rate_bps(p, k, a.bandwidth_hz[k], c.channel_gain[k]);
      const UserOutcome o = evaluate_user(p, k, c.tiles[k], a.resolution[k], a.bandwidth_hz[k],
                                          a.cpu_hz[k], c.channel_gain[k], 0, 0);
      double bits = 0, download = 0, render = 0;
      for (int lv = 0; lv < kLevels; ++lv) {
        bits += l.bits_per_r[lv] * a.resolution[k][lv];
        download += a.resolution[k][lv] * l.bits_per_r[lv] / (s.compression_ratio * rate);
        render += a.resolution[k][lv] * l.cycles_per_r[lv] / a.cpu_hz[k];
      }
      EXPECT_NEAR(bits, o.gop_bits, 1e-12 * o.gop_bits);
      EXPECT_NEAR(download, o.t_download_s, 1e-12 * o.t_download_s);
      EXPECT_NEAR(render, o.t_render_s, 1e-12 * o.t_render_s);
      // latency_per_resolution is built from them.
      const auto coef = latency_per_resolution(p, c.tiles[k], rate, a.cpu_hz[k]);
      for (int lv = 0; lv < kLevels; ++lv) {
        EXPECT_EQ(coef[lv], l.bits_per_r[lv] / (s.compression_ratio * rate) +
                                l.cycles_per_r[lv] / a.cpu_hz[k]);
      }
    }
  }
}

TEST(EffectiveAmount, LeavesOneMinusTheFraction) {
  EXPECT_EQ(effective_amount(8e7, 0.25), 6e7);
  EXPECT_EQ(effective_amount(3e9, 0.0), 3e9);
  EXPECT_EQ(effective_amount(3e9, 1.0), 0.0);
}

}  // namespace
}  // namespace dtec::model
