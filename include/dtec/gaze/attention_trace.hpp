#pragma once
/// N_{k,a} of every slot and user of a run: what the gaze module hands on.
#include <cstddef>
#include <vector>

#include "dtec/gaze/tile_counts.hpp"
#include "dtec/gaze/tiling_params.hpp"

namespace dtec::gaze {

/// N_{k,a} for every slot and user of a run.
struct AttentionTrace {
  int users = 0;                   ///< K
  int slots = 0;                   ///< GoPs per user
  TilingParams tiling;             ///< what the counts were made with
  std::vector<TileCounts> counts;  ///< [slot * users + user]
  /// N_{k,·} of `user` in `slot`.
  const TileCounts& at(int slot, int user) const {
    return counts[static_cast<std::size_t>(slot) * users + user];
  }
};

}  // namespace dtec::gaze
