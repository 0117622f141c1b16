// The load-time CPU check (dtec/util/cpu_guard.hpp): which features are
// missing, the message, and that this build's own features are ones the CPU
// running the test reports (else the check would have stopped the test).
#include <gtest/gtest.h>

#include "dtec/util/cpu_guard.hpp"

namespace dtec::util {
namespace {

TEST(CpuGuard, NamesTheBuiltFeaturesTheCpuLacksInOrder) {
  EXPECT_EQ(missing_cpu_features(kAvx2 | kFma, kAvx2), "fma");
  EXPECT_EQ(missing_cpu_features(kAvx2 | kFma | kAvx512f | kAvx512bw, kAvx2 | kFma),
            "avx512f, avx512bw");
  EXPECT_EQ(missing_cpu_features(kAvx512vl | kAvx2, kAvx512vl), "avx2");
}

TEST(CpuGuard, NothingIsMissingWhereTheCpuHasEverything) {
  EXPECT_EQ(missing_cpu_features(0, 0), "");
  EXPECT_EQ(missing_cpu_features(kAvx2 | kFma | kBmi2, kAvx2 | kFma | kBmi2 | kAvx512f), "");
  EXPECT_EQ(missing_cpu_features(0, kAvx2), "");
}

TEST(CpuGuard, ThisBuildsFeaturesAreTheCpusOwn) {
  EXPECT_EQ(missing_cpu_features(built_cpu_features(), cpu_features()), "");
#if defined(__AVX2__)
  EXPECT_NE(built_cpu_features() & kAvx2, 0u);
#else
  EXPECT_EQ(built_cpu_features() & kAvx2, 0u);
#endif
#if defined(__AVX512F__)
  EXPECT_NE(built_cpu_features() & kAvx512f, 0u);
#else
  EXPECT_EQ(built_cpu_features() & kAvx512f, 0u);
#endif
}

TEST(CpuGuard, TheMessageNamesWhatIsMissingAndTheFix) {
  const std::string m = cpu_guard_message("avx512f, avx512bw");
  EXPECT_NE(m.find("lacks avx512f, avx512bw"), std::string::npos) << m;
  EXPECT_NE(m.find("-DDTEC_ARCH=portable"), std::string::npos) << m;
  EXPECT_NE(m.find("DTEC_ARCH="), std::string::npos) << m;
  EXPECT_EQ(m.back(), '\n');
}

}  // namespace
}  // namespace dtec::util
