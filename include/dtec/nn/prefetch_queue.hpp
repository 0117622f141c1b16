#pragma once
/// Memory to pull towards L2 while the next matrix products run.
#include <cstddef>

namespace dtec::nn {

/// Memory that the caller reads right after the next products (Adam's
/// moments and the target's parameters of the layer being differentiated):
/// our product kernels (src/nn/gemm_avx512.cpp, gemm_avx2.cpp) pull it into
/// L2 a cache line per multiply-add step, so that the memory-bound optimiser step finds it
/// there instead of in L3. A hint only: it changes no result, and the other
/// product paths ignore it. Part of a BasicProductWorkspace.
class PrefetchQueue {
public:
  /// Appends [p, p + bytes); at most kMaxRanges ranges are kept.
  void add(const void* p, std::size_t bytes);
  /// Forgets what is left.
  void clear() { count_ = next_ = 0; }
  /// 64-byte lines left to pull.
  std::ptrdiff_t lines_left() const;
  /// Up to `lines` contiguous lines from the front, removed; *got says how
  /// many (0 when empty).
  const char* take(std::ptrdiff_t lines, std::ptrdiff_t* got);

private:
  static constexpr int kMaxRanges = 8;
  struct Range {
    const char* begin;
    const char* end;
  };
  Range ranges_[kMaxRanges]{};
  int count_ = 0;
  int next_ = 0;
};

}  // namespace dtec::nn
