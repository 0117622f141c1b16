// What the rest of the build was compiled for: compiled with the build's
// flags, it only reads the compiler's predefined macros into a constant (no
// code of this TU runs before the check).
#include "dtec/util/cpu_guard.hpp"

namespace dtec::util {

namespace {

constexpr std::uint32_t kBuilt = 0u
#define DTEC_CPU_FEATURE_BUILT(id, name, macro) | (DTEC_PREDEFINED(macro) ? k##id : 0u)
    DTEC_CPU_FEATURES(DTEC_CPU_FEATURE_BUILT)
#undef DTEC_CPU_FEATURE_BUILT
    ;

// DTEC_PREDEFINED needs the macros defined as 1, as GCC and clang define
// them: a build for x86-64-v2 or above has SSE4.2 and must say so.
#if defined(__SSE4_2__)
static_assert((kBuilt & kSse42) != 0, "a predefined feature macro is not 1");
#endif

}  // namespace

// Read by the check through a constant, not a call, so that it runs no code
// compiled for the build's level.
extern const std::uint32_t dtec_built_cpu_features = kBuilt;

std::uint32_t built_cpu_features() { return kBuilt; }

}  // namespace dtec::util
