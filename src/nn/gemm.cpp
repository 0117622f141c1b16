#include "gemm.hpp"

#include "gemm_kernels.hpp"
#include "update_kernels.hpp"
#include "dtec/nn/kernels.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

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

/// Eigen's blocking descriptor pointed at the workspace's packing panels, so
/// that its GEMM neither sizes blocks from the detected caches nor
/// allocates (once the panels have grown). Eigen packs at most kc·mc and
/// kc·nc scalars of the left- and right-hand side (general_matrix_matrix_
/// product::run sizes its own buffers so).
template <typename Scalar>
class FixedBlocking : public Eigen::internal::level3_blocking<Scalar, Scalar> {
public:
  FixedBlocking(BasicProductWorkspace<Scalar>& ws, Index rows, Index cols, Index depth) {
    this->m_mc = std::min(rows, kMaxMc);
    this->m_nc = std::min(cols, kMaxNc);
    this->m_kc = std::min(depth, kMaxKc);
    this->m_blockA = ws.packed_lhs(this->m_kc * this->m_mc);
    this->m_blockB = ws.packed_rhs(this->m_kc * this->m_nc);
  }
};

template <typename Scalar, int LhsOrder, int RhsOrder>
void gemm(BasicProductWorkspace<Scalar>& ws, Index m, Index n, Index k, const Scalar* a, Index lda,
          const Scalar* b, Index ldb, Scalar* c, Index ldc) {
  FixedBlocking<Scalar> blocking(ws, m, n, k);
  Eigen::internal::general_matrix_matrix_product<Index, Scalar, LhsOrder, false, Scalar, RhsOrder,
                                                 false, Eigen::ColMajor, 1>::run(
      m, n, k, a, lda, b, ldb, c, 1, ldc, Scalar(1), blocking, nullptr);
}

struct Shape {
  Index m, n, k;
};

/// m, n, k of c += op_a(a)·op_b(b); a mismatch is a bug of the caller.
template <typename Scalar>
Shape product_shape(const Eigen::Ref<MatrixX<Scalar>>& c, const Eigen::Ref<const MatrixX<Scalar>>& a,
                    bool ta, const Eigen::Ref<const MatrixX<Scalar>>& b, bool tb) {
  const Index m = c.rows(), n = c.cols();
  const Index k = ta ? a.rows() : a.cols();
  if ((ta ? a.cols() : a.rows()) != m || (tb ? b.cols() : b.rows()) != k ||
      (tb ? b.rows() : b.cols()) != n) {
    throw std::logic_error("nn add_product: shapes do not match (" + std::to_string(m) + "x" +
                           std::to_string(n) + " += op(" + std::to_string(a.rows()) + "x" +
                           std::to_string(a.cols()) + ") op(" + std::to_string(b.rows()) + "x" +
                           std::to_string(b.cols()) + "))");
  }
  return {m, n, k};
}

/// Vectors and tiny products go to Eigen's matrix-vector and coefficient-wise
/// kernels (what its own product picks for these shapes).
bool tiny(const Shape& s) { return s.m == 1 || s.n == 1 || s.m + s.n + s.k < 20; }

/// Whether a single-precision product of this shape runs on our kernels
/// (not empty, not tiny).
bool on_kernels(const Shape& s) { return s.m > 0 && s.n > 0 && s.k > 0 && !tiny(s); }

/// Which of our kernel sets the single-precision products run: one switch per
/// product on the path chosen at start-up (kNone: the generic path).
enum class Kernels { kNone, kAvx512, kAvx2 };

Kernels kernels() {
  switch (kernel_path()) {
#if defined(DTEC_NN_KERNELS_AVX512)
    case KernelPath::kAvx512: return Kernels::kAvx512;
#endif
#if defined(DTEC_NN_KERNELS_AVX2)
    case KernelPath::kAvx2: return Kernels::kAvx2;
#endif
    default: return Kernels::kNone;
  }
}

/// The kernels' scratch for an m×n×k product: the transposed operand and
/// result only for the products that transpose (gemm_tn, few-row gemm_nn and
/// gemm_nt), sized for 16-lane rounding (which covers 8), from the caller's
/// workspace, as before the kernels took raw pointers.
KernelScratch scratch(ProductWorkspace& ws, Index m, Index n, Index k, bool transposes) {
  KernelScratch s{nullptr, nullptr, &ws.prefetch()};
  if (transposes) {
    const Index ldt = (n + 15) / 16 * 16;
    s.operand = ws.transposed_operand(ldt * k);
    s.result = ws.transposed_result(ldt * m);
  }
  return s;
}

// One entry per kernel of the chosen set (k is never kNone here).
void k_gemm_nn(Kernels k, ProductWorkspace& ws, Index m, Index n, Index d, const float* a,
               Index lda, const float* b, Index ldb, float* c, Index ldc) {
  const KernelScratch s = scratch(ws, m, n, d, few_rows(m, n));
#if defined(DTEC_NN_KERNELS_AVX512)
  if (k == Kernels::kAvx512) return avx512::gemm_nn(s, m, n, d, a, lda, b, ldb, c, ldc);
#endif
#if defined(DTEC_NN_KERNELS_AVX2)
  if (k == Kernels::kAvx2) return avx2::gemm_nn(s, m, n, d, a, lda, b, ldb, c, ldc);
#endif
  (void)k, (void)s, (void)a, (void)lda, (void)b, (void)ldb, (void)c, (void)ldc;
}

void k_gemm_nt(Kernels k, ProductWorkspace& ws, Index m, Index n, Index d, const float* a,
               Index lda, const float* b, Index ldb, float* c, Index ldc, bool accumulate) {
  const KernelScratch s = scratch(ws, m, n, d, few_rows(m, n));
#if defined(DTEC_NN_KERNELS_AVX512)
  if (k == Kernels::kAvx512) return avx512::gemm_nt(s, m, n, d, a, lda, b, ldb, c, ldc, accumulate);
#endif
#if defined(DTEC_NN_KERNELS_AVX2)
  if (k == Kernels::kAvx2) return avx2::gemm_nt(s, m, n, d, a, lda, b, ldb, c, ldc, accumulate);
#endif
  (void)k, (void)s, (void)a, (void)lda, (void)b, (void)ldb, (void)c, (void)ldc, (void)accumulate;
}

void k_gemm_tn(Kernels k, ProductWorkspace& ws, Index m, Index n, Index d, const float* a,
               Index lda, const float* b, Index ldb, float* c, Index ldc, TnOut out,
               const float* y = nullptr, Index ldy = 0) {
  const KernelScratch s = scratch(ws, m, n, d, true);
#if defined(DTEC_NN_KERNELS_AVX512)
  if (k == Kernels::kAvx512) return avx512::gemm_tn(s, m, n, d, a, lda, b, ldb, c, ldc, out, y, ldy);
#endif
#if defined(DTEC_NN_KERNELS_AVX2)
  if (k == Kernels::kAvx2) return avx2::gemm_tn(s, m, n, d, a, lda, b, ldb, c, ldc, out, y, ldy);
#endif
  (void)k, (void)s, (void)a, (void)lda, (void)b, (void)ldb, (void)c, (void)ldc, (void)out, (void)y, (void)ldy;
}

void k_dense_forward(Kernels k, ProductWorkspace& ws, Index m, Index n, Index d, const float* w,
                     Index ldw, const float* x, Index ldx, const float* bias, bool relu, float* z,
                     Index ldz) {
  const KernelScratch s = scratch(ws, m, n, d, false);
#if defined(DTEC_NN_KERNELS_AVX512)
  if (k == Kernels::kAvx512) return avx512::dense_forward(s, m, n, d, w, ldw, x, ldx, bias, relu, z, ldz);
#endif
#if defined(DTEC_NN_KERNELS_AVX2)
  if (k == Kernels::kAvx2) return avx2::dense_forward(s, m, n, d, w, ldw, x, ldx, bias, relu, z, ldz);
#endif
  (void)k, (void)s, (void)w, (void)ldw, (void)x, (void)ldx, (void)bias, (void)relu, (void)z, (void)ldz;
}

template <typename Scalar>
void add_product_impl(BasicProductWorkspace<Scalar>& ws, Eigen::Ref<MatrixX<Scalar>> c,
                      const Eigen::Ref<const MatrixX<Scalar>>& a, Op op_a,
                      const Eigen::Ref<const MatrixX<Scalar>>& b, Op op_b) {
  const bool ta = op_a == Op::kTransposed, tb = op_b == Op::kTransposed;
  const Shape shape = product_shape<Scalar>(c, a, ta, b, tb);
  const Index m = shape.m, n = shape.n, k = shape.k;
  if (m == 0 || n == 0 || k == 0) return;
  if (tiny(shape)) {
    if (!ta && !tb) c.noalias() += a * b;
    else if (ta && !tb) c.noalias() += a.transpose() * b;
    else if (!ta && tb) c.noalias() += a * b.transpose();
    else c.noalias() += a.transpose() * b.transpose();
    return;
  }
  if constexpr (std::is_same_v<Scalar, float>) {
    // Our kernels read the weight operand in place (gemm_kernels.hpp).
    if (const Kernels kk = kernels(); kk != Kernels::kNone) {
      if (!ta && !tb) return k_gemm_nn(kk, ws, m, n, k, a.data(), a.outerStride(), b.data(), b.outerStride(), c.data(), c.outerStride());
      if (!ta && tb) return k_gemm_nt(kk, ws, m, n, k, a.data(), a.outerStride(), b.data(), b.outerStride(), c.data(), c.outerStride(), /*accumulate=*/true);
      if (ta && !tb) return k_gemm_tn(kk, ws, m, n, k, a.data(), a.outerStride(), b.data(), b.outerStride(), c.data(), c.outerStride(), TnOut::kAdd);
    }
  }
  // A transposed column-major operand is the same memory read row-major.
  constexpr int kCol = Eigen::ColMajor, kRow = Eigen::RowMajor;
  const Scalar* pa = a.data();
  const Scalar* pb = b.data();
  Scalar* pc = c.data();
  if (!ta && !tb) gemm<Scalar, kCol, kCol>(ws, m, n, k, pa, a.outerStride(), pb, b.outerStride(), pc, c.outerStride());
  else if (ta && !tb) gemm<Scalar, kRow, kCol>(ws, m, n, k, pa, a.outerStride(), pb, b.outerStride(), pc, c.outerStride());
  else if (!ta && tb) gemm<Scalar, kCol, kRow>(ws, m, n, k, pa, a.outerStride(), pb, b.outerStride(), pc, c.outerStride());
  else gemm<Scalar, kRow, kRow>(ws, m, n, k, pa, a.outerStride(), pb, b.outerStride(), pc, c.outerStride());
}

template <typename Scalar>
void assign_product_impl(BasicProductWorkspace<Scalar>& ws, Eigen::Ref<MatrixX<Scalar>> c,
                         const Eigen::Ref<const MatrixX<Scalar>>& a, Op op_a,
                         const Eigen::Ref<const MatrixX<Scalar>>& b, Op op_b) {
  if constexpr (std::is_same_v<Scalar, float>) {
    // The weight-gradient and transposed-weight products store without
    // the zero fill.
    const bool ta = op_a == Op::kTransposed, tb = op_b == Op::kTransposed;
    const Kernels kk = kernels();
    if (ta != tb && kk != Kernels::kNone) {
      const Shape s = product_shape<Scalar>(c, a, ta, b, tb);
      if (on_kernels(s)) {
        if (ta) {
          return k_gemm_tn(kk, ws, s.m, s.n, s.k, a.data(), a.outerStride(), b.data(),
                           b.outerStride(), c.data(), c.outerStride(), TnOut::kAssign);
        }
        return k_gemm_nt(kk, ws, s.m, s.n, s.k, a.data(), a.outerStride(), b.data(),
                         b.outerStride(), c.data(), c.outerStride(), /*accumulate=*/false);
      }
    }
  }
  c.setZero();
  add_product_impl<Scalar>(ws, c, a, op_a, b, op_b);
}

template <typename Scalar>
void dense_forward_impl(BasicProductWorkspace<Scalar>& ws, Eigen::Ref<MatrixX<Scalar>> z,
                        const Eigen::Ref<const MatrixX<Scalar>>& w,
                        const Eigen::Ref<const MatrixX<Scalar>>& x, const VectorX<Scalar>& b,
                        bool relu) {
  if (b.size() != z.rows()) {
    throw std::logic_error("nn dense_forward: bias of " + std::to_string(b.size()) + " for " +
                           std::to_string(z.rows()) + " outputs");
  }
  const Shape s = product_shape<Scalar>(z, w, false, x, false);
  if constexpr (std::is_same_v<Scalar, float>) {
    const Kernels kk = kernels();
    if (kk != Kernels::kNone && on_kernels(s) && !few_rows(s.m, s.n)) {
      return k_dense_forward(kk, ws, s.m, s.n, s.k, w.data(), w.outerStride(), x.data(),
                             x.outerStride(), b.data(), relu, z.data(), z.outerStride());
    }
  }
  (void)s;  // the shape check alone on the generic path
  // z ← b in every column, then the product adds into it (no zero fill).
  for (Index j = 0; j < z.cols(); ++j) z.col(j) = b;
  add_product_impl<Scalar>(ws, z, w, Op::kPlain, x, Op::kPlain);
  if (relu) z = z.cwiseMax(Scalar(0));
}

template <typename Scalar>
void backward_delta_relu_impl(BasicProductWorkspace<Scalar>& ws, Eigen::Ref<MatrixX<Scalar>> d,
                              const Eigen::Ref<const MatrixX<Scalar>>& w,
                              const Eigen::Ref<const MatrixX<Scalar>>& delta,
                              const Eigen::Ref<const MatrixX<Scalar>>& y) {
  if (y.rows() != d.rows() || y.cols() != d.cols()) {
    throw std::logic_error("nn backward_delta_relu: y is " + std::to_string(y.rows()) + "x" +
                           std::to_string(y.cols()) + ", d " + std::to_string(d.rows()) + "x" +
                           std::to_string(d.cols()));
  }
  const Shape s = product_shape<Scalar>(d, w, true, delta, false);
  if constexpr (std::is_same_v<Scalar, float>) {
    const Kernels kk = kernels();
    if (kk != Kernels::kNone && on_kernels(s)) {
      return k_gemm_tn(kk, ws, s.m, s.n, s.k, w.data(), w.outerStride(), delta.data(),
                       delta.outerStride(), d.data(), d.outerStride(), TnOut::kAssignReluMasked,
                       y.data(), y.outerStride());
    }
  }
  (void)s;  // the shape check alone on the generic path
  assign_product_impl<Scalar>(ws, d, w, Op::kTransposed, delta, Op::kPlain);
  // δ ← δ ⊙ 1[y > 0]: the ReLU derivative read from the layer's output.
  d = (y.array() > Scalar(0)).select(d, Scalar(0));
}

}  // namespace

void gemm_add(ProductWorkspace& ws, Eigen::Ref<MatrixX<float>> c,
              const Eigen::Ref<const MatrixX<float>>& a, Op op_a,
              const Eigen::Ref<const MatrixX<float>>& b, Op op_b) {
  add_product_impl<float>(ws, c, a, op_a, b, op_b);
}

void gemm_add(ProductWorkspaceD& ws, Eigen::Ref<MatrixX<double>> c,
              const Eigen::Ref<const MatrixX<double>>& a, Op op_a,
              const Eigen::Ref<const MatrixX<double>>& b, Op op_b) {
  add_product_impl<double>(ws, c, a, op_a, b, op_b);
}

void gemm_assign(ProductWorkspace& ws, Eigen::Ref<MatrixX<float>> c,
                 const Eigen::Ref<const MatrixX<float>>& a, Op op_a,
                 const Eigen::Ref<const MatrixX<float>>& b, Op op_b) {
  assign_product_impl<float>(ws, c, a, op_a, b, op_b);
}

void gemm_assign(ProductWorkspaceD& ws, Eigen::Ref<MatrixX<double>> c,
                 const Eigen::Ref<const MatrixX<double>>& a, Op op_a,
                 const Eigen::Ref<const MatrixX<double>>& b, Op op_b) {
  assign_product_impl<double>(ws, c, a, op_a, b, op_b);
}

void dense_forward(ProductWorkspace& ws, Eigen::Ref<MatrixX<float>> z,
                   const Eigen::Ref<const MatrixX<float>>& w,
                   const Eigen::Ref<const MatrixX<float>>& x, const VectorX<float>& b, bool relu) {
  dense_forward_impl<float>(ws, z, w, x, b, relu);
}

void dense_forward(ProductWorkspaceD& ws, Eigen::Ref<MatrixX<double>> z,
                   const Eigen::Ref<const MatrixX<double>>& w,
                   const Eigen::Ref<const MatrixX<double>>& x, const VectorX<double>& b, bool relu) {
  dense_forward_impl<double>(ws, z, w, x, b, relu);
}

void backward_delta_relu(ProductWorkspace& ws, Eigen::Ref<MatrixX<float>> d,
                         const Eigen::Ref<const MatrixX<float>>& w,
                         const Eigen::Ref<const MatrixX<float>>& delta,
                         const Eigen::Ref<const MatrixX<float>>& y) {
  backward_delta_relu_impl<float>(ws, d, w, delta, y);
}

void backward_delta_relu(ProductWorkspaceD& ws, Eigen::Ref<MatrixX<double>> d,
                         const Eigen::Ref<const MatrixX<double>>& w,
                         const Eigen::Ref<const MatrixX<double>>& delta,
                         const Eigen::Ref<const MatrixX<double>>& y) {
  backward_delta_relu_impl<double>(ws, d, w, delta, y);
}

bool dispatched_adam_step(float* theta, const float* g, float* m, float* v, Index n,
                          const AdamCoefficients<float>& c, float* target,
                          const PolyakCoefficients<float>& p) {
  const Kernels k = kernels();
  if (k == Kernels::kNone) return false;
  const AdamScalars s{c.beta1, c.beta2, c.g1, c.g2, c.step_size, c.inv_sqrt_bc2, c.epsilon};
#if defined(DTEC_NN_KERNELS_AVX512)
  if (k == Kernels::kAvx512) return avx512::adam_step(theta, g, m, v, n, s, target, p.a, p.b), true;
#endif
#if defined(DTEC_NN_KERNELS_AVX2)
  if (k == Kernels::kAvx2) return avx2::adam_step(theta, g, m, v, n, s, target, p.a, p.b), true;
#endif
  (void)theta, (void)g, (void)m, (void)v, (void)n, (void)s, (void)target, (void)p;
  return false;
}

bool dispatched_polyak(float* target, const float* source, Index n,
                       const PolyakCoefficients<float>& c) {
  const Kernels k = kernels();
#if defined(DTEC_NN_KERNELS_AVX512)
  if (k == Kernels::kAvx512) return avx512::polyak(target, source, n, c.a, c.b), true;
#endif
#if defined(DTEC_NN_KERNELS_AVX2)
  if (k == Kernels::kAvx2) return avx2::polyak(target, source, n, c.a, c.b), true;
#endif
  (void)k, (void)target, (void)source, (void)n, (void)c;
  return false;
}

}  // namespace dtec::nn::detail
