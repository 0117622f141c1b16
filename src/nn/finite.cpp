#include "dtec/nn/finite.hpp"

#include <vector>

namespace dtec::nn {

namespace {

template <typename Scalar>
bool layers_finite(const std::vector<BasicDenseLayer<Scalar>>& layers) {
  for (const auto& layer : layers) {
    if (!layer.weight.allFinite() || !layer.bias.allFinite()) return false;
  }
  return true;
}

}  // namespace

template <typename Scalar>
bool all_finite(const BasicMlp<Scalar>& net) {
  return layers_finite(net.layers());
}

template <typename Scalar>
bool all_finite(const BasicMlpGradients<Scalar>& grads) {
  return layers_finite(grads.layers);
}

template <typename Scalar>
bool all_finite(const BasicAdam<Scalar>& adam) {
  return layers_finite(adam.first_moment()) && layers_finite(adam.second_moment());
}

template bool all_finite<float>(const BasicMlp<float>&);
template bool all_finite<double>(const BasicMlp<double>&);
template bool all_finite<float>(const BasicMlpGradients<float>&);
template bool all_finite<double>(const BasicMlpGradients<double>&);
template bool all_finite<float>(const BasicAdam<float>&);
template bool all_finite<double>(const BasicAdam<double>&);

}  // namespace dtec::nn
