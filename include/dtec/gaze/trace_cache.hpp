#pragma once
/// The binary cache of an AttentionTrace (format in docs/gaze.md, "Cache
/// format").
#include <filesystem>
#include <string_view>

#include "dtec/gaze/attention_trace.hpp"

namespace dtec::gaze {

/// Binary cache (versioned, checksummed), written atomically.
void save_trace(const std::filesystem::path& path, const AttentionTrace& trace);
/// Throws InputError naming the file for a missing, truncated, corrupt or
/// foreign file.
AttentionTrace load_trace(const std::filesystem::path& path);
/// Same, from the file's bytes already in memory; `name` is used in messages.
AttentionTrace parse_trace(std::string_view bytes, std::string_view name);

}  // namespace dtec::gaze
