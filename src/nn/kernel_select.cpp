// The run-time choice of the product kernels (include/dtec/nn/kernels.hpp).
// Compiled with the rest of the build's flags; it only calls the per-target
// kernel TUs, and only after cpuid said the CPU runs them.
#include "dtec/nn/kernels.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <mutex>
#include <stdexcept>
#include <string>

#include "dtec/util/cpu_guard.hpp"
#include "gemm_kernels.hpp"

namespace dtec::nn {

namespace {

// Which kernel TUs this build compiled with their instructions (CMakeLists.txt
// defines these where the compiler takes the per-file -march flags).
#if defined(DTEC_NN_KERNELS_AVX512)
constexpr bool kHaveAvx512 = true;
#else
constexpr bool kHaveAvx512 = false;
#endif
#if defined(DTEC_NN_KERNELS_AVX2)
constexpr bool kHaveAvx2 = true;
#else
constexpr bool kHaveAvx2 = false;
#endif

/// From cpuid (util::cpu_features, the load-time check's probe: libgcc's /
/// compiler-rt's feature table, which also checks that the OS saves the
/// ymm / zmm registers), at the levels the kernels' TUs are compiled for.
bool cpu_has(std::uint32_t features) { return (util::cpu_features() & features) == features; }

bool cpu_has_v3() { return cpu_has(util::kX86_64_v3); }
bool cpu_has_v4() { return cpu_has(util::kX86_64_v4); }

constexpr int kUnset = -1;
std::atomic<int> g_path{kUnset};
std::once_flag g_init;

std::string choices() { return "avx512, avx2 or generic"; }

/// The one refusal of a path this CPU cannot run, after `source` (the
/// variable, the option or the caller that asked for it).
std::string cannot_run(std::string_view source, KernelPath path) {
  const KernelPath best = best_kernel_path();
  return std::string(source) + ": this CPU cannot run the " + std::string(to_string(path)) +
         " kernels (it runs: " + std::string(to_string(best)) +
         (best == KernelPath::kGeneric ? "" : " and below") + ")";
}

KernelPath checked(std::string_view name, std::string_view source) {
  const std::optional<KernelPath> path = parse_kernel_path(name);
  if (!path) {
    throw KernelPathError(std::string(source) + ": unknown kernel path \"" + std::string(name) +
                          "\"; expected " + choices());
  }
  if (!cpu_supports(*path)) throw KernelPathError(cannot_run(source, *path));
  return *path;
}

/// The path DTEC_KERNELS forces, if it is set: the one reading of it, for
/// the first kernel_path() and for init_kernel_path_from_environment.
std::optional<KernelPath> environment_path() {
  const char* env = std::getenv("DTEC_KERNELS");
  if (env == nullptr || *env == '\0') return std::nullopt;
  return checked(env, "DTEC_KERNELS");
}

void init_once() {
  // A bad DTEC_KERNELS throws out of call_once, which then counts as not
  // called: every kernel_path() refuses until the variable is fixed.
  std::call_once(g_init, [] {
    if (g_path.load(std::memory_order_relaxed) != kUnset) return;  // set_kernel_path first
    const KernelPath path = environment_path().value_or(best_kernel_path());
    int expected = kUnset;
    g_path.compare_exchange_strong(expected, static_cast<int>(path));
  });
}

}  // namespace

std::string_view to_string(KernelPath path) {
  switch (path) {
    case KernelPath::kAvx512: return "avx512";
    case KernelPath::kAvx2: return "avx2";
    case KernelPath::kGeneric: return "generic";
  }
  return "unknown";
}

std::optional<KernelPath> parse_kernel_path(std::string_view name) {
  for (KernelPath p : {KernelPath::kAvx512, KernelPath::kAvx2, KernelPath::kGeneric}) {
    if (name == to_string(p)) return p;
  }
  return std::nullopt;
}

bool cpu_supports(KernelPath path) {
  switch (path) {
    case KernelPath::kAvx512: return kHaveAvx512 && cpu_has_v4();
    case KernelPath::kAvx2: return kHaveAvx2 && cpu_has_v3();
    case KernelPath::kGeneric: return true;
  }
  return false;
}

KernelPath best_kernel_path() {
  if (cpu_supports(KernelPath::kAvx512)) return KernelPath::kAvx512;
  if (cpu_supports(KernelPath::kAvx2)) return KernelPath::kAvx2;
  return KernelPath::kGeneric;
}

KernelPath kernel_path() {
  int p = g_path.load(std::memory_order_relaxed);
  if (p == kUnset) [[unlikely]] {
    init_once();
    p = g_path.load(std::memory_order_relaxed);
  }
  return static_cast<KernelPath>(p);
}

void set_kernel_path(KernelPath path) {
  if (!cpu_supports(path)) throw KernelPathError(cannot_run("kernels", path));
  g_path.store(static_cast<int>(path), std::memory_order_relaxed);
}

void set_kernel_path(std::string_view name) { set_kernel_path(checked(name, "kernels")); }

void init_kernel_path_from_environment() {
  if (const std::optional<KernelPath> path = environment_path()) set_kernel_path(*path);
}

std::string_view product_kernels() {
  switch (kernel_path()) {
    case KernelPath::kAvx512: return "dtec-avx512";
    case KernelPath::kAvx2: return "dtec-avx2";
    case KernelPath::kGeneric: return "eigen";
  }
  return "unknown";
}

int generic_vector_bits() {
#if defined(__AVX512F__)
  return 512;
#elif defined(__AVX2__) && defined(__FMA__)
  return 256;
#else
  return 0;
#endif
}

int vector_bits(KernelPath path) {
  switch (path) {
    case KernelPath::kAvx512: return 512;
    case KernelPath::kAvx2: return 256;
    case KernelPath::kGeneric: return generic_vector_bits();
  }
  return 0;
}

double fma_peak_gflops(KernelPath path, double seconds, int trials) {
  if (path == KernelPath::kGeneric) {
    // This code runs, so the CPU has the rest of the build's width.
    const int bits = generic_vector_bits();
    if (bits == 0 || (bits == 512 && !kHaveAvx512) || (bits == 256 && !kHaveAvx2)) return 0.0;
    path = bits == 512 ? KernelPath::kAvx512 : KernelPath::kAvx2;
  }
  if (!cpu_supports(path)) throw std::invalid_argument(cannot_run("fma peak", path));
  const auto loop = [path](detail::KIndex iterations) {
#if defined(DTEC_NN_KERNELS_AVX512)
    if (path == KernelPath::kAvx512) return detail::avx512::fma_loop(iterations);
#endif
#if defined(DTEC_NN_KERNELS_AVX2)
    if (path == KernelPath::kAvx2) return detail::avx2::fma_loop(iterations);
#endif
    (void)iterations;
    return 0.0;
  };
  using Clock = std::chrono::steady_clock;
  // Calibrate the iteration count to about `seconds`, then keep the best.
  detail::KIndex iterations = 1 << 16;
  for (;;) {
    const auto t0 = Clock::now();
    loop(iterations);
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (s >= seconds / 8 || iterations >= (detail::KIndex{1} << 40)) {
      if (s > 0) iterations = static_cast<detail::KIndex>(static_cast<double>(iterations) * seconds / s) + 1;
      break;
    }
    iterations *= 4;
  }
  double best = 0.0;
  for (int t = 0; t < trials; ++t) {
    const auto t0 = Clock::now();
    const double flops = loop(iterations);
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (s > 0) best = std::max(best, flops / s * 1e-9);
  }
  return best;
}

}  // namespace dtec::nn
