#pragma once
/// One slot of the system model: the parameters it needs (derived once from
/// the configuration), the decision (an Allocation), the conditions
/// (model::SlotConditions) and the outcome per user. evaluate_slot composes
/// eqs. (2)–(8) for a slot and is the only place that does: the physical
/// world, the digital twin, the oracle and `dtec eval` all call it.
#include <array>
#include <span>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/gaze/tile_counts.hpp"
#include "dtec/model/equations.hpp"
#include "dtec/model/latency_coefficients.hpp"
#include "dtec/model/slot_conditions.hpp"

namespace dtec::model {

/// The system's parameters with what derives from them (distances, noise).
struct SystemParams {
  SystemConfig config;
  std::vector<double> distance_m;  ///< d_k, BS to user k
  double noise_total_w = 0;        ///< σ² in watts (noise_mode = total)

  explicit SystemParams(const SystemConfig& c);
  int users() const { return config.users; }
  /// σ² for a user with bandwidth B_k (depends on B_k only in psd mode).
  double noise_w_for(double bandwidth_hz) const;
  /// Lower and upper bound of r_{k,a} (level a = 0, 1, 2).
  double resolution_lo(int a) const;
  double resolution_hi(int a) const;
};

/// The server's decision for one slot: r_{k,a}, B_k, f_k for every user.
struct Allocation {
  std::vector<std::array<double, kLevels>> resolution;
  std::vector<double> bandwidth_hz;
  std::vector<double> cpu_hz;
  explicit Allocation(int users = 0) { resize(users); }
  void resize(int users) {
    resolution.assign(static_cast<std::size_t>(users), {0, 0, 0});
    bandwidth_hz.assign(static_cast<std::size_t>(users), 0);
    cpu_hz.assign(static_cast<std::size_t>(users), 0);
  }
  int users() const { return static_cast<int>(bandwidth_hz.size()); }
};

/// What eqs. (2)–(8) give for one user in one slot.
struct UserOutcome {
  double rate_bps = 0;      ///< R_k, eq. (5)
  double gop_bits = 0;      ///< G_k
  double t_download_s = 0;  ///< eq. (6), +∞ if R_k ≤ ΔR_k
  double t_render_s = 0;    ///< eq. (7), +∞ if f_k ≤ Δf_k
  double t_total_s = 0;     ///< eq. (8)
  bool delivered = false;   ///< T_k ≤ T_th
  double psnr_db = 0;       ///< eq. (2)
  double qoe = 0;           ///< eq. (3)
};

/// One slot's outcome for all users.
struct SlotOutcome {
  std::vector<UserOutcome> users;
  double qoe_sum = 0;
  int qoe_penalties = 0;  ///< Σ_k q_k^QoE, eq. (14)
  explicit SlotOutcome(int k = 0) : users(static_cast<std::size_t>(k)) {}
};

/// Eqs. (2)–(8) for user k: tiles N_{k,a}, resolutions r_{k,a}, B_k, f_k,
/// channel power gain h_k, and the biases ΔR_k (bit/s) and Δf_k (Hz).
UserOutcome evaluate_user(const SystemParams& p, int k, const gaze::TileCounts& tiles,
                          const std::array<double, kLevels>& resolution, double bandwidth_hz,
                          double cpu_hz, double channel_gain, double rate_bias_bps,
                          double cpu_bias_hz);

/// Sums the per-user outcomes into qoe_sum and qoe_penalties (eq. 14).
void summarise(const SystemParams& p, SlotOutcome& out);

/// One slot: eqs. (2)–(8) for every user of `allocation` under `conditions`
/// (biases as SlotConditions documents them), then summarise. `out` is
/// resized to K users if it has another size; otherwise nothing allocates.
/// Throws std::invalid_argument if conditions or allocation are not for K users.
void evaluate_slot(const SystemParams& p, const SlotConditions& conditions,
                   const Allocation& allocation, SlotOutcome& out);

/// Eq. (5) at the configured geometry for user k.
double user_rate_bps(const SystemParams& p, int k, double bandwidth_hz, double channel_gain);

/// Latency of user k is linear in the resolutions: T_k = Σ_a coef_a·r_{k,a}.
/// Returns coef_a (s per unit of r) for an effective rate R_k − ΔR_k and an
/// effective CPU f_k − Δf_k (eqs. 6–8 via model::latency_coefficients).
std::array<double, kLevels> latency_per_resolution(const SystemParams& p,
                                                   const gaze::TileCounts& tiles,
                                                   double effective_rate_bps,
                                                   double effective_cpu_hz);

/// Resolutions r_{k,1}, r_{k,2} within their ranges (r_{k,3} fixed) that
/// maximise eq. (3) subject to T_k ≤ latency_budget_s, for fixed effective
/// rate and CPU. Eq. (3) is concave in r and the latency linear, so the
/// KKT point r_a = clamp(a·N_a / (ν·coef_a)) with ν found by bisection is the
/// optimum. If even the lowest resolutions miss the budget, returns them
/// and sets *feasible = false.
std::array<double, kLevels> max_qoe_resolutions(const SystemParams& p,
                                                const gaze::TileCounts& tiles,
                                                double effective_rate_bps,
                                                double effective_cpu_hz, double latency_budget_s,
                                                bool* feasible = nullptr);

}  // namespace dtec::model
