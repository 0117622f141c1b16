#pragma once
/// Multi-layer perceptron: affine layers with ReLU between them and a chosen
/// activation after the last, forward and backward passes into preallocated
/// workspaces.
///
/// Layout: samples are COLUMNS. A batch is a features × batch column-major
/// matrix, so each sample is contiguous (batch 1 is a plain vector, and the
/// bias add and activation run down contiguous columns), and every product
/// is a plain Eigen GEMM: Z = W·X forward, ∂W = Δ·Xᵀ and ∂X = Wᵀ·Δ backward.
/// A row-major batch × features buffer (one sample per row) can be passed
/// without a copy as `buffer.transpose()`.
#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "dtec/nn/activation.hpp"
#include "dtec/nn/dense_layer.hpp"
#include "dtec/nn/mlp_gradients.hpp"
#include "dtec/nn/mlp_workspace.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::nn {

template <typename Scalar>
class BasicAdam;

/// Initialisation scheme. Every hidden layer (fan-in f) draws weights and
/// biases from U(−1/√f, 1/√f): PyTorch's nn.Linear default, which is also
/// what DDPG (Lillicrap et al. 2016, §7) uses for its hidden layers.
struct MlpInit {
  /// Half-width of U(−bound, bound) for the last layer's weights and biases.
  /// DDPG's 3e-3 starts the actor's outputs and the critic's Q near zero;
  /// nullopt applies the fan-in rule to the last layer too.
  std::optional<double> final_layer_bound = 3e-3;
};

/// Dense network with layer sizes {n_0, …, n_L} (n_0 inputs, n_L outputs),
/// e.g. {57, 256, 256, 256, 16}: L affine layers, ReLU after each but the
/// last, `output_activation` after the last. Copyable (a target network is a
/// copy); parameters live in layers()[l].weight (n_{l+1} × n_l) and .bias.
///
/// Passes are const and write only the workspace (the products' scratch
/// included), so one net can run several passes at once with separate
/// workspaces.
template <typename Scalar>
class BasicMlp {
public:
  using Matrix = MatrixX<Scalar>;                ///< batch (features × samples) or weight
  using Vector = VectorX<Scalar>;                ///< one sample, or a bias
  using Layer = BasicDenseLayer<Scalar>;         ///< one layer's W and b
  using Workspace = BasicMlpWorkspace<Scalar>;   ///< scratch of forward/backward
  using Gradients = BasicMlpGradients<Scalar>;   ///< ∂loss/∂parameters

  /// All-zero parameters (a load or hard_update target). Throws
  /// std::invalid_argument for fewer than two sizes or a size < 1.
  BasicMlp(std::vector<Eigen::Index> layer_sizes, Activation output_activation);

  /// Parameters drawn by initialize(rng, init).
  BasicMlp(std::vector<Eigen::Index> layer_sizes, Activation output_activation, Rng& rng,
           const MlpInit& init = {});

  /// Redraws every parameter from `rng` (MlpInit's scheme). Draw order, fixed
  /// so that a seed names the same net everywhere: layer by layer, the weight
  /// in column-major order, then the bias; each value is computed in double
  /// and rounded to Scalar, so float and double nets of one seed agree.
  void initialize(Rng& rng, const MlpInit& init = {});

  /// {n_0, …, n_L}.
  const std::vector<Eigen::Index>& layer_sizes() const { return sizes_; }
  /// n_0.
  Eigen::Index input_size() const { return sizes_.front(); }
  /// n_L.
  Eigen::Index output_size() const { return sizes_.back(); }
  /// L, the number of affine layers.
  std::size_t num_layers() const { return layers_.size(); }
  /// Activation after the last layer.
  Activation output_activation() const { return output_activation_; }
  /// Number of scalars in all weights and biases.
  Eigen::Index num_parameters() const;

  /// The parameters, read-only.
  const std::vector<Layer>& layers() const { return layers_; }
  /// Layer l's parameters for writing values in place; resizing them breaks
  /// every later pass (they check shapes and throw).
  Layer& layer(std::size_t l) { return layers_.at(l); }

  /// Forward pass of input (n_0 × batch, batch ≤ ws.max_batch()), keeping
  /// what backward() needs in `ws`; returns ws.output() (n_L × batch), valid
  /// until the next pass on `ws`. Pass column-major matrices or their column
  /// blocks: anything else makes Eigen::Ref copy (and allocate).
  Eigen::Ref<const Matrix> forward(const Eigen::Ref<const Matrix>& input, Workspace& ws) const;

  /// Backward pass of the last forward() on `ws`: given d_output =
  /// ∂loss/∂output (n_L × batch), overwrites `grads` with ∂loss/∂parameters
  /// and, when d_input is not null, *d_input with ∂loss/∂input (resized to
  /// n_0 × batch: size it once to stay allocation-free; it must not alias
  /// d_output). Throws std::invalid_argument on a shape mismatch or when `ws`
  /// holds no forward.
  void backward(Workspace& ws, const Eigen::Ref<const Matrix>& d_output, Gradients& grads,
                Matrix* d_input = nullptr) const;

  /// Only ∂loss/∂input of the last forward() on `ws`, skipping the weight
  /// gradients: DDPG's actor update needs ∂Q/∂a from the critic but never
  /// the critic's own gradients, and skipping them halves the critic's
  /// backward time (one product per layer instead of two). Rows
  /// [first_input, n_0) of ∂loss/∂input go to d_input, resized to
  /// (n_0 − first_input) × batch (size it once): a critic's input [s; a]
  /// with first_input = dim s gives ∂Q/∂a alone, and the first layer's
  /// product shrinks to those rows.
  void backward_input(Workspace& ws, const Eigen::Ref<const Matrix>& d_output, Matrix& d_input,
                      Eigen::Index first_input = 0) const;

  /// backward(ws, d_output, grads, d_input), adam.step(*this, grads) and,
  /// when target is not null, polyak_update(*target, *this, tau), with the
  /// same results bit for bit, but fused layer by layer: each layer's
  /// parameters are updated right after its gradient and the layer below's
  /// δ are computed, while the gradient and the weights are still in cache,
  /// in one pass that reads and writes θ, m, v (and θ') once. Each layer's
  /// gradient lives in a scratch buffer of `ws` only while Adam uses it,
  /// so `grads` is left unchanged, except with gradient clipping
  /// (max_grad_norm > 0): the global norm needs every gradient first, so
  /// the three steps then run one after the other and `grads` holds the
  /// gradients as backward() leaves them. Throws std::invalid_argument
  /// on any shape mismatch or τ outside [0, 1], before changing anything.
  void backward_step(Workspace& ws, const Eigen::Ref<const Matrix>& d_output, Gradients& grads,
                     BasicAdam<Scalar>& adam, BasicMlp* target = nullptr, double tau = 0.0,
                     Matrix* d_input = nullptr);

  /// Output for one sample (action selection): a chain of matrix-vector
  /// products without the input copy forward() makes. Uses column 0 of `ws`
  /// (a workspace with max_batch 1 is enough) and invalidates a pending
  /// backward on it. `output` must have n_L rows.
  void infer(const Eigen::Ref<const Vector>& input, Eigen::Ref<Vector> output,
             Workspace& ws) const;

private:
  void check_workspace(const Workspace& ws) const;
  /// Checks the workspace, that it holds a forward pass and d_output's
  /// shape; returns the batch size.
  Eigen::Index check_backward(const Workspace& ws, const Eigen::Ref<const Matrix>& d_output) const;
  /// Shared backward: layer l's weight gradients go to the (weight, bias)
  /// maps gradients_of(l) returns (none for NoGradients, see mlp.cpp), rows
  /// [first_input, n_0) of ∂loss/∂input to d_input when it is not null;
  /// after_layer(l) runs once layer l's gradients and the δ of the layer
  /// below are computed (layer l's parameters are not read after that).
  template <typename GradientsOf, typename AfterLayer>
  void backward_impl(Workspace& ws, const Eigen::Ref<const Matrix>& d_output,
                     GradientsOf&& gradients_of, Matrix* d_input, Eigen::Index first_input,
                     AfterLayer&& after_layer) const;

  std::vector<Eigen::Index> sizes_;
  Activation output_activation_;
  std::vector<Layer> layers_;
};

/// Single-precision net (training and acting) and its double-precision twin
/// (gradient checks).
using Mlp = BasicMlp<float>;
using MlpD = BasicMlp<double>;

extern template class BasicMlp<float>;
extern template class BasicMlp<double>;

}  // namespace dtec::nn
