#include "dtec/util/build_info.hpp"

#include <fstream>

#include "dtec/util/version.hpp"

namespace dtec {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (!line.starts_with("model name")) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) break;
    const std::size_t start = line.find_first_not_of(" \t", colon + 1);
    return start == std::string::npos ? "unknown" : line.substr(start);
  }
  return "unknown";
}

nlohmann::json provenance_json(std::string_view kernels) {
  const BuildInfo& b = build_info();
  return {{"dtec_version", kDtecVersion}, {"git_commit", b.git_commit},
          {"git_dirty", b.git_dirty},     {"compiler", b.compiler},
          {"build_flags", b.flags},       {"cpu_model", cpu_model()},
          {"product_kernels", std::string(kernels)}};
}

}  // namespace dtec
