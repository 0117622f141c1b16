#include "dtec/nn/adam.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "internal.hpp"
#include "update_kernels.hpp"

namespace dtec::nn {

void AdamConfig::validate() const {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("adam: " + what); };
  if (!(std::isfinite(learning_rate) && learning_rate > 0.0)) fail("learning_rate must be > 0");
  if (!(beta1 >= 0.0 && beta1 < 1.0)) fail("beta1 must be in [0, 1)");
  if (!(beta2 >= 0.0 && beta2 < 1.0)) fail("beta2 must be in [0, 1)");
  if (!(std::isfinite(epsilon) && epsilon > 0.0)) fail("epsilon must be > 0");
  if (!(std::isfinite(max_grad_norm) && max_grad_norm >= 0.0)) fail("max_grad_norm must be >= 0");
}

template <typename Scalar>
BasicAdam<Scalar>::BasicAdam(const BasicMlp<Scalar>& net, const AdamConfig& config)
    : config_(config) {
  config_.validate();
  m_.reserve(net.num_layers());
  v_.reserve(net.num_layers());
  for (const auto& layer : net.layers()) {
    Layer zero{MatrixX<Scalar>::Zero(layer.weight.rows(), layer.weight.cols()),
               VectorX<Scalar>::Zero(layer.bias.size())};
    m_.push_back(zero);
    v_.push_back(std::move(zero));
  }
}

template <typename Scalar>
void BasicAdam<Scalar>::set_learning_rate(double learning_rate) {
  AdamConfig c = config_;
  c.learning_rate = learning_rate;
  c.validate();
  config_ = c;
}

template <typename Scalar>
void BasicAdam<Scalar>::check_shapes(const BasicMlp<Scalar>& net,
                                     const BasicMlpGradients<Scalar>& grads) const {
  if (!detail::same_shapes(net.layers(), m_) || !detail::same_shapes(grads.layers, m_)) {
    throw std::invalid_argument("adam step: net " + detail::shapes_string(net.layers()) +
                                " / gradients " + detail::shapes_string(grads.layers) +
                                " do not match the optimiser's " + detail::shapes_string(m_));
  }
}

template <typename Scalar>
detail::AdamCoefficients<Scalar> BasicAdam<Scalar>::begin_step(double scale) {
  ++t_;
  // Computed once per step in double, then rounded.
  const double t = static_cast<double>(t_);
  return {
      static_cast<Scalar>(config_.beta1),
      static_cast<Scalar>(config_.beta2),
      static_cast<Scalar>((1.0 - config_.beta1) * scale),
      static_cast<Scalar>((1.0 - config_.beta2) * scale * scale),
      static_cast<Scalar>(config_.learning_rate / (1.0 - std::pow(config_.beta1, t))),
      static_cast<Scalar>(1.0 / std::sqrt(1.0 - std::pow(config_.beta2, t))),
      static_cast<Scalar>(config_.epsilon),
  };
}

template <typename Scalar>
void BasicAdam<Scalar>::update_layer(std::size_t l, Layer& params, const Scalar* grad_weight,
                                     const Scalar* grad_bias,
                                     const detail::AdamCoefficients<Scalar>& c, Layer* target,
                                     double tau) {
  // θ' ← τθ + (1 − τ)θ' in the same pass for 0 < τ < 1; the end points are
  // polyak_update's exact ones (no update, a copy) after it.
  const bool blend = target != nullptr && tau > 0.0 && tau < 1.0;
  const detail::PolyakCoefficients<Scalar> p{static_cast<Scalar>(tau),
                                             static_cast<Scalar>(1.0 - tau)};
  detail::adam_kernel<Scalar>(params.weight.data(), grad_weight, m_[l].weight.data(),
                                             v_[l].weight.data(), params.weight.size(), c,
                                             blend ? target->weight.data() : nullptr, p);
  detail::adam_kernel<Scalar>(params.bias.data(), grad_bias, m_[l].bias.data(),
                                             v_[l].bias.data(), params.bias.size(), c,
                                             blend ? target->bias.data() : nullptr, p);
  if (target != nullptr && tau == 1.0) {
    target->weight = params.weight;
    target->bias = params.bias;
  }
}

template <typename Scalar>
void BasicAdam<Scalar>::step(BasicMlp<Scalar>& net, const BasicMlpGradients<Scalar>& grads) {
  check_shapes(net, grads);
  const detail::FlushDenormalsScope flush;
  double scale = 1.0;
  if (config_.max_grad_norm > 0.0) {
    const double norm = global_norm(grads);
    // A non-finite norm makes the scale NaN and the update NaN: the trainer's
    // all_finite check then stops, rather than a silent skip.
    if (!(norm <= config_.max_grad_norm)) scale = config_.max_grad_norm / norm;
  }
  const detail::AdamCoefficients<Scalar> c = begin_step(scale);
  for (std::size_t l = 0; l < m_.size(); ++l) {
    update_layer(l, net.layer(l), grads.layers[l].weight.data(), grads.layers[l].bias.data(),
                        c, nullptr, 0.0);
  }
}

template <typename Scalar>
void BasicAdam<Scalar>::set_state(std::uint64_t steps, std::vector<Layer> first_moment,
                                  std::vector<Layer> second_moment) {
  if (!detail::same_shapes(first_moment, m_) || !detail::same_shapes(second_moment, v_)) {
    throw std::invalid_argument("adam set_state: moments " + detail::shapes_string(first_moment) +
                                " / " + detail::shapes_string(second_moment) +
                                " do not match the optimiser's " + detail::shapes_string(m_));
  }
  t_ = steps;
  m_ = std::move(first_moment);
  v_ = std::move(second_moment);
}

template class BasicAdam<float>;
template class BasicAdam<double>;

}  // namespace dtec::nn
