// Exit code 0 when the building CPU runs x86-64-v3 code (AVX2 and FMA).
int main() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? 0 : 1;
#else
  return 1;
#endif
}
