#pragma once
/// Parameters of experience replay (paper Table II; docs/replay.md maps the
/// paper's symbols to the config names users know from Stable-Baselines3).
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace dtec::replay {

/// Which replay the agent uses: uniform (CDDPG), prioritised (PER-CDDPG,
/// eqs. priority/probabilityofSE/ISweight) or freshness-prioritised
/// (FPER-CDDPG, eq. freshnessPER).
enum class ReplayKind : std::uint8_t { kUniform = 0, kPrioritized = 1, kFreshness = 2 };

/// "uniform", "per" or "fper".
std::string_view to_string(ReplayKind kind);

/// Replay parameters with the paper's defaults (Table II).
struct ReplayConfig {
  std::size_t capacity = 10000;          ///< 𝓜, transitions kept (config: buffer_size)
  ReplayKind kind = ReplayKind::kFreshness;  ///< variant; the paper's proposal is FPER
  /// β1, degree of prioritisation ∈ [0, 1] (config: alpha, PER's α).
  double priority_exponent = 0.9;
  /// β2, importance-sampling correction ∈ [0, 1] (config: beta, PER's β).
  double importance_exponent = 0.8;
  /// β2 after annealing ∈ [0, 1] (no config key: the paper's β2 is constant).
  double importance_exponent_final = 0.8;
  /// Sample calls over which β2 moves linearly from importance_exponent to
  /// importance_exponent_final and then stays there; 0 = no annealing (the
  /// paper: constant β2).
  std::uint64_t importance_anneal_steps = 0;
  double priority_epsilon = 1e-3;        ///< ε2 of eq. priority, ≥ 1e-12 (config: epsilon)
  /// ε3 of eq. freshnessPER, ≥ 1e-12 (config: freshness_epsilon).
  double freshness_epsilon = 1e-3;
  double mu = 0.95;                      ///< μ, freshness discount ∈ (0, 1] (config: mu)
  /// Prioritised sampling draws one u per equal segment of [0, Σp^β1)
  /// (Schaul et al.) when true, B i.i.d. proportional draws when false.
  bool stratified = true;

  /// Throws std::invalid_argument naming the first field out of range.
  void validate() const;

  /// β2 after `sample_calls` calls of sample(): linear from
  /// importance_exponent to importance_exponent_final over
  /// importance_anneal_steps calls, then capped at importance_exponent_final.
  double importance_exponent_at(std::uint64_t sample_calls) const;
};

}  // namespace dtec::replay
