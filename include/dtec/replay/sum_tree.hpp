#pragma once
/// Sum tree for proportional prioritised sampling (Schaul et al. 2016, the
/// paper's "sum-tree sampling, O(log M)").
#include <cstddef>
#include <span>

#include "dtec/replay/segment_tree.hpp"

namespace dtec::replay {

/// Addition with identity 0.
struct SumCombine {
  static double identity() { return 0.0; }                      ///< empty sum
  static double apply(double a, double b) { return a + b; }
};

/// Fixed-capacity tree of non-negative leaf values (sampling weights p^β1)
/// with O(log M) update, total, and inverse-prefix-sum lookup.
class SumTree : public SegmentTree<SumCombine> {
public:
  using SegmentTree<SumCombine>::SegmentTree;

  /// Sets leaf i to `value`, which must be finite and ≥ 0
  /// (std::invalid_argument otherwise); O(log M).
  void set(std::size_t i, double value);

  /// Replaces all leaves (each finite and ≥ 0); O(M).
  void assign(std::span<const double> values);

  /// Σ of all leaves.
  double total() const { return reduce(); }

  /// Leaf i with prefix(i) ≤ u < prefix(i) + value(i), where prefix(i) is
  /// the sum of leaves before i; O(log M). Robust to rounding: u is clamped
  /// into [0, total) (NaN → 0), and the result is always a leaf with a
  /// positive value and an index < capacity. Throws std::logic_error when
  /// total() is not positive (nothing to sample).
  std::size_t find_prefix(double u) const;
};

}  // namespace dtec::replay
