#pragma once
// Shared helpers of the replay tests.
#include <cmath>
#include <cstddef>
#include <vector>

#include "dtec/replay/replay_buffer.hpp"

namespace dtec::replay::testing {

inline constexpr std::size_t kStateDim = 2;
inline constexpr std::size_t kActionDim = 1;

/// Adds transition number k: state (k, −k), action 0.5k, reward k,
/// next state (k+1, −k−1), terminated every third.
inline std::size_t add_numbered(ReplayBuffer& buffer, int k) {
  const float x = static_cast<float>(k);
  const std::vector<float> state = {x, -x};
  const std::vector<float> action = {0.5f * x};
  const std::vector<float> next_state = {x + 1, -x - 1};
  return buffer.add(state, action, x, next_state, k % 3 == 0);
}

inline ReplayConfig config_of(ReplayKind kind, std::size_t capacity) {
  ReplayConfig c;
  c.kind = kind;
  c.capacity = capacity;
  return c;
}

/// 0.999 quantile of χ² with `dof` degrees of freedom (Wilson–Hilferty).
inline double chi_square_quantile_999(int dof) {
  const double z = 3.090232306167813;  // Φ^{-1}(0.999)
  const double h = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - h + z * std::sqrt(h), 3);
}

/// Pearson's statistic Σ (O − E)² / E with E = n·p.
inline double chi_square(const std::vector<long>& observed, const std::vector<double>& p) {
  long n = 0;
  for (const long o : observed) n += o;
  double stat = 0.0;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    const double e = static_cast<double>(n) * p[i];
    stat += (static_cast<double>(observed[i]) - e) * (static_cast<double>(observed[i]) - e) / e;
  }
  return stat;
}

}  // namespace dtec::replay::testing
