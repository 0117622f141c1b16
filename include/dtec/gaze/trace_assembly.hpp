#pragma once
/// Long attention traces assembled from a data set by random concatenation
/// of its files (docs/gaze.md, "Long traces").
#include <cstdint>
#include <span>

#include "dtec/config/config.hpp"
#include "dtec/gaze/attention_trace.hpp"
#include "dtec/gaze/gaze_file_ref.hpp"
#include "dtec/gaze/tiling_params.hpp"

namespace dtec::gaze {

/// Long traces from a data set: per user (0..K−1 in order, one
/// kGazeAssembly stream of `seed`), files chosen uniformly at random (with
/// replacement) and concatenated until `slots` GoPs of F frames are filled;
/// a GoP may span two files, the rest of the last file is dropped. Each file
/// is parsed at most once.
AttentionTrace build_trace(std::span<const GazeFileRef> files, const TilingParams& p, int users,
                           int slots, std::uint64_t seed);

/// The same from the in-memory synthetic data set of `config.gaze`
/// (synthetic_viewers × synthetic_videos, synthesised with `data_seed`):
/// identical to write_synthetic_dataset + list_dataset + build_trace, but
/// only the videos drawn are synthesised (each once).
AttentionTrace build_synthetic_trace(const Config& config, int users, int slots,
                                     std::uint64_t data_seed, std::uint64_t assembly_seed);

}  // namespace dtec::gaze
