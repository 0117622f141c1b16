#pragma once
/// The tiling of the FoV: I × J tiles, F frames per GoP, the FoV and the
/// neighbourhood of the gaze tile (docs/gaze.md, "Tiling").
#include "dtec/config/config.hpp"
#include "dtec/gaze/gaze_sample.hpp"

namespace dtec::gaze {

/// What turns gaze into tiles; stored in a cache so that a run can check the
/// cache matches its configuration.
struct TilingParams {
  int tile_rows = 4;          ///< I
  int tile_cols = 4;          ///< J
  int frames_per_gop = 16;    ///< F
  double fov_lon_deg = 100;
  double fov_lat_deg = 100;
  bool manhattan = false;     ///< neighbourhood metric (false: Chebyshev)
  int neighbourhood_radius = 1;
  bool operator==(const TilingParams&) const = default;
};

/// The tiling of a run: I, J, F from `config.system`, FoV and neighbourhood
/// from `config.gaze`. Throws InputError for an unknown neighbourhood.
TilingParams tiling_params(const Config& config);

/// Throws InputError unless the tiling is usable (I, J, F ≥ 1, I·J ≤ 65535,
/// FoV in (0°, 360°] × (0°, 180°], radius ≥ 0).
void validate_tiling(const TilingParams& p);

/// Index (row·J + col) of the FoV tile holding the gaze point; the FoV is
/// centred on the head direction, longitude wraps, gaze outside the FoV is
/// clamped to the border tile.
int gaze_tile(const GazeSample& s, const TilingParams& p);

}  // namespace dtec::gaze
