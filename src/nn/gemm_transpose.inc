// The transpositions of the products (a batch, a result) on one target's
// vectors: included by each kernel TU inside its anonymous namespace, after
// it has defined kLanes, Index, Vec, vload, vstore, vadd, vwhere_positive
// (x where y > 0, +0 where y ≤ 0 or NaN) and transpose_block (the kLanes ×
// kLanes block in registers). No #include here: the file is text inside a
// namespace.

/// What a transposition does with dst: store, add, or store where the ReLU
/// output y (shaped like dst) is positive and zero elsewhere.
enum class Out { kStore, kAdd, kReluMask };

template <Out O>
inline Vec combine(const float* d, const float* y, Vec x) {
  if constexpr (O == Out::kAdd) return vadd(vload(d), x);
  if constexpr (O == Out::kReluMask) return vwhere_positive(vload(y), x);
  return x;
}

template <Out O>
inline float combine(float d, float y, float x) {
  if constexpr (O == Out::kAdd) return d + x;
  if constexpr (O == Out::kReluMask) return y > 0.0f ? x : 0.0f;
  return x;
}

/// dst(j, i) = src(i, j), combined per O, for src rows×cols (lds); y(j, i)
/// at y + j + i·ldy (only kReluMask reads it).
template <Out O>
void transpose(Index rows, Index cols, const float* src, Index lds, float* dst, Index ldd,
               const float* y = nullptr, Index ldy = 0) {
  Index j0 = 0;
  for (; j0 + kLanes <= cols; j0 += kLanes) {
    Index i0 = 0;
    for (; i0 + kLanes <= rows; i0 += kLanes) {
      Vec r[kLanes];
      for (int j = 0; j < kLanes; ++j) r[j] = vload(src + i0 + (j0 + j) * lds);
      transpose_block(r);
      for (int i = 0; i < kLanes; ++i) {
        float* d = dst + j0 + (i0 + i) * ldd;
        // y exists only for kReluMask (no pointer arithmetic on a null y).
        const float* yi = O == Out::kReluMask ? y + j0 + (i0 + i) * ldy : nullptr;
        vstore(d, combine<O>(d, yi, r[i]));
      }
    }
    for (; i0 < rows; ++i0) {
      for (Index j = j0; j < j0 + kLanes; ++j) {
        float& d = dst[j + i0 * ldd];
        d = combine<O>(d, O == Out::kReluMask ? y[j + i0 * ldy] : 0.0f, src[i0 + j * lds]);
      }
    }
  }
  for (; j0 < cols; ++j0) {
    for (Index i = 0; i < rows; ++i) {
      float& d = dst[j0 + i * ldd];
      d = combine<O>(d, O == Out::kReluMask ? y[j0 + i * ldy] : 0.0f, src[i + j0 * lds]);
    }
  }
}
