#pragma once
// Internal to the gaze module: the GoP heatmap rule in one place, shared by
// gop_tile_counts and trace assembly.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dtec/gaze/gaze.hpp"

namespace dtec::gaze {

/// Accumulates the heatmap of one GoP from per-frame gaze tile indices.
/// Allocates only in the constructor: for N ≤ 64 a tile set is one 64-bit
/// word and every tile's neighbourhood mask is precomputed; larger grids
/// keep one level byte per tile.
class TileCounter {
public:
  explicit TileCounter(const TilingParams& p);

  /// Starts a new GoP.
  void reset();
  /// Adds the frames whose gaze tiles are tiles[0..n).
  void add(const std::uint16_t* tiles, std::size_t n);
  /// Adds one frame.
  void add(std::uint16_t tile) { add(&tile, 1); }
  /// N_1, N_2, N_3 of the frames added since reset().
  TileCounts counts() const;

  const TilingParams& params() const { return p_; }

private:
  void mark_large(int tile);

  TilingParams p_;
  int n_ = 0;
  bool small_ = true;
  std::vector<std::uint64_t> neighbours_;  // small: mask of tiles within the radius
  std::uint64_t level3_ = 0, level2_ = 0;  // small: tile sets
  std::vector<std::uint8_t> level_;        // large: level per tile (0: untouched)
  int last_ = -1;                          // last tile added; repeats change nothing
};

/// Gaze tiles of consecutive frames (gaze_tile of each sample).
std::vector<std::uint16_t> frame_tiles(std::span<const GazeSample> frames, const TilingParams& p);

}  // namespace dtec::gaze
