#pragma once
/// The paper's system model (Section II), one function per equation. Pure
/// functions of plain numbers: no state, no allocation, no RL. Units are in
/// the names where they are not obvious.
#include <array>
#include <span>

#include "dtec/gaze/tile_counts.hpp"

namespace dtec::model {

/// Number of attention levels a ∈ {1, 2, 3} (SD, HD, UHD).
inline constexpr int kLevels = 3;

/// Sec. II-A: size of one tile at resolution r, b_{k,a} = r_{k,a} · b_max (bit).
double tile_bits(double resolution, double tile_bits_max);

/// Sec. II-A: data of one attention level in a GoP, g_{k,a} = N_{k,a} · b_{k,a} · F (bit).
double level_gop_bits(int tiles_at_level, double tile_bits, int frames_per_gop);

/// Sec. II-A: GoP size G_k = Σ_a g_{k,a} (bit).
double gop_bits(const std::array<double, kLevels>& level_bits);

/// Eq. (2) with the binary MSE of Sec. II-B: MSE = 0 when the FoV is
/// delivered (T_k ≤ T_th), 1 otherwise; PSNR = 10·log10((1+ε1)/(MSE+ε1)) (dB).
double psnr_db(bool delivered, double epsilon1);

/// Eq. (3): QoE_k = PSNR_k · Σ_a (a·N_{k,a}/N) · ln(b_{k,a}/b_th).
double qoe(double psnr_db, const gaze::TileCounts& tiles,
           const std::array<double, kLevels>& tile_bits, double tile_bits_th);

/// Eq. (5): R_k = B_k · log2(1 + P_k·h_k·d_k^{−α} / (I_k + σ²)) (bit/s).
double rate_bps(double bandwidth_hz, double tx_power_w, double channel_gain, double distance_m,
                double path_loss_exponent, double interference_w, double noise_w);

/// The real rate (1 − ρ_R,k)·R_k or the real CPU (1 − ρ_f,k)·f_k that a
/// bias fraction ρ leaves of a nominal amount (docs/model.md). The one place
/// a fraction is applied up front; evaluate_slot instead passes ΔR_k = ρ·R_k
/// to eq. (6) as R_k − ΔR_k, which rounds differently (SlotConditions).
double effective_amount(double nominal, double bias_fraction);

/// Eq. (6): T^d_k = G_k / (ω·(R_k − ΔR_k)) (s); +∞ when R_k ≤ ΔR_k.
double download_latency_s(double gop_bits, double compression_ratio, double rate_bps,
                          double rate_bias_bps);

/// Eq. (7)'s workload Σ_a g_{k,a}·c_a, times the calibration factor of
/// docs/model.md (cycles).
double render_workload_cycles(const std::array<double, kLevels>& level_bits,
                              const std::array<double, kLevels>& cycles_per_bit,
                              double workload_scale);

/// Eq. (7): T^r_k = Σ_a g_{k,a}·c_a / (f_k − Δf_k) (s); +∞ when f_k ≤ Δf_k.
double render_latency_s(double workload_cycles, double cpu_hz, double cpu_bias_hz);

/// Eq. (8): T_k = T^d_k + T^r_k (s).
double total_latency_s(double download_s, double render_s);

/// Eq. (9): hfQoE = 1 − 2σ/(H − L); defined as 1 while H = L.
double hf_qoe(double sigma, double highest_qoe, double lowest_qoe);

/// Eq. (10): σ, the population standard deviation over users of avgQoE_k.
double qoe_spread(std::span<const double> mean_qoe_per_user);

/// Eq. (14): q_k^QoE = 1 if QoE_k < QoE_th, else 0.
int qoe_penalty(double qoe, double qoe_th);

/// Eq. (15): q^hfQoE = 1 if hfQoE < hfQoE_th, else 0.
int hfqoe_penalty(double hfqoe, double hfqoe_th);

/// Eq. (13): R = Σ_k QoE_k − ϖ1·Σ_k q_k^QoE − ϖ2·q^hfQoE.
double reward(double qoe_sum, int qoe_penalties, int hfqoe_penalty, double penalty_qoe,
              double penalty_hfqoe);

/// σ² of eq. (5) in watts from dBm (total), or from dBm/Hz times B_k (psd).
double noise_w(double noise_dbm, bool per_hz, double bandwidth_hz);

}  // namespace dtec::model
