// Composed slot model: properties over random inputs and the resolution
// optimiser against a brute-force grid.
#include "dtec/model/system.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dtec/util/rng.hpp"

namespace dtec::model {
namespace {

gaze::TileCounts random_tiles(Rng& rng) {
  gaze::TileCounts t{0, 0, 0};
  t[2] = static_cast<std::uint16_t>(1 + rng.uniform_index(3));
  t[1] = static_cast<std::uint16_t>(rng.uniform_index(16 - t[2] + 1));
  t[0] = static_cast<std::uint16_t>(16 - t[1] - t[2]);
  return t;
}

TEST(System, DistancesFromSectionIVA) {
  const SystemParams p(default_config().system);
  ASSERT_EQ(p.distance_m.size(), 4u);
  EXPECT_DOUBLE_EQ(p.distance_m[0], std::sqrt(23.0 * 23 + 1));
  EXPECT_DOUBLE_EQ(p.distance_m[1], 20.0);
  EXPECT_DOUBLE_EQ(p.distance_m[2], std::sqrt(125.0));
}

TEST(System, DistancesOfPlacedUsers) {
  // K = 2: the first two listed users; K = 8 under extend_uniform: the
  // placement rule's positions (docs/model.md, "Scenario").
  SystemConfig c = default_config().system;
  c.users = 2;
  const SystemParams two(c);
  ASSERT_EQ(two.distance_m.size(), 2u);
  EXPECT_DOUBLE_EQ(two.distance_m[0], std::sqrt(23.0 * 23 + 1));
  EXPECT_DOUBLE_EQ(two.distance_m[1], 20.0);
  c.users = 8;
  c.user_placement = UserPlacement::kExtendUniform;
  const SystemParams eight(c);
  const auto placed = placed_user_positions_m(c);
  ASSERT_EQ(eight.distance_m.size(), 8u);
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_DOUBLE_EQ(eight.distance_m[k], std::hypot(placed[k][0], placed[k][1])) << k;
  }
}

TEST(System, QoeIncreasesWithResolution) {
  const SystemParams p(default_config().system);
  Rng rng(1);
  for (int i = 0; i < 1000; ++i) {
    const auto t = random_tiles(rng);
    const double r1 = rng.uniform(0.125, 0.25), r2 = rng.uniform(0.25, 0.5);
    const double d1 = rng.uniform(0, 0.25 - r1), d2 = rng.uniform(0, 0.5 - r2);
    // Generous resources so that both are delivered.
    const auto lo = evaluate_user(p, 0, t, {r1, r2, 1}, 1e9, 1e12, 1, 0, 0);
    const auto hi = evaluate_user(p, 0, t, {r1 + d1, r2 + d2, 1}, 1e9, 1e12, 1, 0, 0);
    ASSERT_TRUE(lo.delivered && hi.delivered);
    EXPECT_GE(hi.qoe, lo.qoe);
    if (t[0] > 0 && d1 > 1e-6) {
      EXPECT_GT(hi.qoe, lo.qoe);
    }
  }
}

TEST(System, LatencyDecreasesWithBandwidthAndCpu) {
  const SystemParams p(default_config().system);
  Rng rng(2);
  for (int i = 0; i < 1000; ++i) {
    const auto t = random_tiles(rng);
    const int k = static_cast<int>(rng.uniform_index(4));
    const std::array<double, 3> r{rng.uniform(0.125, 0.25), rng.uniform(0.25, 0.5), 1};
    const double b = rng.uniform(1e5, 5e6), f = rng.uniform(1e8, 7e9), h = rng.exponential();
    const auto base = evaluate_user(p, k, t, r, b, f, h, 0, 0);
    const auto more_b = evaluate_user(p, k, t, r, b * 1.5, f, h, 0, 0);
    const auto more_f = evaluate_user(p, k, t, r, b, f * 1.5, h, 0, 0);
    EXPECT_LT(more_b.t_download_s, base.t_download_s);
    EXPECT_DOUBLE_EQ(more_b.t_render_s, base.t_render_s);
    EXPECT_LT(more_f.t_render_s, base.t_render_s);
    EXPECT_LT(more_b.t_total_s, base.t_total_s);
    EXPECT_LT(more_f.t_total_s, base.t_total_s);
  }
}

TEST(System, LatencyIsLinearInResolution) {
  const SystemParams p(default_config().system);
  const gaze::TileCounts t{4, 11, 1};
  const std::array<double, 3> r{0.2, 0.3, 1.0};
  const double rate = user_rate_bps(p, 1, 2.5e6, 1.0);
  const auto o = evaluate_user(p, 1, t, r, 2.5e6, 3.75e9, 1.0, 0.1 * rate, 0.2e9);
  const auto c = latency_per_resolution(p, t, 0.9 * rate, 3.55e9);
  EXPECT_NEAR(c[0] * r[0] + c[1] * r[1] + c[2] * r[2], o.t_total_s, 1e-12);
}

TEST(System, MaxQoeResolutionsBeatsGridSearch) {
  const SystemParams p(default_config().system);
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const auto t = random_tiles(rng);
    const double rate = rng.uniform(3e7, 2e8), cpu = rng.uniform(2e9, 6e9);
    const auto c = latency_per_resolution(p, t, rate, cpu);
    const double lat_lo = c[0] * 0.125 + c[1] * 0.25 + c[2];
    const double lat_hi = c[0] * 0.25 + c[1] * 0.5 + c[2];
    const double budget = rng.uniform(lat_lo * 0.95, lat_hi * 1.05);
    bool feasible = false;
    const auto r = max_qoe_resolutions(p, t, rate, cpu, budget, &feasible);
    const double psnr = psnr_db(true, 1.0);
    auto q = [&](double r1, double r2) {
      return qoe(psnr, t, {r1 * p.config.tile_bits_max, r2 * p.config.tile_bits_max,
                           p.config.tile_bits_max},
                 p.config.tile_bits_th);
    };
    if (budget < lat_lo) {
      EXPECT_FALSE(feasible);
      EXPECT_DOUBLE_EQ(r[0], 0.125);
      EXPECT_DOUBLE_EQ(r[1], 0.25);
      continue;
    }
    ASSERT_TRUE(feasible);
    EXPECT_LE(c[0] * r[0] + c[1] * r[1] + c[2] * r[2], budget * (1 + 1e-12));
    EXPECT_GE(r[0], 0.125);
    EXPECT_LE(r[0], 0.25);
    EXPECT_GE(r[1], 0.25);
    EXPECT_LE(r[1], 0.5);
    double best = -1e300;
    for (int a = 0; a <= 400; ++a) {
      for (int b = 0; b <= 400; ++b) {
        const double r1 = 0.125 + 0.125 * a / 400, r2 = 0.25 + 0.25 * b / 400;
        if (c[0] * r1 + c[1] * r2 + c[2] <= budget) best = std::max(best, q(r1, r2));
      }
    }
    EXPECT_GE(q(r[0], r[1]), best - 1e-9) << "slot " << i;
  }
}

}  // namespace
}  // namespace dtec::model
