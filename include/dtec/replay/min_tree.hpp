#pragma once
/// Min tree: the smallest stored sampling weight, which gives the largest
/// importance weight (eq. ISweight) used to normalise all weights.
#include <limits>

#include "dtec/replay/segment_tree.hpp"

namespace dtec::replay {

/// Minimum with identity +∞ (so unused leaves never win).
struct MinCombine {
  static double identity() { return std::numeric_limits<double>::infinity(); }  ///< empty min
  static double apply(double a, double b) { return b < a ? b : a; }
};

/// Fixed-capacity tree giving the minimum leaf in O(1) after O(log M) updates.
/// Leaves never set stay +∞.
class MinTree : public SegmentTree<MinCombine> {
public:
  using SegmentTree<MinCombine>::SegmentTree;

  /// Smallest leaf (+∞ when no leaf was set).
  double min() const { return reduce(); }
};

}  // namespace dtec::replay
