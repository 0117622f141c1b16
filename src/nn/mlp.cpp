#include "dtec/nn/mlp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "dtec/nn/adam.hpp"
#include "dtec/nn/polyak.hpp"
#include "gemm.hpp"
#include "internal.hpp"
#include "update_kernels.hpp"

namespace dtec::nn {

const char* to_string(Activation activation) {
  switch (activation) {
    case Activation::kIdentity: return "identity";
    case Activation::kTanh: return "tanh";
    case Activation::kSigmoid: return "sigmoid";
  }
  return "unknown";
}

namespace {

/// Activation of one layer: ReLU for hidden layers, the net's choice last.
enum class LayerActivation { kRelu, kIdentity, kTanh, kSigmoid };

LayerActivation layer_activation(Activation output) {
  switch (output) {
    case Activation::kIdentity: return LayerActivation::kIdentity;
    case Activation::kTanh: return LayerActivation::kTanh;
    case Activation::kSigmoid: return LayerActivation::kSigmoid;
  }
  throw std::invalid_argument("mlp: unknown output activation " +
                              std::to_string(static_cast<std::uint32_t>(output)));
}

/// y ← f(z) in place, z already holding W·x + b.
template <typename Dst>
void activate(Dst&& z, LayerActivation f) {
  using Scalar = typename std::decay_t<Dst>::Scalar;
  switch (f) {
    case LayerActivation::kRelu:
      z = z.cwiseMax(Scalar(0));
      break;
    case LayerActivation::kIdentity:
      break;
    case LayerActivation::kTanh:
      z.array() = z.array().tanh();
      break;
    case LayerActivation::kSigmoid:
      z.array() = z.array().logistic();
      break;
  }
}

/// backward_impl's "no weight gradients" (backward_input).
struct NoGradients {};
NoGradients no_gradients() { return {}; }

/// backward_impl's gradient destinations in a BasicMlpGradients.
template <typename Scalar>
auto grads_of(BasicMlpGradients<Scalar>& grads) {
  return [&grads](std::size_t l) {
    BasicDenseLayer<Scalar>& g = grads.layers[l];
    return std::pair{Eigen::Map<MatrixX<Scalar>>(g.weight.data(), g.weight.rows(), g.weight.cols()),
                     Eigen::Map<VectorX<Scalar>>(g.bias.data(), g.bias.size())};
  };
}

/// One layer's weight and bias gradients, for backward_step, in the
/// workspace's buffer, which grows to the largest layer it has served
/// (allocation in warm-up only). The bias starts on a 64-byte boundary after
/// the weight. The gradient product stores into it (assign_product), so its
/// contents between uses do not matter.
template <typename Scalar>
class LayerGradient {
public:
  using Buffer = std::vector<Scalar, Eigen::aligned_allocator<Scalar>>;
  LayerGradient(Buffer& buffer, const std::vector<BasicDenseLayer<Scalar>>& layers)
      : buffer_(buffer) {
    Eigen::Index need = 0;
    for (const auto& layer : layers) need = std::max(need, bias_offset(layer.weight.size()) + layer.bias.size());
    if (static_cast<Eigen::Index>(buffer_.size()) < need) buffer_.resize(static_cast<std::size_t>(need));
  }
  Scalar* weight() { return buffer_.data(); }
  Scalar* bias(Eigen::Index weight_size) { return buffer_.data() + bias_offset(weight_size); }

private:
  static Eigen::Index bias_offset(Eigen::Index weight_size) {
    constexpr Eigen::Index kAlign = 64 / sizeof(Scalar);
    return (weight_size + kAlign - 1) / kAlign * kAlign;
  }
  Buffer& buffer_;
};

}  // namespace

// ---- workspace and gradients -------------------------------------------

template <typename Scalar>
BasicMlpWorkspace<Scalar>::BasicMlpWorkspace(const BasicMlp<Scalar>& net, Eigen::Index max_batch)
    : max_batch_(max_batch) {
  if (max_batch < 1) {
    throw std::invalid_argument("mlp workspace: max_batch must be at least 1, got " +
                                std::to_string(max_batch));
  }
  const std::vector<Eigen::Index>& sizes = net.layer_sizes();
  activations_.reserve(sizes.size());
  deltas_.reserve(sizes.size() - 1);
  for (std::size_t l = 0; l < sizes.size(); ++l) {
    activations_.push_back(Matrix::Zero(sizes[l], max_batch));
    if (l > 0) deltas_.push_back(Matrix::Zero(sizes[l], max_batch));
  }
}

template <typename Scalar>
BasicMlpGradients<Scalar>::BasicMlpGradients(const BasicMlp<Scalar>& net) {
  layers.reserve(net.num_layers());
  for (const auto& layer : net.layers()) {
    layers.push_back({MatrixX<Scalar>::Zero(layer.weight.rows(), layer.weight.cols()),
                      VectorX<Scalar>::Zero(layer.bias.size())});
  }
}

template <typename Scalar>
double global_norm(const BasicMlpGradients<Scalar>& grads) {
  double sum = 0.0;
  for (const auto& layer : grads.layers) {
    sum += static_cast<double>(layer.weight.squaredNorm()) +
           static_cast<double>(layer.bias.squaredNorm());
  }
  return std::sqrt(sum);
}

// ---- net ----------------------------------------------------------------

template <typename Scalar>
BasicMlp<Scalar>::BasicMlp(std::vector<Eigen::Index> layer_sizes, Activation output_activation)
    : sizes_(std::move(layer_sizes)), output_activation_(output_activation) {
  if (sizes_.size() < 2) {
    throw std::invalid_argument("mlp: need at least an input and an output size, got " +
                                std::to_string(sizes_.size()) + " sizes");
  }
  for (const Eigen::Index s : sizes_) {
    if (s < 1) throw std::invalid_argument("mlp: layer sizes must be >= 1, got " + detail::sizes_string(sizes_));
  }
  (void)layer_activation(output_activation_);  // rejects values outside the enum
  layers_.reserve(sizes_.size() - 1);
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
    layers_.push_back({Matrix::Zero(sizes_[l + 1], sizes_[l]), Vector::Zero(sizes_[l + 1])});
  }
}

template <typename Scalar>
BasicMlp<Scalar>::BasicMlp(std::vector<Eigen::Index> layer_sizes, Activation output_activation,
                           Rng& rng, const MlpInit& init)
    : BasicMlp(std::move(layer_sizes), output_activation) {
  initialize(rng, init);
}

template <typename Scalar>
void BasicMlp<Scalar>::initialize(Rng& rng, const MlpInit& init) {
  if (init.final_layer_bound && !(*init.final_layer_bound >= 0.0 && std::isfinite(*init.final_layer_bound))) {
    throw std::invalid_argument("mlp init: final_layer_bound must be finite and >= 0, got " +
                                std::to_string(*init.final_layer_bound));
  }
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const bool last = l + 1 == layers_.size();
    const double bound = last && init.final_layer_bound
                             ? *init.final_layer_bound
                             : 1.0 / std::sqrt(static_cast<double>(sizes_[l]));
    Layer& layer = layers_[l];
    Scalar* w = layer.weight.data();
    for (Eigen::Index i = 0; i < layer.weight.size(); ++i) {
      w[i] = static_cast<Scalar>(rng.uniform(-bound, bound));
    }
    for (Eigen::Index i = 0; i < layer.bias.size(); ++i) {
      layer.bias[i] = static_cast<Scalar>(rng.uniform(-bound, bound));
    }
  }
}

template <typename Scalar>
Eigen::Index BasicMlp<Scalar>::num_parameters() const {
  Eigen::Index n = 0;
  for (const auto& layer : layers_) n += layer.weight.size() + layer.bias.size();
  return n;
}

template <typename Scalar>
void BasicMlp<Scalar>::check_workspace(const Workspace& ws) const {
  bool ok = ws.activations_.size() == sizes_.size() && ws.deltas_.size() == layers_.size();
  for (std::size_t l = 0; ok && l < sizes_.size(); ++l) {
    ok = ws.activations_[l].rows() == sizes_[l] && (l == 0 || ws.deltas_[l - 1].rows() == sizes_[l]);
  }
  for (std::size_t l = 0; ok && l < layers_.size(); ++l) {
    ok = layers_[l].weight.rows() == sizes_[l + 1] && layers_[l].weight.cols() == sizes_[l] &&
         layers_[l].bias.size() == sizes_[l + 1];
  }
  if (!ok) {
    throw std::invalid_argument("mlp: workspace or parameters do not match layer sizes " +
                                detail::sizes_string(sizes_));
  }
}

template <typename Scalar>
Eigen::Ref<const typename BasicMlp<Scalar>::Matrix> BasicMlp<Scalar>::forward(
    const Eigen::Ref<const Matrix>& input, Workspace& ws) const {
  check_workspace(ws);
  const Eigen::Index n = input.cols();
  if (input.rows() != input_size() || n < 1 || n > ws.max_batch_) {
    throw std::invalid_argument("mlp forward: input is " + std::to_string(input.rows()) + " x " +
                                std::to_string(n) + ", expected " + std::to_string(input_size()) +
                                " x (1.." + std::to_string(ws.max_batch_) + ")");
  }
  const detail::FlushDenormalsScope flush;
  ws.batch_ = 0;
  ws.activations_[0].leftCols(n) = input;
  const LayerActivation last = layer_activation(output_activation_);
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    auto z = ws.activations_[l + 1].leftCols(n);
    const bool hidden = l + 1 < layers_.size();
    detail::dense_forward(ws.products_, z, layers_[l].weight, ws.activations_[l].leftCols(n),
                          layers_[l].bias, /*relu=*/hidden);
    if (!hidden) activate(z, last);
  }
  ws.batch_ = n;
  return ws.output();
}

template <typename Scalar>
void BasicMlp<Scalar>::infer(const Eigen::Ref<const Vector>& input, Eigen::Ref<Vector> output,
                             Workspace& ws) const {
  check_workspace(ws);
  if (input.size() != input_size() || output.size() != output_size()) {
    throw std::invalid_argument("mlp infer: input " + std::to_string(input.size()) + ", output " +
                                std::to_string(output.size()) + "; expected " +
                                std::to_string(input_size()) + ", " + std::to_string(output_size()));
  }
  const detail::FlushDenormalsScope flush;
  ws.batch_ = 0;  // column 0 is overwritten: no backward on it any more
  const LayerActivation last_activation = layer_activation(output_activation_);
  const Scalar* x = input.data();
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const bool last = l + 1 == layers_.size();
    Scalar* y = last ? output.data() : ws.activations_[l + 1].data();
    Eigen::Map<Vector> y_vec(y, sizes_[l + 1]);
    // Matrix-vector products: y = b + W·x, as in forward().
    y_vec = layers_[l].bias;
    y_vec.noalias() += layers_[l].weight * Eigen::Map<const Vector>(x, sizes_[l]);
    activate(y_vec, last ? last_activation : LayerActivation::kRelu);
    x = y;
  }
}

template <typename Scalar>
void BasicMlp<Scalar>::backward(Workspace& ws, const Eigen::Ref<const Matrix>& d_output,
                                Gradients& grads, Matrix* d_input) const {
  if (!detail::same_shapes(grads.layers, layers_)) {
    throw std::invalid_argument("mlp backward: gradients are " + detail::shapes_string(grads.layers) +
                                ", net is " + detail::sizes_string(sizes_));
  }
  backward_impl(ws, d_output, grads_of(grads), d_input, 0, [](std::size_t) {});
}

template <typename Scalar>
void BasicMlp<Scalar>::backward_input(Workspace& ws, const Eigen::Ref<const Matrix>& d_output,
                                      Matrix& d_input, Eigen::Index first_input) const {
  if (first_input < 0 || first_input >= input_size()) {
    throw std::invalid_argument("mlp backward_input: first_input " + std::to_string(first_input) +
                                " outside [0, " + std::to_string(input_size()) + ")");
  }
  backward_impl(ws, d_output, no_gradients(), &d_input, first_input, [](std::size_t) {});
}

template <typename Scalar>
void BasicMlp<Scalar>::backward_step(Workspace& ws, const Eigen::Ref<const Matrix>& d_output,
                                     Gradients& grads, BasicAdam<Scalar>& adam, BasicMlp* target,
                                     double tau, Matrix* d_input) {
  if (!detail::same_shapes(grads.layers, layers_)) {
    throw std::invalid_argument("mlp backward_step: gradients are " +
                                detail::shapes_string(grads.layers) + ", net is " +
                                detail::sizes_string(sizes_));
  }
  adam.check_shapes(*this, grads);
  if (target != nullptr) {
    if (!(tau >= 0.0 && tau <= 1.0)) {
      throw std::invalid_argument("mlp backward_step: tau must be in [0, 1], got " +
                                  std::to_string(tau));
    }
    if (target->layer_sizes() != sizes_ || target->output_activation() != output_activation_ ||
        !detail::same_shapes(target->layers(), layers_)) {
      throw std::invalid_argument("mlp backward_step: target " +
                                  detail::sizes_string(target->layer_sizes()) + " vs net " +
                                  detail::sizes_string(sizes_));
    }
  }
  if (adam.config().max_grad_norm > 0.0) {
    backward_impl(ws, d_output, grads_of(grads), d_input, 0, [](std::size_t) {});
    adam.step(*this, grads);
    if (target != nullptr) polyak_update(*target, *this, tau);
    return;
  }
  // Without clipping the step's coefficients do not depend on the
  // gradients, so the step can start before they exist; every check runs
  // before it, so that a bad argument leaves t and the parameters as they
  // were.
  check_backward(ws, d_output);
  const detail::AdamCoefficients<Scalar> c = adam.begin_step(1.0);
  const detail::FlushDenormalsScope flush;
  // Each layer's gradient goes to the workspace's layer buffer, which Adam
  // reads right away: one buffer of the largest layer's size, hot in cache,
  // rather than a gradient array per layer written here and read back from
  // memory.
  LayerGradient<Scalar> scratch(ws.layer_gradient_, layers_);
  PrefetchQueue& queue = ws.products_.prefetch();
  backward_impl(
      ws, d_output,
      [&](std::size_t l) {
        const Layer& p = layers_[l];
        // The products before Adam pull in what Adam then reads cold: the
        // layer's moments and its target (the weights are read by them).
        queue.clear();
        const std::size_t bytes = sizeof(Scalar) * static_cast<std::size_t>(p.weight.size());
        queue.add(adam.m_[l].weight.data(), bytes);
        queue.add(adam.v_[l].weight.data(), bytes);
        if (target != nullptr) queue.add(target->layers_[l].weight.data(), bytes);
        return std::pair{Eigen::Map<Matrix>(scratch.weight(), p.weight.rows(), p.weight.cols()),
                         Eigen::Map<Vector>(scratch.bias(p.weight.size()), p.bias.size())};
      },
      d_input, 0,
      [&](std::size_t l) {
        adam.update_layer(l, layers_[l], scratch.weight(),
                                         scratch.bias(layers_[l].weight.size()), c,
                                         target != nullptr ? &target->layers_[l] : nullptr, tau);
        queue.clear();
      });
}

template <typename Scalar>
Eigen::Index BasicMlp<Scalar>::check_backward(const Workspace& ws,
                                              const Eigen::Ref<const Matrix>& d_output) const {
  check_workspace(ws);
  const Eigen::Index n = ws.batch_;
  if (n < 1) throw std::invalid_argument("mlp backward: the workspace holds no forward pass");
  if (d_output.rows() != output_size() || d_output.cols() != n) {
    throw std::invalid_argument("mlp backward: d_output is " + std::to_string(d_output.rows()) +
                                " x " + std::to_string(d_output.cols()) + ", expected " +
                                std::to_string(output_size()) + " x " + std::to_string(n));
  }
  return n;
}

template <typename Scalar>
template <typename GradientsOf, typename AfterLayer>
void BasicMlp<Scalar>::backward_impl(Workspace& ws, const Eigen::Ref<const Matrix>& d_output,
                                     GradientsOf&& gradients_of, Matrix* d_input,
                                     Eigen::Index first_input, AfterLayer&& after_layer) const {
  const Eigen::Index n = check_backward(ws, d_output);
  const detail::FlushDenormalsScope flush;
  const std::size_t num = layers_.size();
  {
    // δ_L = ∂loss/∂y ⊙ f'(z), with f' written in terms of the output y.
    const Matrix& y = ws.activations_[num];
    Matrix& delta = ws.deltas_[num - 1];
    switch (output_activation_) {
      case Activation::kIdentity:
        delta.leftCols(n) = d_output;
        break;
      case Activation::kTanh:
        delta.leftCols(n).array() =
            d_output.array() * (Scalar(1) - y.leftCols(n).array().square());
        break;
      case Activation::kSigmoid:
        delta.leftCols(n).array() =
            d_output.array() * y.leftCols(n).array() * (Scalar(1) - y.leftCols(n).array());
        break;
    }
  }
  for (std::size_t l = num; l-- > 0;) {
    const Eigen::Ref<const Matrix> delta = ws.deltas_[l].leftCols(n);
    if constexpr (!std::is_same_v<std::decay_t<GradientsOf>, NoGradients>) {
      // ∂W_l = δ_l · x_lᵀ and ∂b_l = Σ_samples δ_l (summed over columns).
      auto [g_weight, g_bias] = gradients_of(l);
      detail::assign_product<Scalar>(ws.products_, g_weight, delta, detail::Op::kPlain,
                                     ws.activations_[l].leftCols(n), detail::Op::kTransposed);
      g_bias = delta.col(0);
      for (Eigen::Index j = 1; j < n; ++j) g_bias += delta.col(j);
    }
    if (l > 0) {
      // δ_{l−1} = (W_lᵀ δ_l) ⊙ ReLU'(z_{l−1}).
      detail::backward_delta_relu(ws.products_, ws.deltas_[l - 1].leftCols(n), layers_[l].weight,
                                  delta, ws.activations_[l].leftCols(n));
    } else if (d_input != nullptr) {
      const Eigen::Index rows = input_size() - first_input;
      d_input->resize(rows, n);
      detail::assign_product<Scalar>(ws.products_, *d_input,
                                     layers_[0].weight.middleCols(first_input, rows),
                                     detail::Op::kTransposed, delta, detail::Op::kPlain);
    }
    after_layer(l);
  }
}

template class BasicMlpWorkspace<float>;
template class BasicMlpWorkspace<double>;
template struct BasicMlpGradients<float>;
template struct BasicMlpGradients<double>;
template double global_norm<float>(const BasicMlpGradients<float>&);
template double global_norm<double>(const BasicMlpGradients<double>&);
template class BasicMlp<float>;
template class BasicMlp<double>;

}  // namespace dtec::nn
