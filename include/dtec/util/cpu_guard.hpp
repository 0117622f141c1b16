#pragma once
/// The start-up check that this CPU runs what the build was compiled for.
///
/// Everything but the product kernels is compiled for one x86-64 level
/// (DTEC_ARCH, CMakeLists.txt). A binary copied to a CPU without that
/// level's instructions would die with SIGILL somewhere, often deep in a
/// run; instead every executable (and the Python module) checks at load
/// time, before any other static initialiser of ours, and exits with code 2
/// and one message naming the missing features and the fix (cpu_guard.cpp,
/// compiled for the x86-64 baseline so that the check itself runs anywhere).
#include <cstdint>
#include <string>

namespace dtec::util {

/// The instruction-set features the check knows, one bit each: those that
/// both GCC's and clang's __builtin_cpu_supports name.
enum CpuFeature : std::uint32_t {
  kSse42 = 1u << 0, kPopcnt = 1u << 1, kAvx = 1u << 2, kAvx2 = 1u << 3, kFma = 1u << 4,
  kBmi = 1u << 5, kBmi2 = 1u << 6, kAes = 1u << 7, kPclmul = 1u << 8,
  kAvx512f = 1u << 9, kAvx512bw = 1u << 10, kAvx512cd = 1u << 11, kAvx512dq = 1u << 12,
  kAvx512vl = 1u << 13, kAvx512vbmi = 1u << 14, kAvx512vbmi2 = 1u << 15,
  kAvx512vnni = 1u << 16, kAvx512bf16 = 1u << 17, kAvx512ifma = 1u << 18,
  kAvx512bitalg = 1u << 19, kAvx512vpopcntdq = 1u << 20, kGfni = 1u << 21,
  kVpclmulqdq = 1u << 22,
};

/// The features the rest of the build was compiled to use (its predefined
/// macros, cpu_features_built.cpp).
std::uint32_t built_cpu_features();
/// The features this CPU (and OS) reports (cpuid).
std::uint32_t cpu_features();
/// The names of the features in `built` that `cpu` lacks, comma-separated;
/// empty when none.
std::string missing_cpu_features(std::uint32_t built, std::uint32_t cpu);
/// The message the check prints when `missing` is not empty.
std::string cpu_guard_message(const std::string& missing);

}  // namespace dtec::util
