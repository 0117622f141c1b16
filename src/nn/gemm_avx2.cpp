// The AVX2 + FMA kernels (gemm_kernels.hpp): the AVX-512 kernels' design
// (gemm_avx512.cpp) on 8-lane vectors and 16 ymm registers. Compiled with
// -march=x86-64-v3 whatever the rest of the build targets (CMakeLists.txt),
// run only where cpuid reports AVX2 and FMA (kernel_select.cpp). Nothing
// here is inline in a shared header (see gemm_kernels.hpp on the ODR): no
// std:: templates.
//
// Same bits as the AVX-512 kernels: every output element is the same chain
// start + a₀b₀ + a₁b₁ + … (one FMA per term, in depth order) from the same
// start, and the transposed forms are taken for the same shapes (few_rows);
// the tile shapes only decide which elements are computed side by side.
#include "gemm_kernels.hpp"

#if defined(__AVX2__) && defined(__FMA__)

#include <immintrin.h>

namespace dtec::nn::detail::avx2 {

namespace {

using Index = KIndex;
constexpr Index kLanes = 8;

// The vector operations gemm_transpose.inc and update_kernels.inc are
// written in.
using Vec = __m256;
using Mask = __m256i;
[[gnu::always_inline]] inline Vec vset1(float x) { return _mm256_set1_ps(x); }
[[gnu::always_inline]] inline Vec vload(const float* p) { return _mm256_loadu_ps(p); }
[[gnu::always_inline]] inline void vstore(float* p, Vec x) { _mm256_storeu_ps(p, x); }
[[gnu::always_inline]] inline Vec vload_tail(const float* p, Mask m) { return _mm256_maskload_ps(p, m); }
[[gnu::always_inline]] inline void vstore_tail(float* p, Vec x, Mask m) { _mm256_maskstore_ps(p, m, x); }
[[gnu::always_inline]] inline Vec vfmadd(Vec a, Vec b, Vec c) { return _mm256_fmadd_ps(a, b, c); }
[[gnu::always_inline]] inline Vec vmul(Vec a, Vec b) { return _mm256_mul_ps(a, b); }
[[gnu::always_inline]] inline Vec vadd(Vec a, Vec b) { return _mm256_add_ps(a, b); }
[[gnu::always_inline]] inline Vec vsub(Vec a, Vec b) { return _mm256_sub_ps(a, b); }
[[gnu::always_inline]] inline Vec vdiv(Vec a, Vec b) { return _mm256_div_ps(a, b); }
[[gnu::always_inline]] inline Vec vsqrt(Vec a) { return _mm256_sqrt_ps(a); }
/// x where y > 0, +0 where y ≤ 0 or NaN, as the AVX-512 kernels' zero-masked
/// move.
[[gnu::always_inline]] inline Vec vwhere_positive(Vec y, Vec x) {
  return _mm256_and_ps(_mm256_cmp_ps(y, _mm256_setzero_ps(), _CMP_GT_OQ), x);
}

constexpr Index min_index(Index a, Index b) { return b < a ? b : a; }

/// Lanes [0, rows) of the last vector of a panel (rows in 1..8), as the
/// sign bits maskload/maskstore read.
__m256i tail_mask(Index rows) {
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  return _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(rows)), lane);
}

/// How a register tile starts: from c, from zero, or from a bias per row.
enum class Start { kC, kZero, kBias };

/// Vector v of MV at p; the last one masked (zero in the masked lanes) in a
/// panel with a tail (kTail). AVX2's masked moves are slow (a masked store
/// is microcoded on AMD), so whole panels use plain ones.
template <int MV, bool kTail>
[[gnu::always_inline]] inline __m256 load(const float* p, int v, __m256i mask) {
  return kTail && v + 1 == MV ? _mm256_maskload_ps(p, mask) : _mm256_loadu_ps(p);
}

/// One register tile: c(8·MV × NR) = start + Σ_p a(:, p) · b(p, :), over p
/// in [0, k) in order, then ReLU if kRelu. Vector v of a's column p is at
/// a + p·lda + 8v (the last one masked); b(p, j) is at b + p·sp + j·sj,
/// broadcast. MV·NR accumulators, MV vectors of a and one broadcast fit the
/// 16 registers (2 × 6: 12 + 2 + 1). Each step also pulls one line of the
/// prefetch queue's share (pf, pf_lines) towards L2.
template <int MV, int NR, Start S, bool kRelu, bool kTail>
void tile(Index k, const float* a, Index lda, const float* b, Index sp, Index sj, float* c,
          Index ldc, __m256i mask, const float* bias, const char* pf, Index pf_lines) {
  __m256 acc[MV][NR];
#pragma GCC unroll 8
  for (int j = 0; j < NR; ++j) {
#pragma GCC unroll 4
    for (int v = 0; v < MV; ++v) {
      if constexpr (S == Start::kC) {
        acc[v][j] = load<MV, kTail>(c + v * kLanes + j * ldc, v, mask);
      } else if constexpr (S == Start::kBias) {
        acc[v][j] = load<MV, kTail>(bias + v * kLanes, v, mask);
      } else {
        acc[v][j] = _mm256_setzero_ps();
      }
    }
  }
  for (Index p = 0; p < k; ++p) {
    if (p < pf_lines) _mm_prefetch(pf + 64 * p, _MM_HINT_T1);
    const float* ap = a + p * lda;
    __m256 av[MV];
#pragma GCC unroll 4
    for (int v = 0; v < MV; ++v) av[v] = load<MV, kTail>(ap + v * kLanes, v, mask);
    const float* bp = b + p * sp;
#pragma GCC unroll 8
    for (int j = 0; j < NR; ++j) {
      const __m256 bj = _mm256_broadcast_ss(bp + j * sj);
#pragma GCC unroll 4
      for (int v = 0; v < MV; ++v) acc[v][j] = _mm256_fmadd_ps(av[v], bj, acc[v][j]);
    }
  }
#pragma GCC unroll 8
  for (int j = 0; j < NR; ++j) {
#pragma GCC unroll 4
    for (int v = 0; v < MV; ++v) {
      float* dst = c + v * kLanes + j * ldc;
      // max(0, x) returns its second operand x when x is NaN (and −0 for
      // −0), as the AVX-512 kernels and Eigen's cwiseMax(0) do.
      const __m256 out = kRelu ? _mm256_max_ps(_mm256_setzero_ps(), acc[v][j]) : acc[v][j];
      if (kTail && v + 1 == MV) _mm256_maskstore_ps(dst, mask, out);
      else _mm256_storeu_ps(dst, out);
    }
  }
}

using TileFn = void (*)(Index, const float*, Index, const float*, Index, Index, float*, Index,
                        __m256i, const float*, const char*, Index);

/// tile<MV, NR, S, kRelu, kTail> for MV in 1..kMv, NR in 1..kNr, indexed
/// [kTail][MV−1][NR−1].
template <int kMv, int kNr, Start S, bool kRelu>
struct TileTable {
  TileFn fn[2][kMv][kNr]{};
  constexpr TileTable() { fill<1>(); }

private:
  template <int MV>
  constexpr void fill() {
    fill_row<MV, 1>();
    if constexpr (MV < kMv) fill<MV + 1>();
  }
  template <int MV, int NR>
  constexpr void fill_row() {
    fn[0][MV - 1][NR - 1] = &tile<MV, NR, S, kRelu, false>;
    fn[1][MV - 1][NR - 1] = &tile<MV, NR, S, kRelu, true>;
    if constexpr (NR < kNr) fill_row<MV, NR + 1>();
  }
};

/// c(m×n) = start + a(m×k) · b, b(p, j) at b + p·sp + j·sj: column tiles of
/// kNr outside, row panels of 8·kMv inside (the b tile stays in L1 while
/// the panels of a stream through). Drains `queue` over the tiles.
template <int kMv, int kNr, Start S, bool kRelu = false>
void drive(PrefetchQueue& queue, Index m, Index n, Index k, const float* a, Index lda,
           const float* b, Index sp, Index sj, float* c, Index ldc, const float* bias = nullptr) {
  static constexpr TileTable<kMv, kNr, S, kRelu> table;
  constexpr Index kPanel = kLanes * kMv;
  Index tiles_left = ((n + kNr - 1) / kNr) * ((m + kPanel - 1) / kPanel);
  for (Index j = 0; j < n; j += kNr) {
    const Index nr = min_index(kNr, n - j);
    for (Index i = 0; i < m; i += kPanel) {
      const Index rows = min_index(kPanel, m - i);
      const Index mv = (rows + kLanes - 1) / kLanes;
      // Spread what is queued evenly over the tiles left, a line per step.
      Index pf_lines = 0;
      const char* pf = nullptr;
      if (const Index left = queue.lines_left(); left > 0) {
        pf = queue.take(min_index(k, (left + tiles_left - 1) / tiles_left), &pf_lines);
      }
      --tiles_left;
      const Index tail = rows - (mv - 1) * kLanes;  // rows of the last vector, 1..8
      table.fn[tail < kLanes ? 1 : 0][mv - 1][nr - 1](k, a + i, lda, b + j * sj, sp, sj, c + i + j * ldc, ldc,
                               tail_mask(tail),
                               bias != nullptr ? bias + i : nullptr, pf, pf_lines);
    }
  }
}

/// The panel shape of every AVX2 product: 16 rows × 6 columns, 12
/// accumulators (8 loads, 2 of them vectors, per 12 FMAs).
template <Start S, bool kRelu = false>
void drive_rows(PrefetchQueue& queue, Index m, Index n, Index k, const float* a, Index lda,
                const float* b, Index sp, Index sj, float* c, Index ldc,
                const float* bias = nullptr) {
  drive<2, 6, S, kRelu>(queue, m, n, k, a, lda, b, sp, sj, c, ldc, bias);
}

/// The transposed products' panels: the same 16 × 6.
template <Start S>
void drive_transposed(PrefetchQueue& queue, Index m, Index n, Index k, const float* a, Index lda,
                      const float* b, Index sp, Index sj, float* c, Index ldc) {
  drive_rows<S>(queue, m, n, k, a, lda, b, sp, sj, c, ldc);
}

/// Rows r[0..7] of an 8×8 block become its columns, in place.
[[gnu::always_inline]] inline void transpose_block(__m256 r[8]) {
  __m256 t[8], u[8];
  for (int i = 0; i < 4; ++i) {
    t[2 * i] = _mm256_unpacklo_ps(r[2 * i], r[2 * i + 1]);
    t[2 * i + 1] = _mm256_unpackhi_ps(r[2 * i], r[2 * i + 1]);
  }
  for (int i = 0; i < 2; ++i) {
    u[4 * i] = _mm256_shuffle_ps(t[4 * i], t[4 * i + 2], 0x44);
    u[4 * i + 1] = _mm256_shuffle_ps(t[4 * i], t[4 * i + 2], 0xEE);
    u[4 * i + 2] = _mm256_shuffle_ps(t[4 * i + 1], t[4 * i + 3], 0x44);
    u[4 * i + 3] = _mm256_shuffle_ps(t[4 * i + 1], t[4 * i + 3], 0xEE);
  }
  for (int i = 0; i < 4; ++i) {
    r[i] = _mm256_permute2f128_ps(u[i], u[i + 4], 0x20);
    r[i + 4] = _mm256_permute2f128_ps(u[i], u[i + 4], 0x31);
  }
}

#include "gemm_transpose.inc"

Index round_to_lanes(Index n) { return (n + kLanes - 1) / kLanes * kLanes; }

}  // namespace

#include "gemm_entries.inc"

#include "update_kernels.inc"

double fma_loop(Index iterations) {
  // 12 independent chains (two 256-bit FMA pipes of latency 4–5 need 8–10),
  // in 12 of the 16 registers.
  constexpr int kChains = 12;
  __m256 acc[kChains];
  for (int i = 0; i < kChains; ++i) acc[i] = _mm256_set1_ps(1.0f + 0.001f * static_cast<float>(i));
  const __m256 mul = _mm256_set1_ps(0.999999f), add = _mm256_set1_ps(1e-7f);
  for (Index it = 0; it < iterations; ++it) {
#pragma GCC unroll 12
    for (int i = 0; i < kChains; ++i) acc[i] = _mm256_fmadd_ps(acc[i], mul, add);
  }
  __m256 sum = acc[0];
  for (int i = 1; i < kChains; ++i) sum = _mm256_add_ps(sum, acc[i]);
  alignas(32) float lanes[8];
  _mm256_store_ps(lanes, sum);
  volatile float sink = lanes[0] + lanes[7];
  (void)sink;
  return 2.0 * kLanes * kChains * static_cast<double>(iterations);
}

}  // namespace dtec::nn::detail::avx2

#endif  // __AVX2__ && __FMA__
