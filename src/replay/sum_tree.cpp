#include "dtec/replay/sum_tree.hpp"

#include <cmath>
#include <stdexcept>

namespace dtec::replay {

namespace {
void check_leaf(double value) {
  // A negative or non-finite leaf would break both the "never a zero leaf"
  // guarantee of find_prefix and every probability derived from total().
  if (!(value >= 0.0) || !std::isfinite(value))
    throw std::invalid_argument("SumTree: leaf values must be finite and >= 0");
}
}  // namespace

void SumTree::set(std::size_t i, double value) {
  check_leaf(value);
  SegmentTree<SumCombine>::set(i, value);
}

void SumTree::assign(std::span<const double> values) {
  for (const double v : values) check_leaf(v);
  SegmentTree<SumCombine>::assign(values);
}

std::size_t SumTree::find_prefix(double u) const {
  const double sum = total();
  if (!(sum > 0.0)) throw std::logic_error("SumTree::find_prefix: total is not positive");
  if (!(u >= 0.0)) {
    u = 0.0;  // negative or NaN
  } else if (u >= sum) {
    u = std::nextafter(sum, 0.0);
  }
  const std::vector<double>& n = nodes();
  std::size_t j = 1;
  while (j < base()) {
    const std::size_t left = 2 * j;
    // Go right only into positive mass: rounding can leave u at or past the
    // left sum when everything to the right is zero (or padding), and the
    // subtree entered must always have a positive sum so that the descent
    // ends on a positive leaf. After u -= left, u may exceed the right
    // subtree's sum by rounding; the same rule then walks to its last
    // positive leaf.
    if (u < n[left] || !(n[left + 1] > 0.0)) {
      j = left;
    } else {
      u -= n[left];
      j = left + 1;
    }
  }
  return j - base();
}

}  // namespace dtec::replay
