// One main for all benchmark files (bench/<concept>_bench.cpp). The context
// names the product kernels the run used (chosen at start-up from cpuid, or
// DTEC_KERNELS=avx512|avx2|generic; a path the CPU lacks exits 2).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "dtec/nn/kernels.hpp"

int main(int argc, char** argv) {
  try {
    dtec::nn::init_kernel_path_from_environment();
  } catch (const dtec::nn::KernelPathError& e) {
    std::fprintf(stderr, "dtec-bench: %s\n", e.what());
    return 2;
  }
  benchmark::AddCustomContext("dtec_kernels",
                              std::string(dtec::nn::to_string(dtec::nn::kernel_path())));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
