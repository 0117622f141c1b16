// One main for all benchmark files (bench/<concept>_bench.cpp).
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
