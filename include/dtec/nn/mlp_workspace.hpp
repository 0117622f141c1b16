#pragma once
/// Scratch buffers of one Mlp's forward and backward passes, allocated once
/// for a maximum batch size.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "dtec/nn/dense_layer.hpp"
#include "dtec/nn/product_workspace.hpp"

namespace dtec::nn {

template <typename Scalar>
class BasicMlp;

/// Everything forward(), backward() and backward_step() write: the
/// activations and deltas, sized at construction for batches of up to
/// max_batch samples, and the scratch of the matrix products and of
/// backward_step's layer gradient, which grow in the first passes (warm-up).
/// After that no pass allocates. The caller owns all of it: nets share no
/// hidden per-thread state, so any number of nets, agents or batched runs
/// may share a thread, each pass with its own workspace.
///
/// Only post-activations are kept (not pre-activations z): the derivative of
/// every activation used here is a function of its output (ReLU: y > 0,
/// tanh: 1 − y², sigmoid: y(1 − y)), so storing z as well would double the
/// memory traffic for nothing.
///
/// One workspace belongs to one forward/backward pair at a time: a second
/// forward() (or infer()) overwrites what backward() would read.
template <typename Scalar>
class BasicMlpWorkspace {
public:
  using Matrix = MatrixX<Scalar>;  ///< features × samples

  /// Buffers for `net`'s shape and up to `max_batch` (≥ 1) samples; throws
  /// std::invalid_argument otherwise.
  BasicMlpWorkspace(const BasicMlp<Scalar>& net, Eigen::Index max_batch);

  /// Largest batch (number of columns) forward() accepts.
  Eigen::Index max_batch() const { return max_batch_; }

  /// Batch size of the last forward(); 0 before any, or after infer().
  Eigen::Index batch() const { return batch_; }

  /// Output of the last forward(), output_size × batch().
  Eigen::Ref<const Matrix> output() const { return activations_.back().leftCols(batch_); }

  /// Input (l = 0) or post-activation of layer l (1 ≤ l ≤ layers) of the last
  /// forward(), full max_batch columns; the first batch() are valid.
  const Matrix& activation(std::size_t l) const { return activations_.at(l); }

private:
  friend class BasicMlp<Scalar>;

  /// activations_[0] is a copy of the input (backward needs it for the first
  /// layer's weight gradient, and the caller's buffer may be gone by then);
  /// activations_[l + 1] is layer l's output.
  std::vector<Matrix> activations_;
  /// deltas_[l] = ∂loss/∂z of layer l (out_l × max_batch).
  std::vector<Matrix> deltas_;
  /// Scratch of every product of the passes on this workspace.
  BasicProductWorkspace<Scalar> products_;
  /// backward_step's gradient of one layer (∂W, then ∂b on a 64-byte
  /// boundary), read by Adam right after the product writes it: grown to the
  /// largest layer (mlp.cpp, LayerGradient).
  std::vector<Scalar, Eigen::aligned_allocator<Scalar>> layer_gradient_;
  Eigen::Index max_batch_;
  Eigen::Index batch_ = 0;
};

/// Single- and double-precision workspaces.
using MlpWorkspace = BasicMlpWorkspace<float>;
using MlpWorkspaceD = BasicMlpWorkspace<double>;

extern template class BasicMlpWorkspace<float>;
extern template class BasicMlpWorkspace<double>;

}  // namespace dtec::nn
