#pragma once
/// Checkpoint files: versioned, checksummed, written atomically. The payload
/// is a list of tagged, versioned sections (util/sections.hpp) that this
/// layer does not look into: a run's checkpoint (experiment/run.hpp) or a
/// policy on its own (experiment/policy_file.hpp). It guarantees that a
/// payload read back is exactly the one written, or an InputError says why
/// not.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace dtec::experiment {

/// Checkpoint format version this build writes and reads: the envelope's
/// and the section list's. What is inside a section has the section's own
/// version (raise that one when its fields change).
// 2: two random streams; 3: the TD3 flag; 4: RoundMetrics's delivered_latency_ms
// and p95_latency_ms (the rows are stored as bytes); 5: RoundMetrics's actor_q, the
// world's channel process and twin as components of their own; 6: tagged,
// versioned sections instead of one payload written field after field.
inline constexpr std::uint32_t kCheckpointVersion = 6;

/// The file's bytes: magic, version, payload size, payload and its FNV-1a
/// checksum.
std::string encode_checkpoint(std::string_view payload);

/// The payload of a checkpoint file's bytes. InputError naming `name` for a
/// truncated, foreign, other-version or corrupt (checksum) file.
std::string decode_checkpoint(std::string_view bytes, std::string_view name);

/// Writes encode_checkpoint(payload) to `path` atomically (temporary file,
/// fsync, rename).
void write_checkpoint(const std::filesystem::path& path, std::string_view payload);

/// The payload of a checkpoint file. InputError naming the file for a
/// missing, unreadable or directory path, and as decode_checkpoint.
std::string read_checkpoint(const std::filesystem::path& path);

}  // namespace dtec::experiment
