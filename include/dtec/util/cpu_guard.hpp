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

#include "dtec/util/cpu_feature_list.hpp"

namespace dtec::util {

/// The instruction-set features the check knows, one bit each, in the
/// order of cpu_feature_list.hpp (those that both GCC's and clang's
/// __builtin_cpu_supports name).
enum CpuFeatureIndex : unsigned {
#define DTEC_CPU_FEATURE_INDEX(id, name, macro) kIndex##id,
  DTEC_CPU_FEATURES(DTEC_CPU_FEATURE_INDEX)
#undef DTEC_CPU_FEATURE_INDEX
  kCpuFeatureCount
};
static_assert(kCpuFeatureCount <= 32, "one bit per feature in a std::uint32_t");
enum CpuFeature : std::uint32_t {
#define DTEC_CPU_FEATURE_BIT(id, name, macro) k##id = 1u << kIndex##id,
  DTEC_CPU_FEATURES(DTEC_CPU_FEATURE_BIT)
#undef DTEC_CPU_FEATURE_BIT
};

/// The x86-64 levels as the product kernels' translation units are compiled
/// for them (-march=x86-64-v3 / -v4), by the features that tell them apart:
/// v3's AVX2, FMA, BMI1/2 (its F16C, LZCNT, MOVBE come with every such CPU);
/// v4's AVX-512 F, BW, CD, DQ, VL on top.
inline constexpr std::uint32_t kX86_64_v3 = kAvx2 | kFma | kBmi | kBmi2;
inline constexpr std::uint32_t kX86_64_v4 =
    kX86_64_v3 | kAvx512f | kAvx512bw | kAvx512cd | kAvx512dq | kAvx512vl;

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
