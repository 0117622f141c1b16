#pragma once
/// Internal helpers shared by the nn sources (not installed: include/ has
/// the public interface).
#include <algorithm>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#if defined(__x86_64__) || defined(_M_X64)
#include <xmmintrin.h>
#define DTEC_NN_HAS_MXCSR 1
#endif

#include "dtec/nn/dense_layer.hpp"

namespace dtec::nn::detail {

/// Flush-to-zero and denormals-are-zero on this thread while in scope; the
/// caller's floating-point mode is restored on exit (exceptions included).
///
/// Why: training produces subnormal floats as a matter of course (Adam's
/// moments of a parameter whose gradient has become zero, e.g. behind a
/// saturated tanh or a dead ReLU, decay geometrically through the subnormal
/// range), and x86 arithmetic on subnormals is ~100× slower: measured, a
/// 57-256-256-256-16 actor step went from 2.1 ms to 4.6 ms. Values below
/// 1.2e-38 carry no information for training, and the result stays
/// deterministic. Scoped rather than global so that the library does not
/// change its caller's arithmetic. A no-op where we have no MXCSR.
class FlushDenormalsScope {
public:
#ifdef DTEC_NN_HAS_MXCSR
  FlushDenormalsScope() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | kFlushToZero | kDenormalsAreZero); }
  ~FlushDenormalsScope() { _mm_setcsr(saved_); }
#else
  FlushDenormalsScope() = default;
#endif
  FlushDenormalsScope(const FlushDenormalsScope&) = delete;
  FlushDenormalsScope& operator=(const FlushDenormalsScope&) = delete;

private:
#ifdef DTEC_NN_HAS_MXCSR
  static constexpr unsigned kFlushToZero = 0x8000;      // MXCSR.FZ: subnormal results → 0
  static constexpr unsigned kDenormalsAreZero = 0x0040;  // MXCSR.DAZ: subnormal inputs → 0
  unsigned saved_;
#endif
};

/// Smallest tile ≤ max_tile that splits `total` into equal-as-possible parts
/// (so no tile is a sliver).
inline Eigen::Index even_tile(Eigen::Index total, Eigen::Index max_tile) {
  const Eigen::Index tiles = (total + max_tile - 1) / max_tile;
  return (total + tiles - 1) / tiles;
}

/// dst = lhs·rhs (dst must not alias lhs or rhs) without heap allocation.
///
/// Why the tiling: Eigen's GEMM packs panels of both operands into scratch
/// buffers of kc·mc and kc·nc scalars (kc ≤ depth, mc ≤ rows, nc ≤ cols) and
/// takes them from the stack only up to EIGEN_STACK_ALLOCATION_LIMIT bytes
/// (128 KiB by default), from the heap above it: a 256×256 by 256×64 float
/// product already wants 256 KiB. Splitting the product into tiles whose
/// panels fit under the limit keeps every pass allocation-free whatever cache
/// sizes Eigen detected, for the price of packing the shared operand once per
/// tile (a copy that is small next to the multiply). The no-allocation test
/// (tests/nn/no_allocation_test.cpp) checks this.
template <typename Dst, typename Lhs, typename Rhs>
void assign_product(Dst&& dst, const Lhs& lhs, const Rhs& rhs) {
  using Scalar = typename std::decay_t<Dst>::Scalar;
  constexpr Eigen::Index kLimit = EIGEN_STACK_ALLOCATION_LIMIT / sizeof(Scalar);
  static_assert(kLimit >= 256, "EIGEN_STACK_ALLOCATION_LIMIT too small for tiled products");
  const Eigen::Index m = dst.rows();
  const Eigen::Index n = dst.cols();
  const Eigen::Index k = lhs.cols();
  if (m == 0 || n == 0) return;
  if (k == 0) {
    dst.setZero();
    return;
  }
  // Depth is tiled only beyond kLimit/16 (2048 floats: deeper than any layer
  // here), so that row and column tiles stay at least 16 wide.
  const Eigen::Index kt = std::min(k, kLimit / 16);
  const Eigen::Index mt = even_tile(m, kLimit / kt);
  const Eigen::Index nt = even_tile(n, kLimit / kt);
  for (Eigen::Index k0 = 0; k0 < k; k0 += kt) {
    const Eigen::Index kk = std::min(kt, k - k0);
    for (Eigen::Index j0 = 0; j0 < n; j0 += nt) {
      const Eigen::Index nn = std::min(nt, n - j0);
      for (Eigen::Index i0 = 0; i0 < m; i0 += mt) {
        const Eigen::Index mm = std::min(mt, m - i0);
        if (k0 == 0) {
          dst.block(i0, j0, mm, nn).noalias() = lhs.block(i0, k0, mm, kk) * rhs.block(k0, j0, kk, nn);
        } else {
          dst.block(i0, j0, mm, nn).noalias() += lhs.block(i0, k0, mm, kk) * rhs.block(k0, j0, kk, nn);
        }
      }
    }
  }
}

/// True iff a and b have the same number of layers and every weight and bias
/// has the same shape.
template <typename Scalar>
bool same_shapes(const std::vector<BasicDenseLayer<Scalar>>& a,
                 const std::vector<BasicDenseLayer<Scalar>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t l = 0; l < a.size(); ++l) {
    if (a[l].weight.rows() != b[l].weight.rows() || a[l].weight.cols() != b[l].weight.cols() ||
        a[l].bias.size() != b[l].bias.size()) {
      return false;
    }
  }
  return true;
}

/// "57-256-16" (for messages).
inline std::string sizes_string(const std::vector<Eigen::Index>& sizes) {
  std::string s;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (i > 0) s += '-';
    s += std::to_string(sizes[i]);
  }
  return s;
}

/// Layer shapes as sizes n_0-…-n_L ("57-256-16"), for messages.
template <typename Scalar>
std::string shapes_string(const std::vector<BasicDenseLayer<Scalar>>& layers) {
  std::vector<Eigen::Index> sizes;
  if (!layers.empty()) sizes.push_back(layers.front().weight.cols());
  for (const auto& layer : layers) sizes.push_back(layer.weight.rows());
  return sizes_string(sizes);
}

}  // namespace dtec::nn::detail
