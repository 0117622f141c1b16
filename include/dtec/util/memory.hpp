#pragma once
/// How much memory a process may still allocate, for the pre-flight check
/// of a run (docs/reliability.md).
#include <cstddef>
#include <optional>
#include <string>

namespace dtec {

struct AvailableMemory {
  std::size_t bytes = 0;
  std::string source;  ///< where the figure comes from, for messages
};

/// The smaller of the kernel's MemAvailable (/proc/meminfo) and the room
/// left under this process's cgroup v2 limit (memory.max − memory.current),
/// where either exists; nullopt if neither can be read.
std::optional<AvailableMemory> available_memory();

/// "61.2 GB", "350 MB", "12 kB" (powers of 1000, as `free -h --si`).
std::string bytes_text(double bytes);

}  // namespace dtec
