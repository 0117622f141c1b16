#include "dtec/model/equations.hpp"

#include <cmath>
#include <limits>

namespace dtec::model {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double tile_bits(double resolution, double tile_bits_max) { return resolution * tile_bits_max; }

double level_gop_bits(int tiles_at_level, double tile_bits, int frames_per_gop) {
  return static_cast<double>(tiles_at_level) * tile_bits * static_cast<double>(frames_per_gop);
}

double gop_bits(const std::array<double, kLevels>& level_bits) {
  return level_bits[0] + level_bits[1] + level_bits[2];
}

double psnr_db(bool delivered, double epsilon1) {
  const double mse = delivered ? 0.0 : 1.0;
  return 10.0 * std::log10((1.0 + epsilon1) / (mse + epsilon1));
}

double qoe(double psnr_db, const gaze::TileCounts& tiles,
           const std::array<double, kLevels>& tile_bits, double tile_bits_th) {
  const double n = static_cast<double>(tiles[0] + tiles[1] + tiles[2]);
  double perception = 0.0;
  for (int a = 0; a < kLevels; ++a) {
    if (tiles[a] == 0) continue;  // a level without tiles adds nothing (avoids 0·ln 0)
    perception += (a + 1) * (tiles[a] / n) * std::log(tile_bits[a] / tile_bits_th);
  }
  return psnr_db * perception;
}

double rate_bps(double bandwidth_hz, double tx_power_w, double channel_gain, double distance_m,
                double path_loss_exponent, double interference_w, double noise_w) {
  const double received_w = tx_power_w * channel_gain * std::pow(distance_m, -path_loss_exponent);
  return bandwidth_hz * std::log2(1.0 + received_w / (interference_w + noise_w));
}

double effective_amount(double nominal, double bias_fraction) {
  return (1.0 - bias_fraction) * nominal;
}

double download_latency_s(double gop_bits, double compression_ratio, double rate_bps,
                          double rate_bias_bps) {
  const double effective = rate_bps - rate_bias_bps;
  if (!(effective > 0.0)) return kInf;
  return gop_bits / (compression_ratio * effective);
}

double render_workload_cycles(const std::array<double, kLevels>& level_bits,
                              const std::array<double, kLevels>& cycles_per_bit,
                              double workload_scale) {
  return workload_scale * (level_bits[0] * cycles_per_bit[0] + level_bits[1] * cycles_per_bit[1] +
                           level_bits[2] * cycles_per_bit[2]);
}

double render_latency_s(double workload_cycles, double cpu_hz, double cpu_bias_hz) {
  const double effective = cpu_hz - cpu_bias_hz;
  if (!(effective > 0.0)) return kInf;
  return workload_cycles / effective;
}

double total_latency_s(double download_s, double render_s) { return download_s + render_s; }

double hf_qoe(double sigma, double highest_qoe, double lowest_qoe) {
  const double range = highest_qoe - lowest_qoe;
  if (!(range > 0.0)) return 1.0;
  return 1.0 - 2.0 * sigma / range;
}

double qoe_spread(std::span<const double> mean_qoe_per_user) {
  if (mean_qoe_per_user.empty()) return 0.0;
  double mean = 0.0;
  for (double q : mean_qoe_per_user) mean += q;
  mean /= static_cast<double>(mean_qoe_per_user.size());
  double var = 0.0;
  for (double q : mean_qoe_per_user) var += (q - mean) * (q - mean);
  return std::sqrt(var / static_cast<double>(mean_qoe_per_user.size()));
}

int qoe_penalty(double qoe, double qoe_th) { return qoe >= qoe_th ? 0 : 1; }

int hfqoe_penalty(double hfqoe, double hfqoe_th) { return hfqoe >= hfqoe_th ? 0 : 1; }

double reward(double qoe_sum, int qoe_penalties, int hfqoe_penalty, double penalty_qoe,
              double penalty_hfqoe) {
  return qoe_sum - penalty_qoe * qoe_penalties - penalty_hfqoe * hfqoe_penalty;
}

double noise_w(double noise_dbm, bool per_hz, double bandwidth_hz) {
  const double w = std::pow(10.0, (noise_dbm - 30.0) / 10.0);
  return per_hz ? w * bandwidth_hz : w;
}

}  // namespace dtec::model
