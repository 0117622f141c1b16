#pragma once
/// Scratch of the module's matrix products, owned by whoever runs them.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "dtec/nn/prefetch_queue.hpp"

namespace dtec::nn {

/// What the matrix products of a pass write besides their result
/// (src/nn/gemm.cpp): the packed panels of Eigen's GEMM, the transposed
/// operand and result of our kernels, and the prefetch queue those
/// kernels drain. Every BasicMlpWorkspace holds one, so the scratch of a
/// pass belongs to whoever owns its workspace: several nets or agents on one
/// thread, or passes run side by side, share nothing hidden.
///
/// Each buffer grows to the largest product it has served and never
/// shrinks, so the first passes of a shape allocate (warm-up) and later ones
/// do not. What a buffer holds between products does not matter: every
/// product overwrites what it reads.
template <typename Scalar>
class BasicProductWorkspace {
public:
  /// Aligned to Eigen's packets, as its GEMM requires of packed panels.
  using Buffer = std::vector<Scalar, Eigen::aligned_allocator<Scalar>>;

  /// The left-hand side panel of Eigen's GEMM, at least `size` scalars.
  Scalar* packed_lhs(Eigen::Index size) { return reserve(packed_lhs_, size); }
  /// The right-hand side panel of Eigen's GEMM, at least `size` scalars.
  Scalar* packed_rhs(Eigen::Index size) { return reserve(packed_rhs_, size); }
  /// A transposed operand of our kernels, at least `size` scalars.
  Scalar* transposed_operand(Eigen::Index size) { return reserve(operand_, size); }
  /// A transposed result of our kernels, at least `size` scalars.
  Scalar* transposed_result(Eigen::Index size) { return reserve(result_, size); }

  /// What the caller reads right after the next products (a hint).
  PrefetchQueue& prefetch() { return prefetch_; }

private:
  static Scalar* reserve(Buffer& buffer, Eigen::Index size) {
    if (static_cast<Eigen::Index>(buffer.size()) < size) buffer.resize(static_cast<std::size_t>(size));
    return buffer.data();
  }

  Buffer packed_lhs_, packed_rhs_, operand_, result_;
  PrefetchQueue prefetch_;
};

/// Single- and double-precision product workspaces.
using ProductWorkspace = BasicProductWorkspace<float>;
using ProductWorkspaceD = BasicProductWorkspace<double>;

}  // namespace dtec::nn
