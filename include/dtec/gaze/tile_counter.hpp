#pragma once
/// The heatmap of one GoP: gaze tiles of its frames → N_1, N_2, N_3.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "dtec/gaze/gaze_sample.hpp"
#include "dtec/gaze/tile_counts.hpp"
#include "dtec/gaze/tiling_params.hpp"

namespace dtec::gaze {

/// Accumulates the heatmap of one GoP from per-frame gaze tile indices: per
/// frame the gaze tile is level 3 and tiles within the neighbourhood level 2;
/// a tile keeps its highest level over the frames. The explicit workspace of
/// a caller that counts many GoPs: it allocates only in the constructor (for
/// N ≤ 64 a tile set is one 64-bit word and every tile's neighbourhood mask
/// is precomputed; larger grids keep one level byte per tile).
class TileCounter {
public:
  /// A counter for tiling `p`; throws InputError unless validate_tiling(p)
  /// accepts it.
  explicit TileCounter(const TilingParams& p);

  /// Starts a new GoP.
  void reset();
  /// Adds the frames whose gaze tiles are tiles[0..n).
  void add(const std::uint16_t* tiles, std::size_t n);
  /// Adds one frame.
  void add(std::uint16_t tile) { add(&tile, 1); }
  /// N_1, N_2, N_3 of the frames added since reset().
  TileCounts counts() const;

  /// The tiling counted.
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

/// N_1, N_2, N_3 of one GoP (the gaze tile of each frame under
/// counter.params(), counted from a reset counter): no allocation.
TileCounts gop_tile_counts(std::span<const GazeSample> frames, TileCounter& counter);

/// The same with a counter of its own for `p` (allocates it per call: a
/// caller counting many GoPs keeps a TileCounter).
TileCounts gop_tile_counts(std::span<const GazeSample> frames, const TilingParams& p);

}  // namespace dtec::gaze
