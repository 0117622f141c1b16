#pragma once
/// The synthetic gaze generator: viewing behaviour drawn from the ranges of
/// GazeConfig, written in the Xu et al. format (model in docs/gaze.md).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/gaze/gaze_sample.hpp"

namespace dtec::gaze {

/// Synthetic viewing behaviour of one (viewer, video): fixations, saccades
/// and smooth pursuit, with behaviour parameters that change between videos
/// and a personal bias per viewer (model in docs/gaze.md). `viewer` and
/// `video` are 1-based (viewer 1 is folder p001). Deterministic in
/// (seed, viewer, video).
std::vector<GazeSample> synthesize_video(const GazeConfig& config, std::uint64_t seed, int viewer,
                                         int video);

/// Writes `viewers` × `videos` synthetic files under `dir/Gaze_txt_files/`:
/// `pNNN/vNNN.txt`, zero-padded to at least 3 digits (wider when the count
/// needs it) so that list_dataset's order is (viewer, video) order.
void write_synthetic_dataset(const std::filesystem::path& dir, const GazeConfig& config,
                             int viewers, int videos, std::uint64_t seed);

}  // namespace dtec::gaze
