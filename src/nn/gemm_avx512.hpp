#pragma once
/// The module's single-precision product kernels for AVX-512 (internal).
///
/// Why not Eigen's GEMM for these: it packs both operands of every product
/// into panels first. In one update 30 of the 38 products have a weight
/// matrix as an operand, which has been evicted to L3 by the passes in
/// between (the eight 600 KB parameter and moment arrays of actor and
/// critic), so the packing is a separate, memory-bound pass: ≈ 0.3 ms of a
/// 1.9 ms update (docs/performance.md). These kernels read the weights where
/// they are, inside the multiply-add loop, so their loads overlap the
/// arithmetic; only the small operand that is hot in cache (a 64-sample
/// batch of deltas) is ever transposed.
///
/// Every matrix is column-major with a leading dimension; the sum over the
/// depth runs in index order, one FMA per term, so the result depends on the
/// shapes only (not on alignment, caches or threads).
///
/// Their scratch (a transposed operand and result, the prefetch queue) is
/// the caller's ProductWorkspace, passed first.
#include <cstddef>

#include "dtec/nn/product_workspace.hpp"

namespace dtec::nn::detail::avx512 {

using Index = std::ptrdiff_t;

/// Whether the kernels are compiled in (the build targets AVX-512 F).
constexpr bool kAvailable =
#if defined(__AVX512F__)
    true;
#else
    false;
#endif

/// Whether gemm_nn and gemm_nt run a product of m×n transposed: at most 16
/// rows (an output layer of 16 actions) leave a panel short of loads to hide
/// its broadcasts, so such products take the columns as the vector operand.
inline bool few_rows(Index m, Index n) { return m <= 16 && n >= 48; }

#if defined(__AVX512F__)
/// c(m×n) += a(m×k) · b(k×n).
void gemm_nn(ProductWorkspace& ws, Index m, Index n, Index k, const float* a, Index lda,
             const float* b, Index ldb, float* c, Index ldc);
/// c(m×n) += a(m×k) · bᵀ, b stored n×k (c = … without accumulate).
void gemm_nt(ProductWorkspace& ws, Index m, Index n, Index k, const float* a, Index lda,
             const float* b, Index ldb, float* c, Index ldc, bool accumulate = true);
/// z(m×n) = w(m×k) · x(k×n) + bias (every column), then ReLU if `relu`:
/// the tile starts at the bias and applies the ReLU as it stores.
void dense_forward(ProductWorkspace& ws, Index m, Index n, Index k, const float* w, Index ldw,
                   const float* x, Index ldx, const float* bias, bool relu, float* z, Index ldz);

/// What gemm_tn does with c: c += aᵀb; c = aᵀb; or c = aᵀb where y > 0
/// and 0 elsewhere (the ReLU derivative, y shaped like c with ldy).
enum class TnOut { kAdd, kAssign, kAssignReluMasked };

/// c(m×n) (+)= aᵀ · b, a stored k×m, b stored k×n. Computes cᵀ = bᵀ·a with
/// the transposed b (small, hot) as the vector operand and a read in place.
void gemm_tn(ProductWorkspace& ws, Index m, Index n, Index k, const float* a, Index lda,
             const float* b, Index ldb, float* c, Index ldc, TnOut out = TnOut::kAdd,
             const float* y = nullptr, Index ldy = 0);
#endif

}  // namespace dtec::nn::detail::avx512
