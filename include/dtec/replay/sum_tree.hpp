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

  /// leaves[b] = find_prefix(u[b]) for every b, with the same results, the
  /// descents interleaved level by level so that their cache misses overlap
  /// (a batch of B lookups in a tree larger than the caches costs about one
  /// lookup's latency per level instead of B). Overwrites u (scratch).
  /// Throws std::invalid_argument when the sizes differ, std::logic_error
  /// as find_prefix does.
  void find_prefixes(std::span<double> u, std::span<std::size_t> leaves) const;

private:
  /// u clamped into [0, total) (NaN → 0); throws when total ≤ 0.
  double clamp_query(double u) const;
  /// One level of a descent: from node j of level − 1 to its child that
  /// holds u (u relative to node j's range on entry, to the child's after).
  void descend(std::size_t level, std::size_t& j, double& u) const;
};

}  // namespace dtec::replay
