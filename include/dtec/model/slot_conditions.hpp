#pragma once
/// Everything one slot's outcome (eqs. 2–8) depends on besides the
/// allocation: per user the tiles N_{k,a}, the channel power gain h_k and
/// the rate and CPU biases. The physical world, the digital twin, the
/// oracle and `dtec eval` produce these; model::evaluate_slot consumes them.
///
/// The biases keep the unit of their source, because converting one unit
/// into the other would change the last bits of results:
/// - BiasUnit::kFraction (world, twin, oracle): rate_bias = ρ_R,k and
///   cpu_bias = ρ_f,k. The real rate is (1 − ρ_R,k)·R_k and the real CPU
///   (1 − ρ_f,k)·f_k (docs/model.md); eqs. (6)–(7) get ΔR_k = ρ_R,k·R_k(B_k, h_k)
///   and Δf_k = ρ_f,k·f_k of the allocation being evaluated.
/// - BiasUnit::kAbsolute (`dtec eval`): rate_bias = ΔR_k in bit/s and
///   cpu_bias = Δf_k in Hz, used as given whatever the allocation.
/// A fraction cannot be stored as an absolute bias (ΔR_k depends on B_k),
/// and an absolute bias stored as ΔR_k/R_k would not multiply back exactly.
#include <cstddef>
#include <vector>

#include "dtec/gaze/tile_counts.hpp"
#include "dtec/model/fading_distribution.hpp"

namespace dtec::model {

/// The unit of SlotConditions::rate_bias and cpu_bias.
enum class BiasUnit {
  kFraction,  ///< ρ: a fraction of the allocated rate and CPU
  kAbsolute,  ///< ΔR_k (bit/s) and Δf_k (Hz)
};

/// One slot's conditions for every user (see the header comment).
struct SlotConditions {
  std::vector<gaze::TileCounts> tiles;  ///< N_{k,a}
  std::vector<double> channel_gain;     ///< h_k, the channel power gain of eq. (5)
  std::vector<double> rate_bias;        ///< ρ_R,k, or ΔR_k (bit/s) when kAbsolute
  std::vector<double> cpu_bias;         ///< ρ_f,k, or Δf_k (Hz) when kAbsolute
  BiasUnit bias_unit = BiasUnit::kFraction;
  /// The distribution of h_k as whoever filled these knows it (the gains
  /// above are then a draw or a point estimate); never null. Not owned: the
  /// world's channel process or the twin holds it. Default: the paper's
  /// Rayleigh fading.
  const FadingDistribution* fading = &rayleigh_fading();

  /// Conditions for `users` users: no tiles, unit gains, no bias.
  explicit SlotConditions(int users = 0) { resize(users); }
  /// Resets to `users` users as the constructor does (allocates).
  void resize(int users) {
    const auto k = static_cast<std::size_t>(users);
    tiles.assign(k, {0, 0, 0});
    channel_gain.assign(k, 1.0);
    rate_bias.assign(k, 0.0);
    cpu_bias.assign(k, 0.0);
  }
  /// Number of users.
  int users() const { return static_cast<int>(tiles.size()); }
};

}  // namespace dtec::model
