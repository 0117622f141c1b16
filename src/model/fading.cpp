#include "dtec/model/fading.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace dtec::model {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double delivery_gain_threshold(const SystemParams& p, const SlotConditions& c, int k,
                               const Allocation& a) {
  const SystemConfig& s = p.config;
  const auto u = static_cast<std::size_t>(k);
  const gaze::TileCounts& tiles = c.tiles[u];
  const auto& r = a.resolution[u];
  std::array<double, kLevels> level_bits{};
  for (int l = 0; l < kLevels; ++l) {
    level_bits[l] = level_gop_bits(tiles[l], tile_bits(r[l], s.tile_bits_max), s.frames_per_gop);
  }
  const double g = gop_bits(level_bits);
  const bool fraction = c.bias_unit == BiasUnit::kFraction;
  const double cpu = a.cpu_hz[u];
  const double render_s =
      render_latency_s(render_workload_cycles(level_bits, s.cycles_per_bit, s.render_workload_scale),
                       cpu, fraction ? c.cpu_bias[u] * cpu : c.cpu_bias[u]);
  if (!(render_s <= s.deadline_s)) return kInf;
  if (g <= 0) return 0.0;
  const double slack_s = s.deadline_s - render_s;
  if (!(slack_s > 0)) return kInf;
  // Eq. (6): G/(ω·R_eff) ≤ slack ⇔ R_eff ≥ G/(ω·slack); R_eff = (1 − ρ)·R or R − ΔR.
  const double needed_effective_bps = g / (s.compression_ratio * slack_s);
  double needed_bps = 0;
  if (fraction) {
    if (!(c.rate_bias[u] < 1.0)) return kInf;
    needed_bps = needed_effective_bps / (1.0 - c.rate_bias[u]);
  } else {
    needed_bps = needed_effective_bps + c.rate_bias[u];
  }
  const double b = a.bandwidth_hz[u];
  if (!(b > 0)) return kInf;
  // Eq. (5) solved for h: R = B·log2(1 + P·h·d^−α/(I + σ²)).
  const double snr = std::expm1(std::log(2.0) * needed_bps / b);
  const double path_gain = s.tx_power_w * std::pow(p.distance_m[u], -s.path_loss_exponent);
  return snr * (s.interference_w + p.noise_w_for(b)) / path_gain;
}

double delivery_probability(const SystemParams& p, const SlotConditions& c, int k,
                            const Allocation& a) {
  return c.fading->survival(k, delivery_gain_threshold(p, c, k, a));
}

double delivered_qoe(const SystemParams& p, const gaze::TileCounts& tiles,
                     const std::array<double, kLevels>& resolution) {
  const SystemConfig& s = p.config;
  std::array<double, kLevels> bits{};
  for (int l = 0; l < kLevels; ++l) bits[l] = tile_bits(resolution[l], s.tile_bits_max);
  return qoe(psnr_db(true, s.psnr_epsilon), tiles, bits, s.tile_bits_th);
}

}  // namespace dtec::model
