#pragma once
/// What built this binary: the provenance that run.json, summary.json and
/// REPORT.md record, since learner results depend on the compiler, its
/// flags (the -march level) and the code (docs/results.md).
#include <string>

#include <nlohmann/json.hpp>

namespace dtec {

struct BuildInfo {
  const char* git_commit;  ///< HEAD of the source tree at build time, or "unknown"
  bool git_dirty;          ///< tracked files differed from that commit
  const char* compiler;    ///< id and version, e.g. "GNU 12.2.0"
  const char* flags;       ///< compile flags of the build type, -march included
};

/// This binary's build (generated at build time, cmake/build_info.cmake).
const BuildInfo& build_info();

/// The CPU this process runs on: /proc/cpuinfo's first "model name", or
/// "unknown".
std::string cpu_model();

/// Everything above plus `kernels` (which product kernels the network code
/// runs, nn::product_kernels()) as one JSON object.
nlohmann::json provenance_json(std::string_view kernels);

}  // namespace dtec
