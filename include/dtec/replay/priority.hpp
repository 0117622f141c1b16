#pragma once
/// The priority functions of prioritised experience replay (paper Section
/// III-C, eqs. "priority", "probabilityofSE", "ISweight", "freshnessPER").
/// Each equation is written once, here.
#include <cmath>
#include <cstdint>

namespace dtec::replay {

/// Eq. (priority): p_m = |δ(m)| + ε2. `td_error` δ and `priority_epsilon`
/// ε2 > 0 in the units of the critic's value; the result is > 0 for finite δ.
inline double per_priority(double td_error, double priority_epsilon) {
  return std::abs(td_error) + priority_epsilon;
}

/// Eq. (freshnessPER): p(m) = μ^{n(m)}·|δ(m)| + ε3, with `replay_count`
/// n(m) the number of times transition m was replayed, `mu` μ ∈ (0, 1] the
/// freshness discount, `freshness_epsilon` ε3 > 0.
inline double freshness_priority(double td_error, std::uint32_t replay_count, double mu,
                                 double freshness_epsilon) {
  return std::pow(mu, static_cast<double>(replay_count)) * std::abs(td_error) +
         freshness_epsilon;
}

/// Numerator of eq. (probabilityofSE): p^β1, the value a transition holds in
/// the sum tree, so that P(m) = p_m^β1 / Σ p^β1 = leaf / total.
/// `priority_exponent` β1 ≥ 0 (β1 = 0 gives uniform sampling). The only
/// place that raises p to β1.
inline double sampling_weight(double priority, double priority_exponent) {
  return std::pow(priority, priority_exponent);
}

/// Eq. (ISweight): w(m) = (𝓜·P(m))^−β2, with `probability` P(m),
/// `buffer_size` 𝓜 (see docs/replay.md: the number of stored transitions)
/// and `importance_exponent` β2 ∈ [0, 1] (β2 = 0 gives 1).
inline double importance_weight(double probability, double buffer_size,
                                double importance_exponent) {
  return std::pow(buffer_size * probability, -importance_exponent);
}

}  // namespace dtec::replay
