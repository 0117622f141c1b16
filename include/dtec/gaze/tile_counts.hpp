#pragma once
/// N_{k,1}, N_{k,2}, N_{k,3}: tiles of one user's FoV at each attention level
/// in one slot; they sum to N = I·J. Shared by gaze (which produces them) and
/// model (which consumes them), so that model needs nothing else of gaze.
#include <array>
#include <cstdint>

namespace dtec::gaze {
using TileCounts = std::array<std::uint16_t, 3>;
}  // namespace dtec::gaze
