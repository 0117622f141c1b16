#pragma once
/// Finiteness checks: the trainer stops on the first NaN or ±inf rather than
/// training on garbage.
#include "dtec/nn/adam.hpp"
#include "dtec/nn/mlp.hpp"
#include "dtec/nn/mlp_gradients.hpp"

namespace dtec::nn {

/// True iff every weight and bias is finite.
template <typename Scalar>
bool all_finite(const BasicMlp<Scalar>& net);

/// True iff every gradient entry is finite.
template <typename Scalar>
bool all_finite(const BasicMlpGradients<Scalar>& grads);

/// True iff every Adam moment is finite.
template <typename Scalar>
bool all_finite(const BasicAdam<Scalar>& adam);

extern template bool all_finite<float>(const BasicMlp<float>&);
extern template bool all_finite<double>(const BasicMlp<double>&);
extern template bool all_finite<float>(const BasicMlpGradients<float>&);
extern template bool all_finite<double>(const BasicMlpGradients<double>&);
extern template bool all_finite<float>(const BasicAdam<float>&);
extern template bool all_finite<double>(const BasicAdam<double>&);

}  // namespace dtec::nn
