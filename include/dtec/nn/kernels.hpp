#pragma once
/// Which matrix-product kernels this build's network code runs, for the
/// provenance of results (run.json, summary.json, REPORT.md): products
/// round differently on each.
#include <string_view>

namespace dtec::nn {

/// "dtec-avx512" (our single-precision AVX-512 kernels, src/nn/gemm_avx512.cpp)
/// or "eigen" (Eigen's own, vectorised for the build's -march).
std::string_view product_kernels();

}  // namespace dtec::nn
