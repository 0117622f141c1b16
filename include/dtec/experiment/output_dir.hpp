#pragma once
/// A run's output directory, checked before any work.
#include <filesystem>

namespace dtec::experiment {

/// Checks an output directory before any work, creating nothing: it is a
/// directory, or the nearest existing parent is one that it can be created
/// in; it is writable; and unless `force` it holds no run (run.json,
/// checkpoint.bin, metrics.csv or summary.json). Throws InputError.
void check_output_dir(const std::filesystem::path& dir, bool force);

/// check_output_dir, then creates the directory.
void prepare_output_dir(const std::filesystem::path& dir, bool force);

}  // namespace dtec::experiment
