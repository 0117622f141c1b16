#pragma once
// Internal to the gaze module: a file reduced to its per-frame gaze tiles,
// what trace assembly keeps of each file it draws.
#include <cstdint>
#include <span>
#include <vector>

#include "dtec/gaze/gaze_sample.hpp"
#include "dtec/gaze/tiling_params.hpp"

namespace dtec::gaze {

/// Gaze tiles of consecutive frames (gaze_tile of each sample).
std::vector<std::uint16_t> frame_tiles(std::span<const GazeSample> frames, const TilingParams& p);

}  // namespace dtec::gaze
