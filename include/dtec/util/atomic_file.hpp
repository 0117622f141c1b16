#pragma once
/// Atomic file output: write to a temporary file in the same directory,
/// fsync it, rename it over the target, fsync the directory. A reader never
/// sees a half-written file, even after SIGKILL or power loss.
#include <filesystem>
#include <string_view>

namespace dtec {

/// Writes `contents` to `path` atomically. Throws InputError if the
/// directory is not writable (names the path).
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

/// Reads a whole file. Throws InputError naming the file if it is missing,
/// a directory or unreadable.
std::string read_file(const std::filesystem::path& path);

}  // namespace dtec
