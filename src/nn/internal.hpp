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
