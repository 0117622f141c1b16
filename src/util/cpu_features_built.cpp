// What the rest of the build was compiled for: compiled with the build's
// flags, it only reads the compiler's predefined macros into a constant (no
// code of this TU runs before the check).
#include "dtec/util/cpu_guard.hpp"

namespace dtec::util {

namespace {

constexpr std::uint32_t kBuilt = 0u
#if defined(__SSE4_2__)
    | kSse42
#endif
#if defined(__POPCNT__)
    | kPopcnt
#endif
#if defined(__AVX__)
    | kAvx
#endif
#if defined(__AVX2__)
    | kAvx2
#endif
#if defined(__FMA__)
    | kFma
#endif
#if defined(__BMI__)
    | kBmi
#endif
#if defined(__BMI2__)
    | kBmi2
#endif
#if defined(__AES__)
    | kAes
#endif
#if defined(__PCLMUL__)
    | kPclmul
#endif
#if defined(__AVX512F__)
    | kAvx512f
#endif
#if defined(__AVX512BW__)
    | kAvx512bw
#endif
#if defined(__AVX512CD__)
    | kAvx512cd
#endif
#if defined(__AVX512DQ__)
    | kAvx512dq
#endif
#if defined(__AVX512VL__)
    | kAvx512vl
#endif
#if defined(__AVX512VBMI__)
    | kAvx512vbmi
#endif
#if defined(__AVX512VBMI2__)
    | kAvx512vbmi2
#endif
#if defined(__AVX512VNNI__)
    | kAvx512vnni
#endif
#if defined(__AVX512BF16__)
    | kAvx512bf16
#endif
#if defined(__AVX512IFMA__)
    | kAvx512ifma
#endif
#if defined(__AVX512BITALG__)
    | kAvx512bitalg
#endif
#if defined(__AVX512VPOPCNTDQ__)
    | kAvx512vpopcntdq
#endif
#if defined(__GFNI__)
    | kGfni
#endif
#if defined(__VPCLMULQDQ__)
    | kVpclmulqdq
#endif
    ;

}  // namespace

// Read by the check through a constant, not a call, so that it runs no code
// compiled for the build's level.
extern const std::uint32_t dtec_built_cpu_features = kBuilt;

std::uint32_t built_cpu_features() { return kBuilt; }

}  // namespace dtec::util
