#include "dtec/util/memory.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

namespace dtec {
namespace {

std::optional<std::size_t> read_number(const std::string& path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word) || word == "max") return std::nullopt;
  try {
    return static_cast<std::size_t>(std::stoull(word));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

/// This process's cgroup v2 directory ("0::/PATH" in /proc/self/cgroup).
std::optional<std::string> cgroup_dir() {
  std::ifstream in("/proc/self/cgroup");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("0::", 0) == 0) return "/sys/fs/cgroup" + line.substr(3);
  }
  return std::nullopt;
}

}  // namespace

std::optional<AvailableMemory> available_memory() {
  std::optional<AvailableMemory> best;
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::size_t kb = 0;
  std::string unit;
  while (meminfo >> key >> kb) {
    std::getline(meminfo, unit);
    if (key == "MemAvailable:") {
      best = AvailableMemory{kb * 1024, "MemAvailable in /proc/meminfo"};
      break;
    }
  }
  if (const auto dir = cgroup_dir()) {
    const auto max = read_number(*dir + "/memory.max");
    const auto current = read_number(*dir + "/memory.current");
    if (max && current) {
      const std::size_t room = *max > *current ? *max - *current : 0;
      if (!best || room < best->bytes) best = AvailableMemory{room, "the cgroup's memory.max"};
    }
  }
  return best;
}

std::string bytes_text(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  int u = 0;
  while (bytes >= 1000 && u < 5) {
    bytes /= 1000;
    ++u;
  }
  return u == 0 ? fmt::format("{:.0f} B", bytes) : fmt::format("{:.1f} {}", bytes, units[u]);
}

}  // namespace dtec
