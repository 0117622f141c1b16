#include "gemm.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

static_assert(EIGEN_VERSION_AT_LEAST(3, 4, 0) && !EIGEN_VERSION_AT_LEAST(3, 4, 90),
              "nn/gemm.cpp drives Eigen 3.4's internal GEMM; check level3_blocking and "
              "general_matrix_matrix_product before building with another Eigen");

namespace dtec::nn::detail {

namespace {

using Eigen::Index;

// Blocking: one block for every product of the nets here (hidden widths and
// depths up to 256, batches up to 128); larger products loop over blocks.
constexpr Index kMaxKc = 256;  // depth of a packed panel
constexpr Index kMaxMc = 256;  // rows of the packed left-hand side
constexpr Index kMaxNc = 128;  // columns of the packed right-hand side

/// Packing buffers of this thread for one scalar type, allocated on first use
/// and freed at thread exit. Eigen requires them aligned to its packets.
template <typename Scalar>
struct PackBuffers {
  Scalar* a = static_cast<Scalar*>(Eigen::internal::aligned_malloc(sizeof(Scalar) * kMaxKc * kMaxMc));
  Scalar* b = static_cast<Scalar*>(Eigen::internal::aligned_malloc(sizeof(Scalar) * kMaxKc * kMaxNc));
  PackBuffers() = default;
  PackBuffers(const PackBuffers&) = delete;
  PackBuffers& operator=(const PackBuffers&) = delete;
  ~PackBuffers() {
    Eigen::internal::aligned_free(a);
    Eigen::internal::aligned_free(b);
  }
};

template <typename Scalar>
PackBuffers<Scalar>& pack_buffers() {
  thread_local PackBuffers<Scalar> buffers;
  return buffers;
}

/// Eigen's blocking descriptor pointed at our buffers, so that its GEMM
/// neither sizes blocks from the detected caches nor allocates.
template <typename Scalar>
class FixedBlocking : public Eigen::internal::level3_blocking<Scalar, Scalar> {
public:
  FixedBlocking(Index rows, Index cols, Index depth) {
    PackBuffers<Scalar>& buffers = pack_buffers<Scalar>();
    this->m_blockA = buffers.a;
    this->m_blockB = buffers.b;
    this->m_mc = std::min(rows, kMaxMc);
    this->m_nc = std::min(cols, kMaxNc);
    this->m_kc = std::min(depth, kMaxKc);
  }
};

template <typename Scalar, int LhsOrder, int RhsOrder>
void gemm(Index m, Index n, Index k, const Scalar* a, Index lda, const Scalar* b, Index ldb,
          Scalar* c, Index ldc) {
  FixedBlocking<Scalar> blocking(m, n, k);
  Eigen::internal::general_matrix_matrix_product<Index, Scalar, LhsOrder, false, Scalar, RhsOrder,
                                                 false, Eigen::ColMajor, 1>::run(
      m, n, k, a, lda, b, ldb, c, 1, ldc, Scalar(1), blocking, nullptr);
}

}  // namespace

template <typename Scalar>
void add_product_impl(Eigen::Ref<MatrixX<Scalar>> c, const Eigen::Ref<const MatrixX<Scalar>>& a, Op op_a,
                 const Eigen::Ref<const MatrixX<Scalar>>& b, Op op_b) {
  const bool ta = op_a == Op::kTransposed, tb = op_b == Op::kTransposed;
  const Index m = c.rows(), n = c.cols();
  const Index k = ta ? a.rows() : a.cols();
  if ((ta ? a.cols() : a.rows()) != m || (tb ? b.cols() : b.rows()) != k ||
      (tb ? b.rows() : b.cols()) != n) {
    throw std::logic_error("nn add_product: shapes do not match (" + std::to_string(m) + "x" +
                           std::to_string(n) + " += op(" + std::to_string(a.rows()) + "x" +
                           std::to_string(a.cols()) + ") op(" + std::to_string(b.rows()) + "x" +
                           std::to_string(b.cols()) + "))");
  }
  if (m == 0 || n == 0 || k == 0) return;
  // Vectors and tiny products: Eigen's matrix-vector and coefficient-wise
  // kernels (what its own product picks for these shapes).
  if (m == 1 || n == 1 || m + n + k < 20) {
    if (!ta && !tb) c.noalias() += a * b;
    else if (ta && !tb) c.noalias() += a.transpose() * b;
    else if (!ta && tb) c.noalias() += a * b.transpose();
    else c.noalias() += a.transpose() * b.transpose();
    return;
  }
  // A transposed column-major operand is the same memory read row-major.
  constexpr int kCol = Eigen::ColMajor, kRow = Eigen::RowMajor;
  const Scalar* pa = a.data();
  const Scalar* pb = b.data();
  Scalar* pc = c.data();
  if (!ta && !tb) gemm<Scalar, kCol, kCol>(m, n, k, pa, a.outerStride(), pb, b.outerStride(), pc, c.outerStride());
  else if (ta && !tb) gemm<Scalar, kRow, kCol>(m, n, k, pa, a.outerStride(), pb, b.outerStride(), pc, c.outerStride());
  else if (!ta && tb) gemm<Scalar, kCol, kRow>(m, n, k, pa, a.outerStride(), pb, b.outerStride(), pc, c.outerStride());
  else gemm<Scalar, kRow, kRow>(m, n, k, pa, a.outerStride(), pb, b.outerStride(), pc, c.outerStride());
}

void gemm_add(Eigen::Ref<MatrixX<float>> c, const Eigen::Ref<const MatrixX<float>>& a, Op op_a,
              const Eigen::Ref<const MatrixX<float>>& b, Op op_b) {
  add_product_impl<float>(c, a, op_a, b, op_b);
}

void gemm_add(Eigen::Ref<MatrixX<double>> c, const Eigen::Ref<const MatrixX<double>>& a, Op op_a,
              const Eigen::Ref<const MatrixX<double>>& b, Op op_b) {
  add_product_impl<double>(c, a, op_a, b, op_b);
}

}  // namespace dtec::nn::detail
