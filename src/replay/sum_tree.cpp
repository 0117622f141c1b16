#include "dtec/replay/sum_tree.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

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

double SumTree::clamp_query(double u) const {
  const double sum = total();
  if (!(sum > 0.0)) throw std::logic_error("SumTree::find_prefix: total is not positive");
  if (!(u >= 0.0)) return 0.0;  // negative or NaN
  if (u >= sum) return std::nextafter(sum, 0.0);
  return u;
}

void SumTree::descend(std::size_t level, std::size_t& j, double& u) const {
  const std::vector<double>& n = nodes();
  const std::size_t first = level_offset(level) + j * kArity;
  // The first child whose mass covers u, subtracting the mass of those
  // passed. Rounding can leave u at or past the last positive child's range
  // (the children's sum need not equal the parent's in the last bit): then
  // the descent takes the last child with positive mass and from there the
  // last positive leaf (u = ∞ passes every child). A child entered always
  // has a positive sum, so the descent ends on a positive leaf; zero-mass
  // children (padding included) are never entered.
  std::size_t chosen = kArity;
  std::size_t last_positive = kArity;
  for (std::size_t k = 0; k < kArity; ++k) {
    const double mass = n[first + k];
    if (!(mass > 0.0)) continue;
    last_positive = k;
    if (u < mass) {
      chosen = k;
      break;
    }
    u -= mass;
  }
  if (chosen == kArity) {
    chosen = last_positive;
    u = std::numeric_limits<double>::infinity();
  }
  j = j * kArity + chosen;
}

std::size_t SumTree::find_prefix(double u) const {
  u = clamp_query(u);
  std::size_t j = 0;  // node index within its level
  for (std::size_t level = 1; level < levels(); ++level) descend(level, j, u);
  return j;
}

void SumTree::find_prefixes(std::span<double> u, std::span<std::size_t> leaves) const {
  if (u.size() != leaves.size()) {
    throw std::invalid_argument("SumTree::find_prefixes: " + std::to_string(u.size()) +
                                " queries but " + std::to_string(leaves.size()) + " results");
  }
  for (std::size_t b = 0; b < u.size(); ++b) {
    u[b] = clamp_query(u[b]);
    leaves[b] = 0;
  }
  // Level by level across the queries: the descents are independent, so
  // their cache misses overlap instead of waiting one after the other.
  for (std::size_t level = 1; level < levels(); ++level) {
    for (std::size_t b = 0; b < u.size(); ++b) descend(level, leaves[b], u[b]);
  }
}

}  // namespace dtec::replay
