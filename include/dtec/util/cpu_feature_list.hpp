#pragma once
/// The one list of the instruction-set features the CPU checks know
/// (cpu_guard.hpp's bits and names, the build's features, cpuid's, the
/// x86-64 levels). Only the preprocessor: it is included by the load-time
/// check, compiled for the x86-64 baseline, and by the configure-time probe
/// cmake/cpu_x86_level.cpp, neither of which may run code of the build.
///
/// DTEC_CPU_FEATURES(X) calls X(Id, "name", MACRO) once per feature, in the
/// order of messages: Id makes util::kId, "name" is what both GCC's and
/// clang's __builtin_cpu_supports take (a literal), MACRO what the compiler
/// predefines (as 1) when it may use the feature.
#define DTEC_CPU_FEATURES(X)                        \
  X(Sse42, "sse4.2", __SSE4_2__)                    \
  X(Popcnt, "popcnt", __POPCNT__)                   \
  X(Avx, "avx", __AVX__)                            \
  X(Avx2, "avx2", __AVX2__)                         \
  X(Fma, "fma", __FMA__)                            \
  X(Bmi, "bmi", __BMI__)                            \
  X(Bmi2, "bmi2", __BMI2__)                         \
  X(Aes, "aes", __AES__)                            \
  X(Pclmul, "pclmul", __PCLMUL__)                   \
  X(Avx512f, "avx512f", __AVX512F__)                \
  X(Avx512bw, "avx512bw", __AVX512BW__)             \
  X(Avx512cd, "avx512cd", __AVX512CD__)             \
  X(Avx512dq, "avx512dq", __AVX512DQ__)             \
  X(Avx512vl, "avx512vl", __AVX512VL__)             \
  X(Avx512vbmi, "avx512vbmi", __AVX512VBMI__)       \
  X(Avx512vbmi2, "avx512vbmi2", __AVX512VBMI2__)    \
  X(Avx512vnni, "avx512vnni", __AVX512VNNI__)       \
  X(Avx512bf16, "avx512bf16", __AVX512BF16__)       \
  X(Avx512ifma, "avx512ifma", __AVX512IFMA__)       \
  X(Avx512bitalg, "avx512bitalg", __AVX512BITALG__) \
  X(Avx512vpopcntdq, "avx512vpopcntdq", __AVX512VPOPCNTDQ__) \
  X(Gfni, "gfni", __GFNI__)                         \
  X(Vpclmulqdq, "vpclmulqdq", __VPCLMULQDQ__)

/// 1 where MACRO is defined as 1 (the predefined feature macros are), else
/// 0, inside a macro expansion where #if cannot go: a defined MACRO has
/// already expanded to 1 when it arrives here, and only DTEC_PREDEFINED_1
/// turns into the extra argument that shifts the 1 into place.
#define DTEC_PREDEFINED(macro) DTEC_PREDEFINED_PASTE(macro)
#define DTEC_PREDEFINED_PASTE(value) DTEC_PREDEFINED_TAKE(DTEC_PREDEFINED_##value)
#define DTEC_PREDEFINED_1 0,
#define DTEC_PREDEFINED_TAKE(arg_or_junk) DTEC_PREDEFINED_SECOND(arg_or_junk 1, 0, ~)
#define DTEC_PREDEFINED_SECOND(a, b, ...) b

/// Statements that set in the std::uint32_t `out` the bit of every listed
/// feature that cpuid reports (x86-64 with GCC or clang only): the
/// load-time check's and the configure-time probe's one probe.
#define DTEC_CPUID_PROBE_ONE(id, name, macro) \
  if (__builtin_cpu_supports(name)) out |= ::dtec::util::k##id;
#define DTEC_CPUID_PROBE(out_var) \
  do {                            \
    std::uint32_t& out = out_var; \
    __builtin_cpu_init();         \
    DTEC_CPU_FEATURES(DTEC_CPUID_PROBE_ONE) \
  } while (false)
