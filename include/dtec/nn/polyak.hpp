#pragma once
/// Target-network updates.
#include "dtec/nn/mlp.hpp"

namespace dtec::nn {

/// Soft update θ' ← τ·θ + (1 − τ)·θ' of every parameter (DDPG's target
/// networks; the paper's ς = 0.01 is τ here). τ = 1 is an exact copy and
/// τ = 0 leaves `target` untouched. Throws std::invalid_argument unless
/// 0 ≤ τ ≤ 1 and the nets have the same layer sizes. No allocation.
template <typename Scalar>
void polyak_update(BasicMlp<Scalar>& target, const BasicMlp<Scalar>& source, double tau);

/// Hard update θ' ← θ (parameters only, into existing storage: no
/// allocation). Throws std::invalid_argument unless the layer sizes match.
template <typename Scalar>
void hard_update(BasicMlp<Scalar>& target, const BasicMlp<Scalar>& source);

extern template void polyak_update<float>(BasicMlp<float>&, const BasicMlp<float>&, double);
extern template void polyak_update<double>(BasicMlp<double>&, const BasicMlp<double>&, double);
extern template void hard_update<float>(BasicMlp<float>&, const BasicMlp<float>&);
extern template void hard_update<double>(BasicMlp<double>&, const BasicMlp<double>&);

}  // namespace dtec::nn
