#pragma once
/// The module's own single-precision product kernels (internal): one set per
/// instruction set, each in its own translation unit compiled for that
/// target (gemm_avx512.cpp with -march=x86-64-v4, gemm_avx2.cpp with
/// -march=x86-64-v3; CMakeLists.txt), chosen at run time by gemm.cpp from
/// nn::kernel_path() (kernel_select.cpp: cpuid, or DTEC_KERNELS).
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
/// depth runs in index order, one FMA per term, starting from the same value
/// (c, zero or the bias) on every target, and both targets take the same
/// transposed form for the same shapes (few_rows): so the result depends on
/// the shapes only (not on alignment, caches, threads, or whether the
/// AVX-512 or the AVX2 kernels ran: the two give the same bits; tested).
///
/// ODR: this header declares only plain functions, an enum and a struct
/// without member functions, so that no inline function is compiled once
/// per target and merged by the linker into one copy (an AVX-512 copy would
/// then run on an AVX2 CPU). The kernel TUs call nothing inline from shared
/// headers: their scratch comes as raw pointers (KernelScratch), reserved by
/// the caller, and the prefetch queue's members they call are out of line.
#include <cstddef>

#include "dtec/nn/prefetch_queue.hpp"

namespace dtec::nn::detail {

using KIndex = std::ptrdiff_t;

/// Scratch of one product, reserved by gemm.cpp: room for a transposed
/// operand of ⌈n/16⌉·16·k and a transposed result of ⌈n/16⌉·16·m floats
/// (only the products that transpose read them: gemm_tn, and gemm_nn and
/// gemm_nt when few_rows), and the prefetch queue to drain.
struct KernelScratch {
  float* operand;
  float* result;
  PrefetchQueue* queue;
};

/// Whether gemm_nn and gemm_nt run a product of m×n transposed: at most 16
/// rows (an output layer of 16 actions) leave an AVX-512 panel short of
/// loads to hide its broadcasts, so such products take the columns as the
/// vector operand. The AVX2 kernels make the same choice so that they give
/// the AVX-512 kernels' bits. (static: one copy per TU, see above.)
static constexpr bool few_rows(KIndex m, KIndex n) { return m <= 16 && n >= 48; }

/// What gemm_tn does with c: c += aᵀb; c = aᵀb; or c = aᵀb where y > 0
/// and 0 elsewhere (the ReLU derivative, y shaped like c with ldy).
enum class TnOut { kAdd, kAssign, kAssignReluMasked };

/// One Adam step's coefficients in single precision (update_kernels.hpp's
/// AdamCoefficients<float>, as a plain struct for the kernel TUs).
struct AdamScalars {
  float beta1, beta2, g1, g2, step_size, inv_sqrt_bc2, epsilon;
};

// Each target's namespace declares the same entry points:
//
// gemm_nn:       c(m×n) += a(m×k) · b(k×n).
// gemm_nt:       c(m×n) += a(m×k) · bᵀ, b stored n×k (c = … without accumulate).
// dense_forward: z(m×n) = w(m×k) · x(k×n) + bias (every column), then ReLU if
//                `relu`: the tile starts at the bias and applies the ReLU as it
//                stores. Not for few_rows(m, n) shapes.
// gemm_tn:       c(m×n) (+)= aᵀ · b, a stored k×m, b stored k×n. Computes
//                cᵀ = bᵀ·a with the transposed b (small, hot) as the vector
//                operand and a read in place.
// adam_step:     Adam on n elements of θ (moments m, v, gradient g), and where
//                target is not null θ' ← aθ + bθ' of the same elements in the
//                same pass (update_kernels.inc; update_kernels.hpp's formula).
// polyak:        θ' ← aθ + bθ' on n elements.
// fma_loop:      `iterations` rounds of independent register-resident FMAs
//                at the target's vector width (enough accumulators to cover
//                the FMA latency on both pipes); returns the flops done (2
//                per lane per FMA). kernel_select.cpp times it: the core's
//                FP32 FMA peak (dtec bench --floor).
#define DTEC_NN_KERNEL_DECLARATIONS                                                               \
  void gemm_nn(const KernelScratch& s, KIndex m, KIndex n, KIndex k, const float* a, KIndex lda,  \
               const float* b, KIndex ldb, float* c, KIndex ldc);                                 \
  void gemm_nt(const KernelScratch& s, KIndex m, KIndex n, KIndex k, const float* a, KIndex lda,  \
               const float* b, KIndex ldb, float* c, KIndex ldc, bool accumulate);                \
  void dense_forward(const KernelScratch& s, KIndex m, KIndex n, KIndex k, const float* w,        \
                     KIndex ldw, const float* x, KIndex ldx, const float* bias, bool relu,        \
                     float* z, KIndex ldz);                                                       \
  void gemm_tn(const KernelScratch& s, KIndex m, KIndex n, KIndex k, const float* a, KIndex lda,  \
               const float* b, KIndex ldb, float* c, KIndex ldc, TnOut out, const float* y,       \
               KIndex ldy);                                                                       \
  void adam_step(float* theta, const float* g, float* m, float* v, KIndex n,                      \
                 const AdamScalars& c, float* target, float blend_a, float blend_b);              \
  void polyak(float* target, const float* source, KIndex n, float blend_a, float blend_b);        \
  double fma_loop(KIndex iterations);

namespace avx512 {
DTEC_NN_KERNEL_DECLARATIONS
}  // namespace avx512

namespace avx2 {
DTEC_NN_KERNEL_DECLARATIONS
}  // namespace avx2

#undef DTEC_NN_KERNEL_DECLARATIONS

}  // namespace dtec::nn::detail
