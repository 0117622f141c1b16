#pragma once
/// The module's matrix products (internal): C += op(A)·op(B) and the fused
/// forward and backward forms of a dense layer. Single precision runs our
/// kernels (gemm_kernels.hpp: AVX-512 or AVX2 + FMA, whichever
/// nn::kernel_path() chose at start-up from cpuid), which read the weights
/// in place instead of packing them; the generic path and double precision
/// run Eigen's GEMM kernel with fixed blocking. Every product takes its scratch (packing
/// panels, transposed operands, the prefetch queue) from the caller's
/// BasicProductWorkspace, passed first.
#include <Eigen/Core>

#include "dtec/nn/dense_layer.hpp"
#include "dtec/nn/product_workspace.hpp"

namespace dtec::nn::detail {

/// Whether an operand enters the product transposed.
enum class Op { kPlain, kTransposed };

/// c += op_a(a) · op_b(b) for column-major c, a, b (blocks of column-major
/// matrices bind without a copy); c must not alias a or b.
///
/// On the Eigen path (double, or the generic kernel path), why not
/// `c.noalias() += a * b`: Eigen's GEMM packs panels of both operands
/// into scratch buffers and takes them from the heap once they exceed
/// EIGEN_STACK_ALLOCATION_LIMIT (128 KiB): a 256×256 by 256×64 float product
/// wants 320 KiB. Here the buffers are the workspace's, grown on its first
/// products (warm-up) and then reused, and are handed to Eigen's sequential
/// GEMM with a fixed blocking (kc ≤ 256, mc ≤ 256, nc ≤ 128), so that
///  - no product allocates after warm-up, whatever cache sizes Eigen detects;
///  - a hidden layer's product (depth ≤ 256, ≤ 256 rows, batch ≤ 128) is one
///    block: each operand is packed exactly once (the earlier tiling under
///    the stack limit packed the right-hand side once per row tile);
///  - the accumulation order, hence every bit of the result, depends on the
///    build's instruction set only, not on the detected cache sizes;
///  - the sum is added into c, which lets a forward pass start c at the bias
///    (z = b + W·x, one pass fewer) and skip Eigen's zero fill of c.
/// Products with one row or column or tiny ones go to Eigen's own product
/// (matrix-vector kernels, no packing), which needs no heap for these shapes.
/// Uses Eigen 3.4 internals (general_matrix_matrix_product,
/// level3_blocking); the static_assert in gemm.cpp names the version.
void gemm_add(ProductWorkspace& ws, Eigen::Ref<MatrixX<float>> c,
              const Eigen::Ref<const MatrixX<float>>& a, Op op_a,
              const Eigen::Ref<const MatrixX<float>>& b, Op op_b);
void gemm_add(ProductWorkspaceD& ws, Eigen::Ref<MatrixX<double>> c,
              const Eigen::Ref<const MatrixX<double>>& a, Op op_a,
              const Eigen::Ref<const MatrixX<double>>& b, Op op_b);

/// The same for a template's Scalar. (An inline forwarder to plain
/// overloads rather than an explicitly instantiated template: clang 14
/// mangles the Ref parameters' dependent default stride differently at the
/// instantiation and at the call, and the sanitizer build did not link.)
template <typename Scalar>
void add_product(BasicProductWorkspace<Scalar>& ws, Eigen::Ref<MatrixX<Scalar>> c,
                 const Eigen::Ref<const MatrixX<Scalar>>& a, Op op_a,
                 const Eigen::Ref<const MatrixX<Scalar>>& b, Op op_b) {
  gemm_add(ws, c, a, op_a, b, op_b);
}

/// c = op_a(a) · op_b(b) (on our kernels a product with one operand
/// transposed without the zero fill).
void gemm_assign(ProductWorkspace& ws, Eigen::Ref<MatrixX<float>> c,
                 const Eigen::Ref<const MatrixX<float>>& a, Op op_a,
                 const Eigen::Ref<const MatrixX<float>>& b, Op op_b);
void gemm_assign(ProductWorkspaceD& ws, Eigen::Ref<MatrixX<double>> c,
                 const Eigen::Ref<const MatrixX<double>>& a, Op op_a,
                 const Eigen::Ref<const MatrixX<double>>& b, Op op_b);

template <typename Scalar>
void assign_product(BasicProductWorkspace<Scalar>& ws, Eigen::Ref<MatrixX<Scalar>> c,
                    const Eigen::Ref<const MatrixX<Scalar>>& a, Op op_a,
                    const Eigen::Ref<const MatrixX<Scalar>>& b, Op op_b) {
  gemm_assign(ws, c, a, op_a, b, op_b);
}

/// A hidden or output layer's forward product: z = w·x + b in every column,
/// then ReLU if `relu` (a NaN stays NaN). On our kernels one pass of the
/// kernel, which starts at the bias and applies the ReLU as it stores; else
/// the bias fill, add_product and a ReLU pass (which round differently:
/// each path is deterministic for its shapes).
void dense_forward(ProductWorkspace& ws, Eigen::Ref<MatrixX<float>> z,
                   const Eigen::Ref<const MatrixX<float>>& w,
                   const Eigen::Ref<const MatrixX<float>>& x, const VectorX<float>& b, bool relu);
void dense_forward(ProductWorkspaceD& ws, Eigen::Ref<MatrixX<double>> z,
                   const Eigen::Ref<const MatrixX<double>>& w,
                   const Eigen::Ref<const MatrixX<double>>& x, const VectorX<double>& b, bool relu);

/// The δ of the layer below: d = (wᵀ·δ) ⊙ 1[y > 0], y the ReLU output that
/// d belongs to (d's shape; d and y whole leading columns).
void backward_delta_relu(ProductWorkspace& ws, Eigen::Ref<MatrixX<float>> d,
                         const Eigen::Ref<const MatrixX<float>>& w,
                         const Eigen::Ref<const MatrixX<float>>& delta,
                         const Eigen::Ref<const MatrixX<float>>& y);
void backward_delta_relu(ProductWorkspaceD& ws, Eigen::Ref<MatrixX<double>> d,
                         const Eigen::Ref<const MatrixX<double>>& w,
                         const Eigen::Ref<const MatrixX<double>>& delta,
                         const Eigen::Ref<const MatrixX<double>>& y);

}  // namespace dtec::nn::detail
