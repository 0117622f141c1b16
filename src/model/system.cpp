#include "dtec/model/system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dtec::model {

SystemParams::SystemParams(const SystemConfig& c) : config(c) {
  // The listed positions, and under extend_uniform the drawn ones beyond.
  for (const auto& u : placed_user_positions_m(c)) {
    distance_m.push_back(std::hypot(u[0] - c.bs_position_m[0], u[1] - c.bs_position_m[1]));
  }
  noise_total_w = noise_w(c.noise_dbm, false, 0.0);
}

double SystemParams::noise_w_for(double bandwidth_hz) const {
  return config.noise_mode == NoiseMode::kPsd ? noise_w(config.noise_dbm, true, bandwidth_hz)
                                              : noise_total_w;
}

double SystemParams::resolution_lo(int a) const {
  return a == 0 ? config.resolution_sd_range[0]
                : (a == 1 ? config.resolution_hd_range[0] : config.resolution_uhd);
}

double SystemParams::resolution_hi(int a) const {
  return a == 0 ? config.resolution_sd_range[1]
                : (a == 1 ? config.resolution_hd_range[1] : config.resolution_uhd);
}

double user_rate_bps(const SystemParams& p, int k, double bandwidth_hz, double channel_gain) {
  const SystemConfig& c = p.config;
  return rate_bps(bandwidth_hz, c.tx_power_w, channel_gain, p.distance_m[static_cast<std::size_t>(k)],
                  c.path_loss_exponent, c.interference_w, p.noise_w_for(bandwidth_hz));
}

namespace {

/// Eqs. (2)–(4), (6)–(8) for one user whose rate R_k (eq. 5) is known.
UserOutcome user_outcome(const SystemParams& p, const gaze::TileCounts& tiles,
                         const std::array<double, kLevels>& resolution, double rate,
                         double cpu_hz, double rate_bias_bps, double cpu_bias_hz) {
  const SystemConfig& c = p.config;
  std::array<double, kLevels> bits{};
  std::array<double, kLevels> level_bits{};
  for (int a = 0; a < kLevels; ++a) {
    bits[a] = tile_bits(resolution[a], c.tile_bits_max);
    level_bits[a] = level_gop_bits(tiles[a], bits[a], c.frames_per_gop);
  }
  UserOutcome o;
  o.gop_bits = gop_bits(level_bits);
  o.rate_bps = rate;
  o.t_download_s = download_latency_s(o.gop_bits, c.compression_ratio, o.rate_bps, rate_bias_bps);
  o.t_render_s = render_latency_s(
      render_workload_cycles(level_bits, c.cycles_per_bit, c.render_workload_scale), cpu_hz,
      cpu_bias_hz);
  o.t_total_s = total_latency_s(o.t_download_s, o.t_render_s);
  o.delivered = o.t_total_s <= c.deadline_s;
  o.psnr_db = psnr_db(o.delivered, c.psnr_epsilon);
  o.qoe = qoe(o.psnr_db, tiles, bits, c.tile_bits_th);
  return o;
}

}  // namespace

UserOutcome evaluate_user(const SystemParams& p, int k, const gaze::TileCounts& tiles,
                          const std::array<double, kLevels>& resolution, double bandwidth_hz,
                          double cpu_hz, double channel_gain, double rate_bias_bps,
                          double cpu_bias_hz) {
  return user_outcome(p, tiles, resolution, user_rate_bps(p, k, bandwidth_hz, channel_gain),
                      cpu_hz, rate_bias_bps, cpu_bias_hz);
}

void summarise(const SystemParams& p, SlotOutcome& out) {
  out.qoe_sum = 0;
  out.qoe_penalties = 0;
  for (const UserOutcome& u : out.users) {
    out.qoe_sum += u.qoe;
    out.qoe_penalties += qoe_penalty(u.qoe, p.config.qoe_th);
  }
}

void evaluate_slot(const SystemParams& p, const SlotConditions& conditions,
                   const Allocation& allocation, SlotOutcome& out) {
  const int users = p.users();
  if (conditions.users() != users || allocation.users() != users) {
    throw std::invalid_argument("model::evaluate_slot: conditions or allocation not for " +
                                std::to_string(users) + " users");
  }
  if (static_cast<int>(out.users.size()) != users) out.users.resize(static_cast<std::size_t>(users));
  const bool fraction = conditions.bias_unit == BiasUnit::kFraction;
  for (int k = 0; k < users; ++k) {
    const double rate =
        user_rate_bps(p, k, allocation.bandwidth_hz[k], conditions.channel_gain[k]);
    const double cpu = allocation.cpu_hz[k];
    // A fraction becomes ΔR_k = ρ·R_k and Δf_k = ρ·f_k of this allocation.
    const double rate_bias = fraction ? conditions.rate_bias[k] * rate : conditions.rate_bias[k];
    const double cpu_bias = fraction ? conditions.cpu_bias[k] * cpu : conditions.cpu_bias[k];
    out.users[k] = user_outcome(p, conditions.tiles[k], allocation.resolution[k], rate, cpu,
                                rate_bias, cpu_bias);
  }
  summarise(p, out);
}

LatencyCoefficients latency_coefficients(const SystemParams& p, const gaze::TileCounts& tiles) {
  const SystemConfig& c = p.config;
  LatencyCoefficients l;
  for (int a = 0; a < kLevels; ++a) {
    // One unit of r at level a: its bits (eq. 6's G_k before ω) and their
    // cycles (eq. 7's workload with the calibration κ).
    l.bits_per_r[a] = level_gop_bits(tiles[a], c.tile_bits_max, c.frames_per_gop);
    l.cycles_per_r[a] = l.bits_per_r[a] * c.cycles_per_bit[a] * c.render_workload_scale;
  }
  return l;
}

std::array<double, kLevels> latency_per_resolution(const SystemParams& p,
                                                   const gaze::TileCounts& tiles,
                                                   double effective_rate_bps,
                                                   double effective_cpu_hz) {
  const SystemConfig& c = p.config;
  const LatencyCoefficients l = latency_coefficients(p, tiles);
  std::array<double, kLevels> coef{};
  for (int a = 0; a < kLevels; ++a) {
    coef[a] = l.bits_per_r[a] / (c.compression_ratio * effective_rate_bps) +
              l.cycles_per_r[a] / effective_cpu_hz;
  }
  return coef;
}

std::array<double, kLevels> max_qoe_resolutions(const SystemParams& p,
                                                const gaze::TileCounts& tiles,
                                                double effective_rate_bps,
                                                double effective_cpu_hz, double latency_budget_s,
                                                bool* feasible) {
  std::array<double, kLevels> lo{}, hi{};
  for (int a = 0; a < kLevels; ++a) {
    lo[a] = p.resolution_lo(a);
    hi[a] = p.resolution_hi(a);
  }
  auto set_feasible = [&](bool f) {
    if (feasible) *feasible = f;
  };
  if (!(effective_rate_bps > 0) || !(effective_cpu_hz > 0)) {
    set_feasible(false);
    return lo;
  }
  const auto coef = latency_per_resolution(p, tiles, effective_rate_bps, effective_cpu_hz);
  auto latency = [&](const std::array<double, kLevels>& r) {
    return coef[0] * r[0] + coef[1] * r[1] + coef[2] * r[2];
  };
  if (latency(hi) <= latency_budget_s) {
    set_feasible(true);
    return hi;
  }
  if (latency(lo) > latency_budget_s) {
    set_feasible(false);
    return lo;
  }
  // r_a(ν) = clamp(w_a / (ν·coef_a), lo_a, hi_a), w_a = a·N_a (eq. 3's weight);
  // latency(r(ν)) falls as ν grows. Bisect ν in log space.
  auto at = [&](double nu) {
    std::array<double, kLevels> r = hi;
    for (int a = 0; a < kLevels - 1; ++a) {
      if (tiles[a] == 0 || coef[a] <= 0) continue;
      const double w = (a + 1) * static_cast<double>(tiles[a]);
      r[a] = std::clamp(w / (nu * coef[a]), lo[a], hi[a]);
    }
    return r;
  };
  double nu_lo = std::numeric_limits<double>::max(), nu_hi = 0;
  for (int a = 0; a < kLevels - 1; ++a) {
    if (tiles[a] == 0 || coef[a] <= 0) continue;
    const double w = (a + 1) * static_cast<double>(tiles[a]);
    nu_lo = std::min(nu_lo, w / (coef[a] * hi[a]));
    nu_hi = std::max(nu_hi, w / (coef[a] * lo[a]));
  }
  for (int i = 0; i < 200 && nu_hi > nu_lo * (1 + 1e-14); ++i) {
    const double mid = std::sqrt(nu_lo * nu_hi);
    if (latency(at(mid)) <= latency_budget_s) {
      nu_hi = mid;
    } else {
      nu_lo = mid;
    }
  }
  set_feasible(true);
  return at(nu_hi);
}

}  // namespace dtec::model
