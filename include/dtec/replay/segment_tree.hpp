#pragma once
/// Array-based complete binary reduction tree: the shared storage of SumTree
/// and MinTree. Leaves are padded to a power of two with the operation's
/// identity; node j holds Combine(node 2j, node 2j+1), the root is node 1.
#include <bit>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <vector>

namespace dtec::replay {

/// Fixed-capacity reduction tree over doubles. `Combine` provides
/// `static double identity()` and `static double apply(double, double)`.
/// Every node is always exactly Combine(children): set() recomputes the path
/// to the root from the children instead of applying deltas, so no rounding
/// drift accumulates and the tree is a pure function of its leaves.
template <typename Combine>
class SegmentTree {
public:
  /// An empty tree (capacity 0); only assignment makes it usable.
  SegmentTree() = default;

  /// `capacity` leaves, all equal to the identity.
  explicit SegmentTree(std::size_t capacity)
      : capacity_(capacity),
        base_(capacity == 0 ? 0 : std::bit_ceil(capacity)),
        nodes_(2 * base_, Combine::identity()) {}

  /// Number of usable leaves.
  std::size_t capacity() const { return capacity_; }

  /// Sets leaf i (i < capacity) and recomputes its ancestors; O(log capacity).
  void set(std::size_t i, double value) {
    if (i >= capacity_) throw std::out_of_range("SegmentTree::set: leaf index out of range");
    std::size_t j = base_ + i;
    nodes_[j] = value;
    for (j /= 2; j >= 1; j /= 2) nodes_[j] = Combine::apply(nodes_[2 * j], nodes_[2 * j + 1]);
  }

  /// Value of leaf i (i < capacity).
  double get(std::size_t i) const {
    if (i >= capacity_) throw std::out_of_range("SegmentTree::get: leaf index out of range");
    return nodes_[base_ + i];
  }

  /// The leaves, in index order (capacity values).
  std::span<const double> leaves() const {
    return std::span<const double>(nodes_).subspan(base_, capacity_);
  }

  /// Combine over all leaves (the identity for an empty tree).
  double reduce() const { return capacity_ == 0 ? Combine::identity() : nodes_[1]; }

  /// Replaces all leaves (values.size() == capacity) and rebuilds the inner
  /// nodes bottom-up in O(capacity); gives the same node values as the
  /// equivalent sequence of set() calls.
  void assign(std::span<const double> values) {
    if (values.size() != capacity_) throw std::invalid_argument("SegmentTree::assign: size mismatch");
    for (std::size_t i = 0; i < capacity_; ++i) nodes_[base_ + i] = values[i];
    for (std::size_t i = capacity_; i < base_; ++i) nodes_[base_ + i] = Combine::identity();
    // Inner nodes are [1, base); children before parents.
    for (std::size_t j = base_; j-- > 1;) nodes_[j] = Combine::apply(nodes_[2 * j], nodes_[2 * j + 1]);
  }

protected:
  /// Index of the first leaf in nodes_ (a power of two, ≥ capacity).
  std::size_t base() const { return base_; }
  /// All nodes; index 0 is unused, 1 is the root, [base, 2·base) the leaves.
  const std::vector<double>& nodes() const { return nodes_; }

private:
  std::size_t capacity_ = 0;
  std::size_t base_ = 0;
  std::vector<double> nodes_;
};

}  // namespace dtec::replay
