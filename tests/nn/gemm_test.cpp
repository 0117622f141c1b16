// The module's products (src/nn/gemm.hpp) against a double-precision
// reference: every operand layout, the shapes the nets use and odd ones
// (tails of a vector, few-row products, strided blocks), the fused forward
// and backward forms, NaN propagation and the claim that a result depends on
// the shapes only.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

#include "../../src/nn/gemm.hpp"
#include "../../src/nn/gemm_kernels.hpp"
#include "dtec/nn/kernels.hpp"

namespace dtec::nn {
namespace {

using detail::Op;
using Index = Eigen::Index;

template <typename Scalar>
MatrixX<Scalar> random_matrix(Index rows, Index cols, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MatrixX<Scalar> m(rows, cols);
  for (Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<Scalar>(u(rng));
  return m;
}

/// A rows×cols block inside a larger matrix, so that its outer stride is not
/// its row count (what leftCols/middleCols of a workspace look like).
template <typename Scalar>
struct Strided {
  MatrixX<Scalar> storage;
  Eigen::Block<MatrixX<Scalar>> block;
  Strided(const MatrixX<Scalar>& value, Index pad_rows, Index pad_cols)
      : storage(MatrixX<Scalar>::Constant(value.rows() + pad_rows, value.cols() + pad_cols,
                                          std::numeric_limits<Scalar>::quiet_NaN())),
        block(storage.block(pad_rows / 2, pad_cols / 2, value.rows(), value.cols())) {
    block = value;
  }
};

Eigen::MatrixXd apply(const Eigen::MatrixXd& m, Op op) { return op == Op::kTransposed ? Eigen::MatrixXd(m.transpose()) : m; }

template <typename Scalar>
double tolerance(Index k) {
  return 4.0 * static_cast<double>(k + 1) * static_cast<double>(std::numeric_limits<Scalar>::epsilon());
}

template <typename Scalar>
class GemmTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(GemmTest, Scalars);

// (m, n, k): the update's shapes at K = 4 (57 state and 16 action inputs,
// 256 hidden units, batch 64), tails of a 16-lane vector, few-row products
// (16 actions), one-row and one-column products, tiny ones.
const std::vector<std::tuple<Index, Index, Index>> kShapes = {
    {256, 64, 256}, {256, 64, 57}, {256, 64, 73}, {16, 64, 256}, {256, 256, 64}, {16, 256, 64},
    {57, 64, 256},  {16, 64, 73},  {1, 64, 256},  {256, 1, 64},  {47, 49, 31},  {15, 50, 17},
    {16, 48, 5},    {3, 4, 5},     {130, 97, 300}, {33, 7, 1},   {64, 16, 256}, {17, 200, 64}};

TYPED_TEST(GemmTest, AddProductMatchesReferenceForEveryLayout) {
  using Scalar = TypeParam;
  std::mt19937_64 rng(11);
  BasicProductWorkspace<Scalar> ws;
  for (const auto& [m, n, k] : kShapes) {
    for (const Op op_a : {Op::kPlain, Op::kTransposed}) {
      for (const Op op_b : {Op::kPlain, Op::kTransposed}) {
        const MatrixX<Scalar> a = op_a == Op::kPlain ? random_matrix<Scalar>(m, k, rng) : random_matrix<Scalar>(k, m, rng);
        const MatrixX<Scalar> b = op_b == Op::kPlain ? random_matrix<Scalar>(k, n, rng) : random_matrix<Scalar>(n, k, rng);
        const MatrixX<Scalar> c0 = random_matrix<Scalar>(m, n, rng);
        Strided<Scalar> sa(a, 3, 1), sb(b, 5, 2), sc(c0, 7, 3);
        detail::add_product<Scalar>(ws, sc.block, sa.block, op_a, sb.block, op_b);
        const Eigen::MatrixXd want = c0.template cast<double>() +
                                     apply(a.template cast<double>(), op_a) * apply(b.template cast<double>(), op_b);
        const double err = (sc.block.template cast<double>() - want).cwiseAbs().maxCoeff();
        EXPECT_LE(err, tolerance<Scalar>(k)) << m << "x" << n << "x" << k << " ops "
                                             << static_cast<int>(op_a) << static_cast<int>(op_b);
        // The padding around c is untouched (still NaN).
        EXPECT_EQ(sc.storage.array().isNaN().count(), sc.storage.size() - m * n);
      }
    }
  }
}

TYPED_TEST(GemmTest, AssignProductIgnoresWhatCHeld) {
  using Scalar = TypeParam;
  std::mt19937_64 rng(12);
  BasicProductWorkspace<Scalar> ws;
  for (const auto& [m, n, k] : kShapes) {
    for (const Op op_a : {Op::kPlain, Op::kTransposed}) {
      const MatrixX<Scalar> a = op_a == Op::kPlain ? random_matrix<Scalar>(m, k, rng) : random_matrix<Scalar>(k, m, rng);
      const MatrixX<Scalar> b = random_matrix<Scalar>(k, n, rng);
      MatrixX<Scalar> c = MatrixX<Scalar>::Constant(m, n, std::numeric_limits<Scalar>::quiet_NaN());
      detail::assign_product<Scalar>(ws, c, a, op_a, b, Op::kPlain);
      const Eigen::MatrixXd want = apply(a.template cast<double>(), op_a) * b.template cast<double>();
      EXPECT_LE((c.template cast<double>() - want).cwiseAbs().maxCoeff(), tolerance<Scalar>(k))
          << m << "x" << n << "x" << k;
    }
  }
}

TYPED_TEST(GemmTest, DenseForwardIsBiasPlusProductThenRelu) {
  using Scalar = TypeParam;
  std::mt19937_64 rng(13);
  BasicProductWorkspace<Scalar> ws;
  for (const auto& [m, n, k] : kShapes) {
    const MatrixX<Scalar> w = random_matrix<Scalar>(m, k, rng);
    const MatrixX<Scalar> x = random_matrix<Scalar>(k, n, rng);
    const VectorX<Scalar> bias = random_matrix<Scalar>(m, 1, rng);
    for (const bool relu : {false, true}) {
      Strided<Scalar> z(MatrixX<Scalar>::Zero(m, n), 2, 1);
      detail::dense_forward(ws, z.block, w, x, bias, relu);
      Eigen::MatrixXd want = (w.template cast<double>() * x.template cast<double>()).colwise() +
                             bias.template cast<double>();
      if (relu) want = want.cwiseMax(0.0);
      EXPECT_LE((z.block.template cast<double>() - want).cwiseAbs().maxCoeff(), tolerance<Scalar>(k))
          << m << "x" << n << "x" << k << " relu " << relu;
    }
  }
}

TYPED_TEST(GemmTest, DenseForwardKeepsNaN) {
  using Scalar = TypeParam;
  std::mt19937_64 rng(14);
  const MatrixX<Scalar> w = random_matrix<Scalar>(256, 57, rng);
  MatrixX<Scalar> x = random_matrix<Scalar>(57, 64, rng);
  x(5, 9) = std::numeric_limits<Scalar>::quiet_NaN();
  const VectorX<Scalar> bias = random_matrix<Scalar>(256, 1, rng);
  MatrixX<Scalar> z(256, 64);
  BasicProductWorkspace<Scalar> ws;
  detail::dense_forward(ws, z, w, x, bias, /*relu=*/true);
  // Column 9 is NaN in every row (the ReLU does not turn NaN into 0), no
  // other column is.
  EXPECT_TRUE(z.col(9).array().isNaN().all());
  EXPECT_EQ(z.array().isNaN().count(), 256);
}

TYPED_TEST(GemmTest, BackwardDeltaMasksWhereTheReluOutputIsNotPositive) {
  using Scalar = TypeParam;
  std::mt19937_64 rng(15);
  BasicProductWorkspace<Scalar> ws;
  for (const auto& [m, n, k] : kShapes) {
    const MatrixX<Scalar> w = random_matrix<Scalar>(k, m, rng);  // layer of m inputs, k outputs
    const MatrixX<Scalar> delta = random_matrix<Scalar>(k, n, rng);
    MatrixX<Scalar> y = random_matrix<Scalar>(m, n, rng);
    y(0, 0) = Scalar(0);
    if (m * n > 1) y.data()[m * n - 1] = std::numeric_limits<Scalar>::quiet_NaN();
    MatrixX<Scalar> d = MatrixX<Scalar>::Constant(m, n, std::numeric_limits<Scalar>::quiet_NaN());
    detail::backward_delta_relu(ws, d, w, delta, y);
    const Eigen::MatrixXd product = w.template cast<double>().transpose() * delta.template cast<double>();
    for (Index j = 0; j < n; ++j) {
      for (Index i = 0; i < m; ++i) {
        const double want = y(i, j) > Scalar(0) ? product(i, j) : 0.0;
        ASSERT_NEAR(static_cast<double>(d(i, j)), want, tolerance<Scalar>(k))
            << m << "x" << n << "x" << k << " at " << i << "," << j;
      }
    }
  }
}

TYPED_TEST(GemmTest, ResultDependsOnTheShapesOnly) {
  using Scalar = TypeParam;
  std::mt19937_64 rng(16);
  BasicProductWorkspace<Scalar> ws;
  for (const Op op_a : {Op::kPlain, Op::kTransposed}) {
    for (const Op op_b : {Op::kPlain, Op::kTransposed}) {
      const Index m = 256, n = 64, k = 73;
      const MatrixX<Scalar> a = op_a == Op::kPlain ? random_matrix<Scalar>(m, k, rng) : random_matrix<Scalar>(k, m, rng);
      const MatrixX<Scalar> b = op_b == Op::kPlain ? random_matrix<Scalar>(k, n, rng) : random_matrix<Scalar>(n, k, rng);
      MatrixX<Scalar> c1 = MatrixX<Scalar>::Zero(m, n);
      detail::add_product<Scalar>(ws, c1, a, op_a, b, op_b);
      // The same values at other offsets and strides (unaligned), twice.
      for (const Index pad : {1, 5}) {
        Strided<Scalar> sa(a, pad, 1), sb(b, pad + 2, 1), sc(MatrixX<Scalar>::Zero(m, n), pad + 1, 2);
        detail::add_product<Scalar>(ws, sc.block, sa.block, op_a, sb.block, op_b);
        const MatrixX<Scalar> c2 = sc.block;
        EXPECT_EQ(std::memcmp(c1.data(), c2.data(), sizeof(Scalar) * static_cast<std::size_t>(c1.size())), 0)
            << "ops " << static_cast<int>(op_a) << static_cast<int>(op_b) << " pad " << pad;
      }
    }
  }
}

// The scratch is the caller's: what a workspace holds from earlier products
// (here NaN everywhere) changes no bit of the next, and a fresh workspace
// gives the same bits as one that served other shapes.
TYPED_TEST(GemmTest, WorkspaceContentsDoNotReachTheResult) {
  using Scalar = TypeParam;
  std::mt19937_64 rng(17);
  BasicProductWorkspace<Scalar> dirty;
  constexpr Index kRoom = 512 * 512;
  for (Scalar* p : {dirty.packed_lhs(kRoom), dirty.packed_rhs(kRoom), dirty.transposed_operand(kRoom),
                    dirty.transposed_result(kRoom)}) {
    std::fill(p, p + kRoom, std::numeric_limits<Scalar>::quiet_NaN());
  }
  for (const auto& [m, n, k] : kShapes) {
    const MatrixX<Scalar> w = random_matrix<Scalar>(m, k, rng);
    const MatrixX<Scalar> x = random_matrix<Scalar>(k, n, rng);
    const MatrixX<Scalar> delta = random_matrix<Scalar>(m, n, rng);
    const MatrixX<Scalar> y = random_matrix<Scalar>(k, n, rng);
    const VectorX<Scalar> bias = random_matrix<Scalar>(m, 1, rng);
    MatrixX<Scalar> results[2][4];
    for (int i = 0; i < 2; ++i) {
      BasicProductWorkspace<Scalar> fresh;
      BasicProductWorkspace<Scalar>& ws = i == 0 ? fresh : dirty;
      MatrixX<Scalar>* r = results[i];
      r[0] = MatrixX<Scalar>::Zero(m, n);
      detail::dense_forward(ws, r[0], w, x, bias, /*relu=*/true);
      r[1] = MatrixX<Scalar>(m, k);
      detail::assign_product<Scalar>(ws, r[1], delta, Op::kPlain, x, Op::kTransposed);
      r[2] = MatrixX<Scalar>(k, n);
      detail::backward_delta_relu(ws, r[2], w, delta, y);
      r[3] = MatrixX<Scalar>::Zero(m, n);
      detail::add_product<Scalar>(ws, r[3], w, Op::kPlain, x, Op::kPlain);
    }
    for (int j = 0; j < 4; ++j) {
      ASSERT_EQ(results[0][j].array().isNaN().count(), 0) << m << "x" << n << "x" << k << " #" << j;
      EXPECT_EQ(std::memcmp(results[0][j].data(), results[1][j].data(),
                            sizeof(Scalar) * static_cast<std::size_t>(results[0][j].size())),
                0)
          << m << "x" << n << "x" << k << " #" << j;
    }
  }
}

TEST(PrefetchQueue, HandsOutEveryLineOfItsRangesOnceInOrder) {
  PrefetchQueue queue;
  alignas(64) static char a[64 * 5], b[64 * 2 + 1];
  queue.add(a, sizeof a);
  queue.add(b, sizeof b);  // 2 lines and a byte: 3 lines
  queue.add(b, 0);         // empty ranges are ignored
  EXPECT_EQ(queue.lines_left(), 8);
  Index got = 0;
  EXPECT_EQ(queue.take(3, &got), a);
  EXPECT_EQ(got, 3);
  EXPECT_EQ(queue.take(10, &got), a + 3 * 64);  // the rest of a, not into b
  EXPECT_EQ(got, 2);
  EXPECT_EQ(queue.lines_left(), 3);
  EXPECT_EQ(queue.take(3, &got), b);
  EXPECT_EQ(got, 3);
  EXPECT_EQ(queue.take(1, &got), nullptr);
  EXPECT_EQ(got, 0);
  queue.add(a, 64);
  queue.clear();
  EXPECT_EQ(queue.lines_left(), 0);
}

}  // namespace
}  // namespace dtec::nn
