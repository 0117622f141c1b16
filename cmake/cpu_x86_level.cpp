// Exit code: the x86-64 micro-architecture level the building CPU runs,
// 4 (x86-64-v4: AVX-512 F, BW, CD, DQ, VL), 3 (x86-64-v3: AVX2, FMA, BMI1/2)
// or 0 (anything else, or not x86-64). The features and the levels are the
// load-time check's (include/dtec/util/cpu_guard.hpp).
#include "dtec/util/cpu_guard.hpp"

int main() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  std::uint32_t f = 0;
  DTEC_CPUID_PROBE(f);
  const auto has = [f](std::uint32_t level) { return (f & level) == level; };
  return has(dtec::util::kX86_64_v4) ? 4 : has(dtec::util::kX86_64_v3) ? 3 : 0;
#else
  return 0;
#endif
}
