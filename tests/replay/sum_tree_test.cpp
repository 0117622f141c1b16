#include "dtec/replay/sum_tree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "dtec/replay/min_tree.hpp"
#include "dtec/util/rng.hpp"

namespace dtec::replay {
namespace {

// Powers of two and of eight (the tree's arity) and their neighbours.
const std::vector<std::size_t> kSizes = {1,   2,   3,   5,   7,    8,    9,    16,   17,  31,
                                         63,  64,  65,  100, 511,  512,  513,  1000, 1023, 1024,
                                         1025, 4095, 4096, 4097};

// Smallest i with prefix[i+1] > u, where prefix is the sequential sum.
std::size_t brute_force_find(const std::vector<double>& values, double u) {
  double prefix = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    prefix += values[i];
    if (u < prefix) return i;
  }
  return values.size();
}

TEST(SumTree, MatchesBruteForcePrefixSumOnIntegers) {
  // Integer leaves make every partial sum exact, so the tree's pairwise sums
  // and the sequential prefix agree bit for bit and lookups must match.
  Rng rng(11);
  for (const std::size_t m : kSizes) {
    SumTree tree(m);
    std::vector<double> values(m, 0.0);
    for (std::size_t i = 0; i < m; ++i) {
      values[i] = rng.bernoulli(0.25) ? 0.0 : static_cast<double>(1 + rng.uniform_index(100));
      tree.set(i, values[i]);
    }
    if (std::all_of(values.begin(), values.end(), [](double v) { return v == 0.0; })) {
      values[m - 1] = 3.0;
      tree.set(m - 1, 3.0);
    }
    double total = 0.0;
    for (const double v : values) total += v;
    ASSERT_EQ(tree.total(), total) << "m = " << m;
    for (std::size_t i = 0; i < m; ++i) ASSERT_EQ(tree.get(i), values[i]);
    for (int q = 0; q < 2000; ++q) {
      const double u = rng.uniform01() * total;
      ASSERT_EQ(tree.find_prefix(u), brute_force_find(values, u)) << "m = " << m << " u = " << u;
    }
    // Exact segment boundaries: u = prefix(i) belongs to leaf i (if positive).
    double prefix = 0.0;
    for (std::size_t i = 0; i < m; ++i) {
      if (values[i] > 0.0) {
        ASSERT_EQ(tree.find_prefix(prefix), i) << "m = " << m;
      }
      prefix += values[i];
    }
  }
}

TEST(SumTree, MatchesBruteForceOnRealValuesWithinRounding) {
  Rng rng(12);
  for (const std::size_t m : kSizes) {
    SumTree tree(m);
    std::vector<double> values(m);
    for (std::size_t i = 0; i < m; ++i) {
      values[i] = rng.uniform(1e-3, 10.0);
      tree.set(i, values[i]);
    }
    std::vector<double> prefix(m + 1, 0.0);
    for (std::size_t i = 0; i < m; ++i) prefix[i + 1] = prefix[i] + values[i];
    EXPECT_NEAR(tree.total(), prefix[m], 1e-12 * prefix[m]);
    for (int q = 0; q < 2000; ++q) {
      const double u = rng.uniform01() * tree.total();
      const std::size_t i = tree.find_prefix(u);
      ASSERT_LT(i, m);
      const double slack = 1e-9 * prefix[m];
      EXPECT_LE(prefix[i], u + slack);
      EXPECT_LT(u, prefix[i + 1] + slack);
    }
  }
}

TEST(SumTree, NeverReturnsAZeroLeafOrAPaddedIndex) {
  Rng rng(13);
  for (const std::size_t m : kSizes) {
    SumTree tree(m);
    // Sparse positive leaves, including the trailing leaves being zero, so
    // that u near the total has only zero mass to its right.
    std::vector<double> values(m, 0.0);
    for (std::size_t i = 0; i < m; ++i)
      if (rng.bernoulli(0.1)) values[i] = rng.uniform(1e-9, 1.0);
    values[m / 2] = 0.7;
    if (m > 2) values[m - 1] = 0.0;
    for (std::size_t i = 0; i < m; ++i) tree.set(i, values[i]);
    const double total = tree.total();
    const std::vector<double> probes = {0.0,
                                        -1.0,
                                        std::nan(""),
                                        total,
                                        total * 2,
                                        std::nextafter(total, 0.0),
                                        total * (1 - 1e-16),
                                        std::numeric_limits<double>::infinity()};
    for (const double u : probes) {
      const std::size_t i = tree.find_prefix(u);
      ASSERT_LT(i, m) << "u = " << u;
      ASSERT_GT(values[i], 0.0) << "m = " << m << " u = " << u;
    }
    for (int q = 0; q < 5000; ++q) {
      const std::size_t i = tree.find_prefix(rng.uniform01() * total);
      ASSERT_LT(i, m);
      ASSERT_GT(values[i], 0.0);
    }
  }
}

TEST(SumTree, BatchedLookupsEqualSingleOnes) {
  Rng rng(15);
  for (const std::size_t m : kSizes) {
    SumTree tree(m);
    std::vector<double> values(m, 0.0);
    for (std::size_t i = 0; i < m; ++i) values[i] = rng.bernoulli(0.3) ? 0.0 : rng.uniform(1e-6, 3.0);
    values[m - 1] = 0.5;
    for (std::size_t i = 0; i < m; ++i) tree.set(i, values[i]);
    const double total = tree.total();
    std::vector<double> u = {0.0, -1.0, std::nan(""), total, std::nextafter(total, 0.0),
                             std::numeric_limits<double>::infinity()};
    for (int q = 0; q < 200; ++q) u.push_back(rng.uniform01() * total);
    std::vector<std::size_t> expected;
    for (const double x : u) expected.push_back(tree.find_prefix(x));
    std::vector<std::size_t> got(u.size());
    tree.find_prefixes(u, got);
    ASSERT_EQ(got, expected) << "m = " << m;
  }
  SumTree tree(4);
  tree.set(0, 1.0);
  std::vector<double> u(3);
  std::vector<std::size_t> out(2);
  EXPECT_THROW(tree.find_prefixes(u, out), std::invalid_argument);
}

TEST(SumTree, ClampsOutOfRangeQueriesToTheEnds) {
  SumTree tree(5);
  tree.set(1, 2.0);
  tree.set(3, 1.0);
  EXPECT_EQ(tree.find_prefix(-5.0), 1u);
  EXPECT_EQ(tree.find_prefix(std::nan("")), 1u);
  EXPECT_EQ(tree.find_prefix(3.0), 3u);
  EXPECT_EQ(tree.find_prefix(100.0), 3u);
  EXPECT_EQ(tree.find_prefix(1.999), 1u);
  EXPECT_EQ(tree.find_prefix(2.0), 3u);
}

TEST(SumTree, HasNoDriftAfterManyUpdates) {
  // Parents are recomputed from children, so the tree after any history
  // equals a tree built directly from its final leaves, and clearing all but
  // one leaf leaves exactly that leaf's value (a delta-updated tree keeps
  // rounding residue).
  Rng rng(14);
  const std::size_t m = 1000;
  SumTree tree(m);
  for (int step = 0; step < 100000; ++step)
    tree.set(rng.uniform_index(m), rng.uniform(0.0, 1e6) * rng.uniform01());
  SumTree rebuilt(m);
  rebuilt.assign(tree.leaves());
  EXPECT_EQ(tree.total(), rebuilt.total());
  for (std::size_t i = 0; i < m; ++i) tree.set(i, 0.0);
  tree.set(417, 0.1);
  EXPECT_EQ(tree.total(), 0.1);
  EXPECT_EQ(tree.find_prefix(0.05), 417u);
}

TEST(SumTree, CapacityOne) {
  SumTree tree(1);
  EXPECT_EQ(tree.capacity(), 1u);
  tree.set(0, 2.5);
  EXPECT_EQ(tree.total(), 2.5);
  EXPECT_EQ(tree.find_prefix(0.0), 0u);
  EXPECT_EQ(tree.find_prefix(2.4), 0u);
  EXPECT_EQ(tree.find_prefix(9.0), 0u);
}

TEST(SumTree, RejectsBadInput) {
  SumTree tree(4);
  EXPECT_THROW(tree.find_prefix(0.0), std::logic_error);  // total is 0
  EXPECT_THROW(tree.set(4, 1.0), std::out_of_range);
  EXPECT_THROW(tree.set(0, -1.0), std::invalid_argument);
  EXPECT_THROW(tree.set(0, std::nan("")), std::invalid_argument);
  EXPECT_THROW(tree.set(0, std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(tree.get(7), std::out_of_range);
  EXPECT_EQ(tree.total(), 0.0);
}

TEST(MinTree, MatchesMinElementUnderRandomUpdates) {
  Rng rng(15);
  for (const std::size_t m : kSizes) {
    MinTree tree(m);
    EXPECT_EQ(tree.min(), std::numeric_limits<double>::infinity());
    std::vector<double> values(m, std::numeric_limits<double>::infinity());
    for (int step = 0; step < 3000; ++step) {
      const std::size_t i = rng.uniform_index(m);
      values[i] = rng.uniform(1e-6, 100.0);
      tree.set(i, values[i]);
      ASSERT_EQ(tree.min(), *std::min_element(values.begin(), values.end())) << "m = " << m;
    }
    // Raising the current minimum must expose the next one.
    const auto it = std::min_element(values.begin(), values.end());
    const std::size_t at = static_cast<std::size_t>(it - values.begin());
    values[at] = 1e9;
    tree.set(at, 1e9);
    EXPECT_EQ(tree.min(), *std::min_element(values.begin(), values.end()));
  }
}

}  // namespace
}  // namespace dtec::replay
