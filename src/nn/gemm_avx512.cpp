// The AVX-512 kernels (gemm_kernels.hpp): compiled with -march=x86-64-v4
// whatever the rest of the build targets (CMakeLists.txt), run only where
// cpuid reports AVX-512 (kernel_select.cpp). Nothing here is inline in a
// shared header (see gemm_kernels.hpp on the ODR): no std:: templates.
#include "gemm_kernels.hpp"

#if defined(__AVX512F__)

#include <immintrin.h>

namespace dtec::nn::detail::avx512 {

namespace {

using Index = KIndex;
constexpr Index kLanes = 16;

// The vector operations gemm_transpose.inc and update_kernels.inc are
// written in.
using Vec = __m512;
using Mask = __mmask16;
[[gnu::always_inline]] inline Vec vset1(float x) { return _mm512_set1_ps(x); }
[[gnu::always_inline]] inline Vec vload(const float* p) { return _mm512_loadu_ps(p); }
[[gnu::always_inline]] inline void vstore(float* p, Vec x) { _mm512_storeu_ps(p, x); }
[[gnu::always_inline]] inline Vec vload_tail(const float* p, Mask m) { return _mm512_maskz_loadu_ps(m, p); }
[[gnu::always_inline]] inline void vstore_tail(float* p, Vec x, Mask m) { _mm512_mask_storeu_ps(p, m, x); }
[[gnu::always_inline]] inline Vec vfmadd(Vec a, Vec b, Vec c) { return _mm512_fmadd_ps(a, b, c); }
[[gnu::always_inline]] inline Vec vmul(Vec a, Vec b) { return _mm512_mul_ps(a, b); }
[[gnu::always_inline]] inline Vec vadd(Vec a, Vec b) { return _mm512_add_ps(a, b); }
[[gnu::always_inline]] inline Vec vsub(Vec a, Vec b) { return _mm512_sub_ps(a, b); }
[[gnu::always_inline]] inline Vec vdiv(Vec a, Vec b) { return _mm512_div_ps(a, b); }
[[gnu::always_inline]] inline Vec vsqrt(Vec a) { return _mm512_sqrt_ps(a); }
/// x where y > 0, +0 where y ≤ 0 or NaN (a zero-masked move).
[[gnu::always_inline]] inline Vec vwhere_positive(Vec y, Vec x) {
  return _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(y, _mm512_setzero_ps(), _CMP_GT_OQ), x);
}

constexpr Index min_index(Index a, Index b) { return b < a ? b : a; }

/// Lanes [0, rows) of the last vector of a panel (rows in 1..16).
__mmask16 tail_mask(Index rows) {
  return rows >= kLanes ? static_cast<__mmask16>(0xFFFF)
                        : static_cast<__mmask16>((1u << static_cast<unsigned>(rows)) - 1u);
}

/// How a register tile starts: from c, from zero, or from a bias per row.
enum class Start { kC, kZero, kBias };

/// One register tile: c(16·MV × NR) = start + Σ_p a(:, p) · b(p, :), over p
/// in [0, k) in order, then ReLU if kRelu. Vector v of a's column p is at
/// a + p·lda + 16v (the last one masked); b(p, j) is at b + p·sp + j·sj,
/// broadcast. MV·NR accumulators, MV vectors of a and one broadcast stay in
/// the 32 registers. Each step also pulls one line of the prefetch queue's
/// share (pf, pf_lines) towards L2.
template <int MV, int NR, Start S, bool kRelu>
void tile(Index k, const float* a, Index lda, const float* b, Index sp, Index sj, float* c,
          Index ldc, __mmask16 mask, const float* bias, const char* pf, Index pf_lines) {
  __m512 acc[MV][NR];
#pragma GCC unroll 8
  for (int j = 0; j < NR; ++j) {
#pragma GCC unroll 4
    for (int v = 0; v < MV; ++v) {
      if constexpr (S == Start::kC) {
        const float* src = c + v * kLanes + j * ldc;
        acc[v][j] = v + 1 == MV ? _mm512_maskz_loadu_ps(mask, src) : _mm512_loadu_ps(src);
      } else if constexpr (S == Start::kBias) {
        const float* src = bias + v * kLanes;
        acc[v][j] = v + 1 == MV ? _mm512_maskz_loadu_ps(mask, src) : _mm512_loadu_ps(src);
      } else {
        acc[v][j] = _mm512_setzero_ps();
      }
    }
  }
  for (Index p = 0; p < k; ++p) {
    if (p < pf_lines) _mm_prefetch(pf + 64 * p, _MM_HINT_T1);
    const float* ap = a + p * lda;
    __m512 av[MV];
#pragma GCC unroll 4
    for (int v = 0; v < MV; ++v) {
      av[v] = v + 1 == MV ? _mm512_maskz_loadu_ps(mask, ap + v * kLanes) : _mm512_loadu_ps(ap + v * kLanes);
    }
    const float* bp = b + p * sp;
#pragma GCC unroll 8
    for (int j = 0; j < NR; ++j) {
      const __m512 bj = _mm512_set1_ps(bp[j * sj]);
#pragma GCC unroll 4
      for (int v = 0; v < MV; ++v) acc[v][j] = _mm512_fmadd_ps(av[v], bj, acc[v][j]);
    }
  }
#pragma GCC unroll 8
  for (int j = 0; j < NR; ++j) {
#pragma GCC unroll 4
    for (int v = 0; v < MV; ++v) {
      float* dst = c + v * kLanes + j * ldc;
      // max(0, x) keeps a NaN x (and −0), as Eigen's cwiseMax(0) does. (The
      // masked form: GCC 12's unmasked one reads an "undefined" vector.)
      const __m512 out = kRelu ? _mm512_mask_max_ps(acc[v][j], static_cast<__mmask16>(0xFFFF),
                                                    _mm512_setzero_ps(), acc[v][j])
                               : acc[v][j];
      if (v + 1 == MV) _mm512_mask_storeu_ps(dst, mask, out);
      else _mm512_storeu_ps(dst, out);
    }
  }
}

using TileFn = void (*)(Index, const float*, Index, const float*, Index, Index, float*, Index,
                        __mmask16, const float*, const char*, Index);

/// tile<MV, NR, S, kRelu> for MV in 1..kMv, NR in 1..kNr, indexed [MV−1][NR−1].
template <int kMv, int kNr, Start S, bool kRelu>
struct TileTable {
  TileFn fn[kMv][kNr]{};
  constexpr TileTable() { fill<1>(); }

private:
  template <int MV>
  constexpr void fill() {
    fill_row<MV, 1>();
    if constexpr (MV < kMv) fill<MV + 1>();
  }
  template <int MV, int NR>
  constexpr void fill_row() {
    fn[MV - 1][NR - 1] = &tile<MV, NR, S, kRelu>;
    if constexpr (NR < kNr) fill_row<MV, NR + 1>();
  }
};

/// c(m×n) = start + a(m×k) · b, b(p, j) at b + p·sp + j·sj: column tiles of
/// kNr outside, row panels of 16·kMv inside (the b tile stays in L1 while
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
      table.fn[mv - 1][nr - 1](k, a + i, lda, b + j * sj, sp, sj, c + i + j * ldc, ldc,
                               tail_mask(rows - (mv - 1) * kLanes),
                               bias != nullptr ? bias + i : nullptr, pf, pf_lines);
    }
  }
}

/// Rows r[0..15] of a 16×16 block become its columns, in place.
[[gnu::always_inline]] inline void transpose_block(__m512 r[16]) {
  __m512 t[16];
  for (int i = 0; i < 8; ++i) {
    t[2 * i] = _mm512_unpacklo_ps(r[2 * i], r[2 * i + 1]);
    t[2 * i + 1] = _mm512_unpackhi_ps(r[2 * i], r[2 * i + 1]);
  }
  for (int i = 0; i < 4; ++i) {
    const __m512d a0 = _mm512_castps_pd(t[4 * i]), a1 = _mm512_castps_pd(t[4 * i + 1]);
    const __m512d a2 = _mm512_castps_pd(t[4 * i + 2]), a3 = _mm512_castps_pd(t[4 * i + 3]);
    r[4 * i] = _mm512_castpd_ps(_mm512_unpacklo_pd(a0, a2));
    r[4 * i + 1] = _mm512_castpd_ps(_mm512_unpackhi_pd(a0, a2));
    r[4 * i + 2] = _mm512_castpd_ps(_mm512_unpacklo_pd(a1, a3));
    r[4 * i + 3] = _mm512_castpd_ps(_mm512_unpackhi_pd(a1, a3));
  }
  for (int i = 0; i < 4; ++i) {
    t[i] = _mm512_shuffle_f32x4(r[i], r[i + 4], 0x88);
    t[i + 4] = _mm512_shuffle_f32x4(r[i], r[i + 4], 0xdd);
    t[i + 8] = _mm512_shuffle_f32x4(r[i + 8], r[i + 12], 0x88);
    t[i + 12] = _mm512_shuffle_f32x4(r[i + 8], r[i + 12], 0xdd);
  }
  for (int i = 0; i < 8; ++i) {
    r[i] = _mm512_shuffle_f32x4(t[i], t[i + 8], 0x88);
    r[i + 8] = _mm512_shuffle_f32x4(t[i], t[i + 8], 0xdd);
  }
}

#include "gemm_transpose.inc"

Index round_to_lanes(Index n) { return (n + kLanes - 1) / kLanes * kLanes; }

/// drive() with the panel height that wastes least: 64 rows × 6 columns
/// (10 loads per 24 FMAs) unless the rows split into whole 48-row panels
/// (3 × 8); 256 rows as 5 panels of 48 would leave a 16-row panel that runs
/// at half speed.
template <Start S, bool kRelu = false>
void drive_rows(PrefetchQueue& queue, Index m, Index n, Index k, const float* a, Index lda,
                const float* b, Index sp, Index sj, float* c, Index ldc,
                const float* bias = nullptr) {
  if (m % 48 == 0) drive<3, 8, S, kRelu>(queue, m, n, k, a, lda, b, sp, sj, c, ldc, bias);
  else drive<4, 6, S, kRelu>(queue, m, n, k, a, lda, b, sp, sj, c, ldc, bias);
}

/// The transposed products' panels (their rows are a batch of up to 128):
/// 64 × 6.
template <Start S>
void drive_transposed(PrefetchQueue& queue, Index m, Index n, Index k, const float* a, Index lda,
                      const float* b, Index sp, Index sj, float* c, Index ldc) {
  drive<4, 6, S>(queue, m, n, k, a, lda, b, sp, sj, c, ldc);
}

}  // namespace

#include "gemm_entries.inc"

#include "update_kernels.inc"

double fma_loop(Index iterations) {
  // 16 independent chains (two 512-bit FMA pipes of latency 4 need 8).
  constexpr int kChains = 16;
  __m512 acc[kChains];
  for (int i = 0; i < kChains; ++i) acc[i] = _mm512_set1_ps(1.0f + 0.001f * static_cast<float>(i));
  const __m512 mul = _mm512_set1_ps(0.999999f), add = _mm512_set1_ps(1e-7f);
  for (Index it = 0; it < iterations; ++it) {
#pragma GCC unroll 16
    for (int i = 0; i < kChains; ++i) acc[i] = _mm512_fmadd_ps(acc[i], mul, add);
  }
  __m512 sum = acc[0];
  for (int i = 1; i < kChains; ++i) sum = _mm512_add_ps(sum, acc[i]);
  volatile float sink = _mm512_reduce_add_ps(sum);
  (void)sink;
  return 2.0 * kLanes * kChains * static_cast<double>(iterations);
}

}  // namespace dtec::nn::detail::avx512

#endif  // __AVX512F__
