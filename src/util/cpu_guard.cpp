// The load-time CPU check (dtec/util/cpu_guard.hpp). Compiled for the x86-64
// baseline whatever DTEC_ARCH says (CMakeLists.txt), and its constructor
// calls only C and the compiler's cpuid builtins: an inline C++ function
// (std::string's, say) may be merged by the linker with a copy compiled for
// the build's level, which is what must not run before the check.
#include "dtec/util/cpu_guard.hpp"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

namespace dtec::util {

extern const std::uint32_t dtec_built_cpu_features;  // cpu_features_built.cpp

namespace {

struct Named {
  std::uint32_t bit;
  const char* name;
};

constexpr Named kNames[] = {
#define DTEC_CPU_FEATURE_NAME(id, name, macro) {k##id, name},
    DTEC_CPU_FEATURES(DTEC_CPU_FEATURE_NAME)
#undef DTEC_CPU_FEATURE_NAME
};

std::uint32_t cpuid_features() {
  std::uint32_t f = 0;
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  // __builtin_cpu_supports takes only literals: one statement per feature.
  DTEC_CPUID_PROBE(f);
#endif
  return f;
}

/// The missing features' names into out (always terminated); their count.
int missing_names(std::uint32_t built, std::uint32_t cpu, char* out, size_t cap) {
  int count = 0;
  out[0] = '\0';
  for (const Named& n : kNames) {
    if ((built & n.bit) != 0 && (cpu & n.bit) == 0) {
      if (count++ > 0) strncat(out, ", ", cap - strlen(out) - 1);
      strncat(out, n.name, cap - strlen(out) - 1);
    }
  }
  return count;
}

void format_message(const char* missing, char* out, size_t cap) {
  snprintf(out, cap,
           "dtec: this CPU lacks %s, which this build was compiled to use "
           "(DTEC_ARCH=%s, -march=%s): build on this machine's kind, or configure with "
           "-DDTEC_ARCH=portable for one binary that runs on every x86-64-v3 (AVX2 + FMA) "
           "CPU, or -DDTEC_ARCH=none for any x86-64 (docs/cluster.md)\n",
           missing, DTEC_BUILT_ARCH, DTEC_BUILT_MARCH);
}

// Priority 101: before the default-priority static initialisers of every
// other TU of ours, which may already run the build's instructions.
[[gnu::constructor(101)]] void check_cpu_at_load() {
  char missing[512];
  if (missing_names(dtec_built_cpu_features, cpuid_features(), missing, sizeof missing) == 0) return;
  char message[1024];
  format_message(missing, message, sizeof message);
  fputs(message, stderr);
  _Exit(2);
}

}  // namespace

std::uint32_t cpu_features() { return cpuid_features(); }

std::string missing_cpu_features(std::uint32_t built, std::uint32_t cpu) {
  char out[512];
  missing_names(built, cpu, out, sizeof out);
  return out;
}

std::string cpu_guard_message(const std::string& missing) {
  char out[1024];
  format_message(missing.c_str(), out, sizeof out);
  return out;
}

}  // namespace dtec::util

// Referenced by every executable's link (CMakeLists.txt: --undefined), so that
// this object, and with it the check, is taken from the static library.
extern "C" void dtec_cpu_guard_linked() {}
