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

/// Throws InputError naming `dir` (as `what`, e.g. "output directory")
/// unless a file can be created in it: probed by creating and removing one,
/// since permission bits say nothing for root or a read-only file system.
void require_writable_dir(const std::filesystem::path& dir, std::string_view what);

/// Throws InputError naming `dir` unless it is a writable directory, or it
/// does not exist yet and its nearest existing parent is a writable
/// directory (so that it can be created). Leaves nothing behind.
void require_creatable_dir(const std::filesystem::path& dir, std::string_view what);

/// Reads a whole file. Throws InputError naming the file if it is missing,
/// a directory or unreadable.
std::string read_file(const std::filesystem::path& path);

}  // namespace dtec
