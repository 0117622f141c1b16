#pragma once
/// Array-based complete 8-ary reduction tree: the shared storage of SumTree
/// and MinTree. Each node holds Combine over its eight children; the eight
/// children of a node are adjacent (one 64-byte cache line of doubles), the
/// leaves are padded to a power of eight with the operation's identity, and
/// the root is the single node of the top level.
///
/// Why eight children rather than two: a lookup or an update touches one
/// node per level, and at the capacities of interest the lower levels do not
/// fit in the caches. A binary tree of 10^6 leaves has 20 levels; this one
/// has 7, each read one cache line, so a descent costs about a third of the
/// cache misses (the per-level work, a scan of 8 children, is in registers).
#include <cstddef>
#include <span>
#include <stdexcept>
#include <vector>

namespace dtec::replay {

/// Fixed-capacity reduction tree over doubles. `Combine` provides
/// `static double identity()` and `static double apply(double, double)`.
/// Every node is always exactly the left-to-right Combine of its children:
/// set() recomputes the path to the root from the children instead of
/// applying deltas, so no rounding drift accumulates and the tree is a pure
/// function of its leaves.
template <typename Combine>
class SegmentTree {
public:
  static constexpr std::size_t kArity = 8;

  /// An empty tree (capacity 0); only assignment makes it usable.
  SegmentTree() = default;

  /// `capacity` leaves, all equal to the identity.
  explicit SegmentTree(std::size_t capacity) : capacity_(capacity) {
    if (capacity == 0) return;
    // Levels from the root (1 node) down to the leaves (a power of 8 ≥
    // capacity, at least 8 so that the root has a full group of children).
    std::size_t width = 1;
    std::size_t offset = 0;
    do {
      level_offset_.push_back(offset);
      offset += width;
      width *= kArity;
    } while (width / kArity < capacity || level_offset_.size() < 2);
    // level_offset_.back() is the leaf level; its width is the last `width / kArity`.
    leaf_width_ = width / kArity;
    nodes_.assign(offset, Combine::identity());
  }

  /// Bytes the nodes of a tree of `capacity` leaves take (the memory
  /// pre-flight of a run): the same levels the constructor lays out.
  static std::size_t bytes_for(std::size_t capacity) {
    if (capacity == 0) return 0;
    std::size_t width = 1, nodes = 0, levels = 0;
    do {
      nodes += width;
      width *= kArity;
      ++levels;
    } while (width / kArity < capacity || levels < 2);
    return nodes * sizeof(double);
  }

  /// Number of usable leaves.
  std::size_t capacity() const { return capacity_; }

  /// Sets leaf i (i < capacity) and recomputes its ancestors; O(log M).
  void set(std::size_t i, double value) {
    if (i >= capacity_) throw std::out_of_range("SegmentTree::set: leaf index out of range");
    std::size_t level = level_offset_.size() - 1;
    nodes_[level_offset_[level] + i] = value;
    while (level > 0) {
      const std::size_t first = level_offset_[level] + i / kArity * kArity;
      i /= kArity;
      --level;
      nodes_[level_offset_[level] + i] = combine_group(first);
    }
  }

  /// Value of leaf i (i < capacity).
  double get(std::size_t i) const {
    if (i >= capacity_) throw std::out_of_range("SegmentTree::get: leaf index out of range");
    return nodes_[leaf_offset() + i];
  }

  /// The leaves, in index order (capacity values).
  std::span<const double> leaves() const {
    return std::span<const double>(nodes_).subspan(capacity_ == 0 ? 0 : leaf_offset(), capacity_);
  }

  /// Combine over all leaves (the identity for an empty tree).
  double reduce() const { return capacity_ == 0 ? Combine::identity() : nodes_[0]; }

  /// Replaces all leaves (values.size() == capacity) and rebuilds the inner
  /// nodes bottom-up in O(capacity); gives the same node values as the
  /// equivalent sequence of set() calls.
  void assign(std::span<const double> values) {
    if (values.size() != capacity_) throw std::invalid_argument("SegmentTree::assign: size mismatch");
    if (capacity_ == 0) return;
    const std::size_t leaves_at = leaf_offset();
    for (std::size_t i = 0; i < capacity_; ++i) nodes_[leaves_at + i] = values[i];
    for (std::size_t i = capacity_; i < leaf_width_; ++i) nodes_[leaves_at + i] = Combine::identity();
    for (std::size_t level = level_offset_.size() - 1; level > 0; --level) {
      const std::size_t parents = (level_offset_[level] - level_offset_[level - 1]);
      for (std::size_t p = 0; p < parents; ++p) {
        nodes_[level_offset_[level - 1] + p] = combine_group(level_offset_[level] + p * kArity);
      }
    }
  }

protected:
  /// Number of levels, the root's included (≥ 2 for a usable tree).
  std::size_t levels() const { return level_offset_.size(); }
  /// Index in nodes() of the first node of `level` (0 = root).
  std::size_t level_offset(std::size_t level) const { return level_offset_[level]; }
  /// Index in nodes() of leaf 0.
  std::size_t leaf_offset() const { return level_offset_.back(); }
  /// All nodes, level by level from the root; the children of node j of a
  /// level are nodes kArity·j … kArity·j + 7 of the next.
  const std::vector<double>& nodes() const { return nodes_; }

private:
  /// Combine over the kArity nodes starting at `first`, left to right.
  double combine_group(std::size_t first) const {
    double r = nodes_[first];
    for (std::size_t k = 1; k < kArity; ++k) r = Combine::apply(r, nodes_[first + k]);
    return r;
  }

  std::size_t capacity_ = 0;
  std::size_t leaf_width_ = 0;             // padded number of leaves, a power of kArity
  std::vector<std::size_t> level_offset_;  // first node of each level, root first
  std::vector<double> nodes_;
};

}  // namespace dtec::replay
