#pragma once
/// Gradients of a loss with respect to an Mlp's parameters.
#include <cstddef>
#include <vector>

#include "dtec/nn/dense_layer.hpp"

namespace dtec::nn {

template <typename Scalar>
class BasicMlp;

/// ∂loss/∂W and ∂loss/∂b for every layer, the same shapes as the net's
/// parameters. backward() overwrites them (it does not accumulate).
template <typename Scalar>
struct BasicMlpGradients {
  /// Zero gradients shaped like `net`'s parameters.
  explicit BasicMlpGradients(const BasicMlp<Scalar>& net);

  /// layers[l].weight = ∂loss/∂W_l, layers[l].bias = ∂loss/∂b_l.
  std::vector<BasicDenseLayer<Scalar>> layers;
};

/// Global L2 norm √(Σ_l ‖∂W_l‖² + ‖∂b_l‖²), accumulated in double (for
/// logging and for clipping).
template <typename Scalar>
double global_norm(const BasicMlpGradients<Scalar>& grads);

/// Single- and double-precision gradients.
using MlpGradients = BasicMlpGradients<float>;
using MlpGradientsD = BasicMlpGradients<double>;

extern template struct BasicMlpGradients<float>;
extern template struct BasicMlpGradients<double>;

}  // namespace dtec::nn
