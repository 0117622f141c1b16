// Each equation against values worked out by hand here (docs/equations.md).
#include "dtec/model/equations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "dtec/model/fairness.hpp"
#include "dtec/model/system.hpp"

namespace dtec::model {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kBmax = 12441600, kBth = 460800;

TEST(Content, TileAndGopBits) {
  EXPECT_DOUBLE_EQ(tile_bits(4.0 / 9.0, kBmax), 5529600.0);  // 2560·1440/16·24
  EXPECT_DOUBLE_EQ(tile_bits(0.125, kBmax), 1555200.0);
  EXPECT_DOUBLE_EQ(level_gop_bits(13, 5529600.0, 16), 13 * 5529600.0 * 16);
  EXPECT_DOUBLE_EQ(gop_bits({1.0, 2.0, 4.0}), 7.0);
}

TEST(Psnr, TwoValues) {
  EXPECT_NEAR(psnr_db(true, 1.0), 3.0103, 1e-4);  // 10·log10(2)
  EXPECT_DOUBLE_EQ(psnr_db(false, 1.0), 0.0);     // 10·log10(2/2)
}

TEST(Qoe, HandValue) {
  // (0,13,3) at 2K: 3.0103 · (2·13 + 3·3)/16 · ln(12).
  const double b = 5529600.0;
  const double expected = 10 * std::log10(2.0) * 35.0 / 16.0 * std::log(12.0);
  EXPECT_NEAR(qoe(psnr_db(true, 1.0), {0, 13, 3}, {b, b, b}, kBth), expected, 1e-12);
  EXPECT_NEAR(expected, 16.363, 1e-3);
  EXPECT_DOUBLE_EQ(qoe(psnr_db(false, 1.0), {0, 13, 3}, {b, b, b}, kBth), 0.0);
}

TEST(Qoe, TableIIIFirstSlotTwoKBaselineSumsTo5236) {
  // The calibration anchor (docs/model.md): Σ_k QoE_k = 52.36.
  const gaze::TileCounts users[4] = {{0, 13, 3}, {4, 11, 1}, {7, 8, 1}, {11, 4, 1}};
  const double b = tile_bits(4.0 / 9.0, kBmax);
  double sum = 0;
  for (const auto& t : users) sum += qoe(psnr_db(true, 1.0), t, {b, b, b}, kBth);
  EXPECT_NEAR(sum, 52.36, 0.005);
}

TEST(Rate, HandValue) {
  // User 1 of Section IV-A at B = 2.5 MHz: d = √(23² + 1²), α = 4, σ² = −174 dBm.
  const double d = std::sqrt(23.0 * 23.0 + 1.0);
  const double noise = std::pow(10.0, (-174.0 - 30.0) / 10.0);
  EXPECT_NEAR(noise, 3.98107e-21, 1e-25);
  const double snr = 1.0 / (d * d * d * d) / noise;
  EXPECT_NEAR(rate_bps(2.5e6, 1.0, 1.0, d, 4.0, 0.0, noise), 2.5e6 * std::log2(1 + snr), 1e-3);
  EXPECT_NEAR(rate_bps(2.5e6, 1.0, 1.0, d, 4.0, 0.0, noise) / 1e6, 124.17, 0.01);
  EXPECT_DOUBLE_EQ(noise_w(-174, false, 5e6), noise);
  EXPECT_DOUBLE_EQ(noise_w(-174, true, 5e6), noise * 5e6);
}

TEST(Latency, DownloadRenderTotal) {
  EXPECT_DOUBLE_EQ(download_latency_s(1e6, 300, 1e6, 0), 1.0 / 300);
  EXPECT_DOUBLE_EQ(download_latency_s(1e6, 300, 2e6, 1e6), 1.0 / 300);
  EXPECT_EQ(download_latency_s(1e6, 300, 1e6, 1e6), kInf);
  EXPECT_EQ(download_latency_s(1e6, 300, 1e6, 2e6), kInf);
  EXPECT_DOUBLE_EQ(render_workload_cycles({1, 2, 3}, {800, 900, 1000}, 0.5),
                   0.5 * (800 + 1800 + 3000));
  EXPECT_DOUBLE_EQ(render_latency_s(3e9, 4e9, 1e9), 1.0);
  EXPECT_EQ(render_latency_s(3e9, 1e9, 1e9), kInf);
  EXPECT_DOUBLE_EQ(total_latency_s(0.04, 0.09), 0.13);
}

TEST(Fairness, CornerCases) {
  EXPECT_DOUBLE_EQ(hf_qoe(0.0, 5.0, 5.0), 1.0);  // H = L
  EXPECT_DOUBLE_EQ(hf_qoe(2.0, 16.0, 8.0), 0.5);
  const std::vector<double> two{10.0, 14.0};
  EXPECT_DOUBLE_EQ(qoe_spread(two), 2.0);
  const std::vector<double> one{7.0};
  EXPECT_DOUBLE_EQ(qoe_spread(one), 0.0);
}

TEST(Fairness, TrackerRunHorizon) {
  HorizonFairness f(2, FairnessHorizon::kRun, 1);
  EXPECT_DOUBLE_EQ(f.value(), 1.0);
  const std::vector<double> s1{10.0, 10.0};
  EXPECT_DOUBLE_EQ(f.update(s1), 1.0);  // H = L = 10
  const std::vector<double> s2{8.0, 16.0};
  // means (9, 13) → σ = 2; H = 16, L = 8 → 1 − 4/8.
  EXPECT_DOUBLE_EQ(f.update(s2), 0.5);
  const std::vector<double> s3{16.0, 8.0};
  // means (34/3, 34/3) → σ = 0.
  EXPECT_DOUBLE_EQ(f.update(s3), 1.0);
  EXPECT_DOUBLE_EQ(f.highest(), 16.0);
  EXPECT_DOUBLE_EQ(f.lowest(), 8.0);
}

TEST(Fairness, OneUserIsAlwaysFair) {
  HorizonFairness f(1, FairnessHorizon::kRun, 1);
  for (double q : {3.0, 12.0, 0.0}) {
    const std::vector<double> s{q};
    EXPECT_DOUBLE_EQ(f.update(s), 1.0);
  }
}

TEST(Fairness, WindowForgetsAndRoundResets) {
  HorizonFairness w(2, FairnessHorizon::kWindow, 2);
  const std::vector<double> a{0.0, 20.0}, b{10.0, 10.0};
  w.update(a);
  w.update(b);
  EXPECT_DOUBLE_EQ(w.lowest(), 0.0);
  w.update(b);  // the (0, 20) slot left the window
  EXPECT_DOUBLE_EQ(w.lowest(), 10.0);
  EXPECT_DOUBLE_EQ(w.value(), 1.0);

  HorizonFairness r(2, FairnessHorizon::kRound, 1);
  r.update(a);
  EXPECT_DOUBLE_EQ(r.value(), 0.0);  // σ = 10, H − L = 20
  r.begin_round();
  EXPECT_DOUBLE_EQ(r.update(b), 1.0);
}

TEST(Penalties, AndReward) {
  EXPECT_EQ(qoe_penalty(9.8645, 9.8645), 0);
  EXPECT_EQ(qoe_penalty(9.86, 9.8645), 1);
  EXPECT_EQ(hfqoe_penalty(0.97, 0.97), 0);
  EXPECT_EQ(hfqoe_penalty(0.5, 0.97), 1);
  EXPECT_DOUBLE_EQ(reward(52.36, 1, 1, 2.0, 2.0), 48.36);
  EXPECT_DOUBLE_EQ(reward(52.36, 0, 0, 2.0, 2.0), 52.36);
}

}  // namespace
}  // namespace dtec::model
