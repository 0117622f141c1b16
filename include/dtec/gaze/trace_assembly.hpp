#pragma once
/// Long attention traces assembled from a data set by random concatenation
/// of its files (docs/gaze.md, "Long traces").
#include <cstdint>
#include <span>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/gaze/attention_trace.hpp"
#include "dtec/gaze/gaze_file_ref.hpp"
#include "dtec/gaze/gaze_sample.hpp"
#include "dtec/gaze/tiling_params.hpp"

namespace dtec::gaze {

/// The gaze samples an AttentionTrace was tiled from: the F frames of every
/// (slot, user) GoP, what a headset would send instead of its counts.
struct GazeTrace {
  int users = 0;           ///< K
  int slots = 0;           ///< GoPs per user
  int frames_per_gop = 0;  ///< F
  std::vector<GazeSample> samples;  ///< [(slot * users + user) * F + frame]
  /// The F samples of `user`'s GoP in `slot`.
  std::span<const GazeSample> at(int slot, int user) const {
    const auto f = static_cast<std::size_t>(frames_per_gop);
    return {samples.data() + (static_cast<std::size_t>(slot) * users + user) * f, f};
  }
};

/// Long traces from a data set: per user (0..K−1 in order, one
/// kGazeAssembly stream of `seed`), files chosen uniformly at random (with
/// replacement) and concatenated until `slots` GoPs of F frames are filled;
/// a GoP may span two files, the rest of the last file is dropped. Each file
/// is parsed at most once. With `samples`, also the samples each GoP was
/// tiled from (F × 40 bytes per GoP).
AttentionTrace build_trace(std::span<const GazeFileRef> files, const TilingParams& p, int users,
                           int slots, std::uint64_t seed, GazeTrace* samples = nullptr);

/// The same from the in-memory synthetic data set of `config.gaze`
/// (synthetic_viewers × synthetic_videos, synthesised with `data_seed`):
/// identical to write_synthetic_dataset + list_dataset + build_trace, but
/// only the videos drawn are synthesised (each once).
AttentionTrace build_synthetic_trace(const Config& config, int users, int slots,
                                     std::uint64_t data_seed, std::uint64_t assembly_seed,
                                     GazeTrace* samples = nullptr);

}  // namespace dtec::gaze
