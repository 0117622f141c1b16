#pragma once
/// Adam optimiser (Kingma & Ba 2015) with bias correction and optional
/// global gradient-norm clipping.
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "dtec/nn/dense_layer.hpp"
#include "dtec/nn/mlp.hpp"
#include "dtec/nn/mlp_gradients.hpp"

namespace dtec::nn {

namespace detail {
template <typename Scalar>
struct AdamCoefficients;
}  // namespace detail

/// Adam hyper-parameters (PyTorch's names and defaults).
struct AdamConfig {
  double learning_rate = 1e-3;  ///< α, step size
  double beta1 = 0.9;           ///< β₁, decay of the first-moment estimate
  double beta2 = 0.999;         ///< β₂, decay of the second-moment estimate
  double epsilon = 1e-8;        ///< ε, added to √v̂ against division by zero
  /// Clip the gradient's global L2 norm to this before the update; 0 = off.
  double max_grad_norm = 0.0;

  /// Throws std::invalid_argument unless α > 0, 0 ≤ β₁, β₂ < 1, ε > 0 and
  /// max_grad_norm ≥ 0 (all finite).
  void validate() const;
};

/// Adam state for one net: moments m, v shaped like its parameters
/// (allocated at construction) and the step count t. One step:
///   g ← g·min(1, c/‖g‖) if clipping (c = max_grad_norm)
///   m ← β₁m + (1−β₁)g,  v ← β₂v + (1−β₂)g²,  t ← t + 1
///   θ ← θ − α·m̂/(√v̂ + ε),  m̂ = m/(1−β₁ᵗ),  v̂ = v/(1−β₂ᵗ)
template <typename Scalar>
class BasicAdam {
public:
  using Layer = BasicDenseLayer<Scalar>;  ///< moments of one layer's W and b

  /// Zero moments shaped like `net`, t = 0; validates `config`.
  BasicAdam(const BasicMlp<Scalar>& net, const AdamConfig& config = {});

  /// One update of `net` with `grads`; no allocation. Throws
  /// std::invalid_argument if the shapes are not the ones of construction.
  void step(BasicMlp<Scalar>& net, const BasicMlpGradients<Scalar>& grads);

  /// Hyper-parameters.
  const AdamConfig& config() const { return config_; }
  /// Changes α (schedules); throws std::invalid_argument unless α > 0.
  void set_learning_rate(double learning_rate);

  /// Number of steps taken, t.
  std::uint64_t steps() const { return t_; }
  /// First-moment estimates m, per layer.
  const std::vector<Layer>& first_moment() const { return m_; }
  /// Second-moment estimates v, per layer.
  const std::vector<Layer>& second_moment() const { return v_; }

  /// Replaces (t, m, v), e.g. from a checkpoint. Throws std::invalid_argument
  /// unless m and v have this optimiser's shapes.
  void set_state(std::uint64_t steps, std::vector<Layer> first_moment,
                 std::vector<Layer> second_moment);

private:
  // BasicMlp::backward_step applies a step layer by layer, fused with the
  // backward pass and the soft target update.
  friend class BasicMlp<Scalar>;

  /// Throws std::invalid_argument unless net and grads have this
  /// optimiser's shapes.
  void check_shapes(const BasicMlp<Scalar>& net, const BasicMlpGradients<Scalar>& grads) const;
  /// Starts step t + 1 with gradient scale `scale` (clipping): t ← t + 1 and
  /// the step's coefficients.
  detail::AdamCoefficients<Scalar> begin_step(double scale);
  /// The update of layer l's tensors (and the soft update of the target's,
  /// if not null) with the coefficients of begin_step; the gradients are
  /// shaped like the layer's weight and bias.
  void update_layer(std::size_t l, Layer& params, const Scalar* grad_weight,
                    const Scalar* grad_bias, const detail::AdamCoefficients<Scalar>& c,
                    Layer* target, double tau);

  AdamConfig config_;
  std::vector<Layer> m_;
  std::vector<Layer> v_;
  std::uint64_t t_ = 0;
};

/// Single- and double-precision optimisers.
using Adam = BasicAdam<float>;
using AdamD = BasicAdam<double>;

extern template class BasicAdam<float>;
extern template class BasicAdam<double>;

}  // namespace dtec::nn
