// Gaze → FoV tile → attention levels of a GoP (docs/gaze.md, "Tiling").
#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include "dtec/gaze/tile_counter.hpp"
#include "dtec/gaze/tiling_params.hpp"
#include "dtec/util/error.hpp"
#include "frame_tiles.hpp"

namespace dtec::gaze {
namespace {

/// floor(x) clamped to [0, n): gaze outside the FoV goes to the border tile.
/// Written so that NaN maps to 0 instead of an undefined conversion.
int clamp_index(double x, int n) {
  if (!(x >= 0.0)) return 0;
  if (x >= static_cast<double>(n)) return n - 1;
  return static_cast<int>(x);
}

/// Bits [first, first + len) of a 64-bit word.
std::uint64_t bit_range(int first, int len) {
  const std::uint64_t ones = len >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << len) - 1;
  return ones << first;
}

/// Calls f(row, first_col, last_col) for each row of the neighbourhood of
/// tile (r, c), clipped to the grid: the one place the metric is defined.
template <class F>
void for_each_neighbour_run(const TilingParams& p, int r, int c, F&& f) {
  const int radius = p.neighbourhood_radius;
  const int r0 = std::max(0, r - radius);
  const int r1 = std::min(p.tile_rows - 1, r + radius);
  for (int rr = r0; rr <= r1; ++rr) {
    // Column half-width in this row: Chebyshev is a square, Manhattan a diamond.
    const int w = p.manhattan ? radius - std::abs(rr - r) : radius;
    f(rr, std::max(0, c - w), std::min(p.tile_cols - 1, c + w));
  }
}

}  // namespace

void validate_tiling(const TilingParams& p) {
  auto bad = [](const std::string& what) { throw InputError("tiling: " + what); };
  if (p.tile_rows < 1) bad("tile_rows (I) must be >= 1, got " + std::to_string(p.tile_rows));
  if (p.tile_cols < 1) bad("tile_cols (J) must be >= 1, got " + std::to_string(p.tile_cols));
  if (static_cast<long long>(p.tile_rows) * p.tile_cols > 65535) {
    bad("I*J must be <= 65535 (tile counts are 16-bit), got " + std::to_string(p.tile_rows) + "*" +
        std::to_string(p.tile_cols));
  }
  if (p.frames_per_gop < 1) {
    bad("frames_per_gop (F) must be >= 1, got " + std::to_string(p.frames_per_gop));
  }
  if (!(p.fov_lon_deg > 0 && p.fov_lon_deg <= 360)) {
    bad("fov_lon_deg must be in (0, 360], got " + std::to_string(p.fov_lon_deg));
  }
  if (!(p.fov_lat_deg > 0 && p.fov_lat_deg <= 180)) {
    bad("fov_lat_deg must be in (0, 180], got " + std::to_string(p.fov_lat_deg));
  }
  if (p.neighbourhood_radius < 0) {
    bad("neighbourhood_radius must be >= 0, got " + std::to_string(p.neighbourhood_radius));
  }
}

TilingParams tiling_params(const Config& config) {
  TilingParams p;
  p.tile_rows = config.system.tile_rows;
  p.tile_cols = config.system.tile_cols;
  p.frames_per_gop = config.system.frames_per_gop;
  p.fov_lon_deg = config.gaze.fov_lon_deg;
  p.fov_lat_deg = config.gaze.fov_lat_deg;
  p.manhattan = config.gaze.neighbourhood == Neighbourhood::kManhattan;
  p.neighbourhood_radius = config.gaze.neighbourhood_radius;
  validate_tiling(p);
  return p;
}

int gaze_tile(const GazeSample& s, const TilingParams& p) {
  double dlon = (s.gaze_x - s.head_x) * 360.0;  // ∈ [-360, 360] for valid samples
  if (dlon > 180.0 || dlon <= -180.0) {
    dlon = std::remainder(dlon, 360.0);
    if (dlon <= -180.0) dlon += 360.0;
  }
  const double dlat = (s.gaze_y - s.head_y) * 180.0;  // up is positive
  const int col =
      clamp_index((dlon + 0.5 * p.fov_lon_deg) / p.fov_lon_deg * p.tile_cols, p.tile_cols);
  const int row =
      clamp_index((0.5 * p.fov_lat_deg - dlat) / p.fov_lat_deg * p.tile_rows, p.tile_rows);
  return row * p.tile_cols + col;
}

std::vector<std::uint16_t> frame_tiles(std::span<const GazeSample> frames, const TilingParams& p) {
  std::vector<std::uint16_t> tiles(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    tiles[i] = static_cast<std::uint16_t>(gaze_tile(frames[i], p));
  }
  return tiles;
}

TileCounter::TileCounter(const TilingParams& p) : p_(p) {
  validate_tiling(p);
  n_ = p.tile_rows * p.tile_cols;
  small_ = n_ <= 64;
  if (small_) {
    neighbours_.resize(static_cast<std::size_t>(n_));
    for (int r = 0; r < p.tile_rows; ++r) {
      for (int c = 0; c < p.tile_cols; ++c) {
        std::uint64_t m = 0;
        for_each_neighbour_run(p, r, c, [&](int row, int c0, int c1) {
          m |= bit_range(row * p.tile_cols + c0, c1 - c0 + 1);
        });
        neighbours_[static_cast<std::size_t>(r * p.tile_cols + c)] = m;
      }
    }
  } else {
    level_.assign(static_cast<std::size_t>(n_), 0);
  }
  reset();
}

void TileCounter::reset() {
  level3_ = level2_ = 0;
  if (!small_) std::fill(level_.begin(), level_.end(), std::uint8_t{0});
  last_ = -1;
}

void TileCounter::mark_large(int tile) {
  for_each_neighbour_run(
      p_, tile / p_.tile_cols, tile % p_.tile_cols, [&](int row, int c0, int c1) {
        std::uint8_t* l = level_.data() + static_cast<std::size_t>(row) * p_.tile_cols;
        for (int cc = c0; cc <= c1; ++cc) l[cc] = std::max<std::uint8_t>(l[cc], 2);
      });
  level_[static_cast<std::size_t>(tile)] = 3;
}

void TileCounter::add(const std::uint16_t* tiles, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const int t = tiles[i];
    if (t == last_) continue;  // the gaze mostly stays in its tile
    last_ = t;
    if (small_) {
      level3_ |= std::uint64_t{1} << t;
      level2_ |= neighbours_[static_cast<std::size_t>(t)];
    } else {
      mark_large(t);
    }
  }
}

TileCounts TileCounter::counts() const {
  int n3 = 0, n2 = 0;
  if (small_) {
    n3 = std::popcount(level3_);
    n2 = std::popcount(level2_ & ~level3_);
  } else {
    for (const std::uint8_t l : level_) {
      n3 += l == 3;
      n2 += l == 2;
    }
  }
  return {static_cast<std::uint16_t>(n_ - n2 - n3), static_cast<std::uint16_t>(n2),
          static_cast<std::uint16_t>(n3)};
}

TileCounts gop_tile_counts(std::span<const GazeSample> frames, TileCounter& counter) {
  const TilingParams& p = counter.params();
  counter.reset();
  for (const GazeSample& s : frames) counter.add(static_cast<std::uint16_t>(gaze_tile(s, p)));
  return counter.counts();
}

TileCounts gop_tile_counts(std::span<const GazeSample> frames, const TilingParams& p) {
  TileCounter counter(p);
  return gop_tile_counts(frames, counter);
}

}  // namespace dtec::gaze
