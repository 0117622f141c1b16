#pragma once
/// The priority functions of prioritised experience replay (paper Section
/// III-C, eqs. "priority", "probabilityofSE", "ISweight", "freshnessPER").
/// Each equation is written once, here.
#include <cmath>
#include <cstdint>

namespace dtec::replay {

/// Eq. (priority): p_m = |δ(m)| + ε2. `td_error` δ and `epsilon2` ε2 > 0 in
/// the units of the critic's value; the result is > 0 for finite δ.
inline double per_priority(double td_error, double epsilon2) {
  return std::abs(td_error) + epsilon2;
}

/// Eq. (freshnessPER): p(m) = μ^{n(m)}·|δ(m)| + ε3, with `replay_count`
/// n(m) the number of times transition m was replayed, `mu` μ ∈ (0, 1] the
/// freshness discount, `epsilon3` ε3 > 0.
inline double freshness_priority(double td_error, std::uint32_t replay_count, double mu,
                                 double epsilon3) {
  return std::pow(mu, static_cast<double>(replay_count)) * std::abs(td_error) + epsilon3;
}

/// Numerator of eq. (probabilityofSE): p^β1, the value a transition holds in
/// the sum tree, so that P(m) = p_m^β1 / Σ p^β1 = leaf / total. `beta1` β1 ≥ 0
/// (β1 = 0 gives uniform sampling). The only place that raises p to β1.
inline double sampling_weight(double priority, double beta1) { return std::pow(priority, beta1); }

/// Eq. (ISweight): w(m) = (𝓜·P(m))^−β2, with `probability` P(m),
/// `buffer_size` 𝓜 (see docs/replay.md: the number of stored transitions)
/// and `beta2` β2 ∈ [0, 1] (β2 = 0 gives 1).
inline double importance_weight(double probability, double buffer_size, double beta2) {
  return std::pow(buffer_size * probability, -beta2);
}

}  // namespace dtec::replay
