#pragma once
/// Which matrix-product kernels the network code runs, chosen once at
/// start-up from what the CPU reports (cpuid), not from the building
/// machine: our AVX-512 kernels (src/nn/gemm_avx512.cpp, compiled for
/// x86-64-v4 in every build), our AVX2 + FMA kernels (gemm_avx2.cpp,
/// x86-64-v3), or Eigen's GEMM compiled for the rest of the build's -march
/// ("generic"). Double precision always runs Eigen's.
///
/// The environment variable DTEC_KERNELS=avx512|avx2|generic forces a path
/// (tests, benchmarks); forcing one the CPU lacks is refused (KernelPathError,
/// bad input: the dtec binary exits with code 2). The AVX-512
/// and AVX2 kernels give the same bits (docs/nn.md); the generic path rounds
/// differently. The choice is recorded in run.json (product_kernels).
#include <optional>
#include <string>
#include <string_view>

#include "dtec/util/error.hpp"

namespace dtec::nn {

enum class KernelPath { kAvx512, kAvx2, kGeneric };

/// A kernel path asked for (DTEC_KERNELS, --kernels) that does not exist or
/// that this CPU cannot run; the message names what asked and the choices.
class KernelPathError : public InputError {
public:
  using InputError::InputError;
};

/// "avx512", "avx2", "generic".
std::string_view to_string(KernelPath path);
/// The inverse of to_string; nullopt for anything else.
std::optional<KernelPath> parse_kernel_path(std::string_view name);

/// Whether this binary has the path's kernels and this CPU (cpuid, OS
/// support of the registers included) runs them. kGeneric: always.
bool cpu_supports(KernelPath path);
/// The fastest path cpu_supports.
KernelPath best_kernel_path();

/// The path the products run. Chosen on the first call: DTEC_KERNELS if set,
/// else best_kernel_path(). A DTEC_KERNELS that names no path or one the CPU
/// lacks throws KernelPathError, from this call and every later one until a
/// path is chosen (front ends check the variable first, with
/// init_kernel_path_from_environment, so that it is refused before any work).
KernelPath kernel_path();
/// Forces the path (tests, dtec bench --kernels); throws KernelPathError,
/// and changes nothing, if !cpu_supports(path). Not to be called while
/// products run on other threads.
void set_kernel_path(KernelPath path);
/// set_kernel_path(parse_kernel_path(name)), with a message naming the
/// choices or what the CPU lacks on KernelPathError.
void set_kernel_path(std::string_view name);
/// Reads DTEC_KERNELS now (a no-op when unset): as set_kernel_path(name),
/// throwing KernelPathError with a message that names the variable.
void init_kernel_path_from_environment();

/// For the provenance of results (run.json, summary.json, REPORT.md):
/// "dtec-avx512", "dtec-avx2" or "eigen" (the generic path), the path
/// kernel_path() runs.
std::string_view product_kernels();

/// This core's FP32 FMA peak in GFLOP/s at the path's vector width (512 bits
/// for kAvx512, 256 for kAvx2, generic_vector_bits() for kGeneric, 0 where
/// that is neither): a register-resident loop of independent FMAs, the best
/// of `trials` runs of about `seconds` each. Throws std::invalid_argument
/// for a path the CPU lacks.
double fma_peak_gflops(KernelPath path, double seconds = 0.2, int trials = 5);

/// The vector width of the generic path: what the rest of the build was
/// compiled for (512 with AVX-512 F, 256 with AVX2 + FMA, else 0: no FMA).
int generic_vector_bits();
/// 512, 256 or generic_vector_bits() for the path.
int vector_bits(KernelPath path);

}  // namespace dtec::nn
