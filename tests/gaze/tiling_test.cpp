// Gaze → tile and the GoP heatmap, against hand-computed expectations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "../support/allocation_counter.hpp"
#include "dtec/config/config.hpp"
#include "dtec/gaze/gaze_sample.hpp"
#include "dtec/gaze/tile_counter.hpp"
#include "dtec/gaze/tiling_params.hpp"
#include "dtec/util/error.hpp"
#include "dtec/util/rng.hpp"
#include "gaze_test_util.hpp"

namespace dtec::gaze {
namespace {

using test::in_tile;

GazeSample sample(double head_x, double head_y, double gaze_x, double gaze_y) {
  GazeSample s;
  s.head_x = head_x;
  s.head_y = head_y;
  s.gaze_x = gaze_x;
  s.gaze_y = gaze_y;
  return s;
}

TilingParams chebyshev(int radius = 1) {
  TilingParams p;
  p.neighbourhood_radius = radius;
  return p;
}

TilingParams manhattan(int radius = 1) {
  TilingParams p = chebyshev(radius);
  p.manhattan = true;
  return p;
}

// Default tiling: 4×4 tiles of 25°×25° over a 100°×100° FoV; col =
// floor((dlon + 50)/25), row = floor((50 − dlat)/25).
TEST(GazeTile, GazeAtHeadIsTheTileRightOfAndBelowTheCentre) {
  // dlon = dlat = 0 → col = row = floor(50/25) = 2 → 2·4 + 2.
  EXPECT_EQ(gaze_tile(sample(0.5, 0.5, 0.5, 0.5), {}), 10);
  EXPECT_EQ(gaze_tile(sample(0.3, 0.6, 0.3, 0.6), {}), 10);
}

TEST(GazeTile, OffsetsInsideTheFov) {
  // dlon = −10° → col floor(40/25) = 1; dlat = +30° → row floor(20/25) = 0.
  EXPECT_EQ(gaze_tile(sample(0.5, 0.5, 0.5 - 10.0 / 360, 0.5 + 30.0 / 180), {}), 1);
  // dlon = +30° → col 3; dlat = −30° → row floor(80/25) = 3.
  EXPECT_EQ(gaze_tile(sample(0.5, 0.5, 0.5 + 30.0 / 360, 0.5 - 30.0 / 180), {}), 15);
}

TEST(GazeTile, OutsideTheFovIsClampedToTheBorder) {
  // 60° right of the head: (60 + 50)/25 = 4.4 → clamped to column 3.
  EXPECT_EQ(gaze_tile(sample(0.5, 0.5, 0.5 + 60.0 / 360, 0.5), {}), 11);
  // 170° left: column 0.
  EXPECT_EQ(gaze_tile(sample(0.5, 0.5, 0.5 - 170.0 / 360, 0.5), {}), 8);
  // Gaze at the south pole with the head on the equator: dlat = −90° → row 3.
  EXPECT_EQ(gaze_tile(sample(0.5, 0.5, 0.5, 0.0), {}), 14);
  // And the north pole: row 0.
  EXPECT_EQ(gaze_tile(sample(0.5, 0.5, 0.5, 1.0), {}), 2);
}

TEST(GazeTile, LongitudeWrapsAcrossZero) {
  // Head at 7.2°, gaze at 352.8°: 14.4° to the left, not 345.6° to the
  // right → col floor(35.6/25) = 1; dlat = −20° → row floor(70/25) = 2.
  EXPECT_EQ(gaze_tile(sample(0.02, 0.5, 0.98, 0.5 - 20.0 / 180), {}), 9);
  // Head at 352.8°, gaze at 3.6°: 10.8° to the right → col floor(60.8/25) = 2.
  EXPECT_EQ(gaze_tile(sample(0.98, 0.5, 0.01, 0.5), {}), 10);
  // Exactly opposite (180°) is taken as +180 → clamped right.
  EXPECT_EQ(gaze_tile(sample(0.0, 0.5, 0.5, 0.5), {}), 11);
}

TEST(GazeTile, OtherGridAndFov) {
  TilingParams p;
  p.tile_rows = 3;
  p.tile_cols = 6;
  p.fov_lon_deg = 120;  // 20° columns
  p.fov_lat_deg = 90;   // 30° rows
  // dlon = −45° → col floor(15/20) = 0; dlat = +20° → row floor(25/30) = 0.
  EXPECT_EQ(gaze_tile(sample(0.5, 0.5, 0.5 - 45.0 / 360, 0.5 + 20.0 / 180), p), 0);
  // dlon = +35° → col floor(95/20) = 4; dlat = −10° → row floor(55/30) = 1.
  EXPECT_EQ(gaze_tile(sample(0.5, 0.5, 0.5 + 35.0 / 360, 0.5 - 10.0 / 180), p), 1 * 6 + 4);
}

TEST(GazeTile, InTileHelperLandsWhereItSays) {
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) EXPECT_EQ(gaze_tile(in_tile(r, c), {}), r * 4 + c);
  }
}

std::vector<GazeSample> gop(std::initializer_list<std::pair<int, int>> tiles, int repeat = 1) {
  std::vector<GazeSample> f;
  for (const auto& [r, c] : tiles) {
    for (int i = 0; i < repeat; ++i) f.push_back(in_tile(r, c));
  }
  return f;
}

TileCounts tc(int n1, int n2, int n3) {
  return {static_cast<std::uint16_t>(n1), static_cast<std::uint16_t>(n2),
          static_cast<std::uint16_t>(n3)};
}

TEST(GopTileCounts, ChebyshevRadiusOne) {
  // Corner: 3 neighbours; edge: 5; interior: 8.
  EXPECT_EQ(gop_tile_counts(gop({{0, 0}}, 16), chebyshev()), tc(12, 3, 1));
  EXPECT_EQ(gop_tile_counts(gop({{0, 1}}, 16), chebyshev()), tc(10, 5, 1));
  EXPECT_EQ(gop_tile_counts(gop({{3, 2}}, 16), chebyshev()), tc(10, 5, 1));
  EXPECT_EQ(gop_tile_counts(gop({{1, 1}}, 16), chebyshev()), tc(7, 8, 1));
  EXPECT_EQ(gop_tile_counts(gop({{3, 3}}, 16), chebyshev()), tc(12, 3, 1));
}

TEST(GopTileCounts, ManhattanRadiusOne) {
  EXPECT_EQ(gop_tile_counts(gop({{0, 0}}, 16), manhattan()), tc(13, 2, 1));
  EXPECT_EQ(gop_tile_counts(gop({{0, 1}}, 16), manhattan()), tc(12, 3, 1));
  EXPECT_EQ(gop_tile_counts(gop({{2, 1}}, 16), manhattan()), tc(11, 4, 1));
}

TEST(GopTileCounts, MovingGazeTakesTheUnion) {
  // (1,1) then (1,2): 3×3 blocks over rows 0–2, cols 0–2 and 1–3 → 12
  // tiles, 2 of them level 3.
  EXPECT_EQ(gop_tile_counts(gop({{1, 1}, {1, 2}}, 8), chebyshev()), tc(4, 10, 2));
  // Manhattan: plus shapes {(0,1),(1,0),(1,1),(1,2),(2,1)} ∪
  // {(0,2),(1,1),(1,2),(1,3),(2,2)} → 8 tiles.
  EXPECT_EQ(gop_tile_counts(gop({{1, 1}, {1, 2}}, 8), manhattan()), tc(8, 6, 2));
  // Opposite corners: {0,1,4,5} ∪ {10,11,14,15}.
  EXPECT_EQ(gop_tile_counts(gop({{0, 0}, {3, 3}}, 8), chebyshev()), tc(8, 6, 2));
  // A gaze tile of one frame stays level 3 even when it is another frame's
  // neighbour: (1,1), (1,2), (1,1) again.
  EXPECT_EQ(gop_tile_counts(gop({{1, 1}, {1, 2}, {1, 1}}, 5), chebyshev()), tc(4, 10, 2));
  // (1,1), (2,2), (1,2): rows 0–2 × cols 0–3 plus (3,1), (3,2), (3,3); only
  // (3,0) stays level 1.
  EXPECT_EQ(gop_tile_counts(gop({{1, 1}, {2, 2}, {1, 2}}, 5), chebyshev()), tc(1, 12, 3));
}

TEST(GopTileCounts, OtherRadii) {
  // Radius 0: only the gaze tile.
  EXPECT_EQ(gop_tile_counts(gop({{1, 1}}, 16), chebyshev(0)), tc(15, 0, 1));
  // Chebyshev radius 2 from edge tile (0,1): rows 0–2 × cols 0–3 = 12 tiles,
  // Table III's (4, 11, 1).
  EXPECT_EQ(gop_tile_counts(gop({{0, 1}}, 16), chebyshev(2)), tc(4, 11, 1));
  // From (1,1) it covers the grid: (0, 15, 1).
  EXPECT_EQ(gop_tile_counts(gop({{1, 1}}, 16), chebyshev(2)), tc(0, 15, 1));
  // Manhattan radius 2 from (1,1): 3 + 4 + 3 + 1 = 11 tiles.
  EXPECT_EQ(gop_tile_counts(gop({{1, 1}}, 16), manhattan(2)), tc(5, 10, 1));
}

TEST(GopTileCounts, EmptyGopIsAllLevelOne) {
  EXPECT_EQ(gop_tile_counts({}, chebyshev()), tc(16, 0, 0));
}

TEST(GopTileCounts, LargeGridsBeyondOneWord) {
  for (const int n : {8, 9, 12}) {  // 64 tiles (one word), 81 and 144 (general path)
    TilingParams p = chebyshev();
    p.tile_rows = p.tile_cols = n;
    const auto total = static_cast<std::uint16_t>(n * n);
    std::vector<GazeSample> f(4, in_tile(4, 4, p));
    EXPECT_EQ(gop_tile_counts(f, p), tc(total - 9, 8, 1)) << n;
    f.assign(4, in_tile(n - 1, 0, p));
    EXPECT_EQ(gop_tile_counts(f, p), tc(total - 4, 3, 1)) << n;
    f.push_back(in_tile(n - 1, 1, p));  // (n-1, 0) ∪ (n-1, 1): rows n-2..n-1 × cols 0..2
    EXPECT_EQ(gop_tile_counts(f, p), tc(total - 6, 4, 2)) << n;
    p.manhattan = true;
    p.neighbourhood_radius = 3;
    f.assign(2, in_tile(4, 4, p));
    // Diamond of radius 3 around (4,4): 2·3² + 2·3 + 1 = 25 tiles, all
    // inside an 8×8 grid or larger.
    EXPECT_EQ(gop_tile_counts(f, p), tc(total - 25, 24, 1)) << n;
  }
}

/// Straightforward reference: one level per tile, every frame marks its
/// whole neighbourhood.
TileCounts reference_counts(std::span<const GazeSample> frames, const TilingParams& p) {
  std::vector<int> level(static_cast<std::size_t>(p.tile_rows * p.tile_cols), 1);
  for (const auto& s : frames) {
    const int t = gaze_tile(s, p);
    const int r = t / p.tile_cols, c = t % p.tile_cols;
    for (int rr = 0; rr < p.tile_rows; ++rr) {
      for (int cc = 0; cc < p.tile_cols; ++cc) {
        const int dr = std::abs(rr - r), dc = std::abs(cc - c);
        const int d = p.manhattan ? dr + dc : std::max(dr, dc);
        int& l = level[static_cast<std::size_t>(rr * p.tile_cols + cc)];
        if (d == 0)
          l = 3;
        else if (d <= p.neighbourhood_radius)
          l = std::max(l, 2);
      }
    }
  }
  TileCounts out{0, 0, 0};
  for (const int l : level) ++out[static_cast<std::size_t>(l - 1)];
  return out;
}

TEST(GopTileCounts, SumIsNAndMatchesReferenceOnRandomInput) {
  Rng rng(12345, 0);
  for (int trial = 0; trial < 3000; ++trial) {
    TilingParams p;
    p.tile_rows = 1 + static_cast<int>(rng.uniform_index(12));
    p.tile_cols = 1 + static_cast<int>(rng.uniform_index(12));
    p.frames_per_gop = 1 + static_cast<int>(rng.uniform_index(40));
    p.fov_lon_deg = rng.uniform(30, 360);
    p.fov_lat_deg = rng.uniform(30, 180);
    p.manhattan = rng.bernoulli(0.5);
    p.neighbourhood_radius = static_cast<int>(rng.uniform_index(4));
    std::vector<GazeSample> frames(static_cast<std::size_t>(p.frames_per_gop));
    const double spread = rng.uniform(0.01, 0.5);
    const double hx = rng.uniform01(), hy = rng.uniform01();
    for (auto& s : frames) {
      s.head_x = hx;
      s.head_y = hy;
      s.gaze_x = std::clamp(hx + spread * (rng.uniform01() - 0.5), 0.0, 1.0);
      s.gaze_y = std::clamp(hy + spread * (rng.uniform01() - 0.5), 0.0, 1.0);
    }
    const TileCounts got = gop_tile_counts(frames, p);
    ASSERT_EQ(got[0] + got[1] + got[2], p.tile_rows * p.tile_cols) << trial;
    ASSERT_GE(got[2], 1) << trial;
    ASSERT_LE(got[2], std::min(p.frames_per_gop, p.tile_rows * p.tile_cols)) << trial;
    ASSERT_EQ(got, reference_counts(frames, p)) << trial;
  }
}

// A caller's counter, reused over many GoPs, gives what a fresh one gives
// (each count starts from a reset) and allocates nothing per GoP.
TEST(GopTileCounts, CallersCounterIsReusedWithoutAllocating) {
  for (const int n : {4, 12}) {  // one-word tile sets and the general path
    TilingParams p = chebyshev(2);
    p.tile_rows = p.tile_cols = n;
    Rng rng(99, 0);
    std::vector<std::vector<GazeSample>> gops(50, std::vector<GazeSample>(16));
    for (auto& frames : gops) {
      for (auto& s : frames) {
        s.gaze_x = rng.uniform(0.4, 0.6);
        s.gaze_y = rng.uniform(0.4, 0.6);
      }
    }
    TileCounter counter(p);
    std::vector<TileCounts> got(gops.size());
    {
      dtec::test::CountAllocations allocations;
      for (std::size_t g = 0; g < gops.size(); ++g) got[g] = gop_tile_counts(gops[g], counter);
      EXPECT_EQ(allocations.count(), 0) << n;
    }
    for (std::size_t g = 0; g < gops.size(); ++g) {
      EXPECT_EQ(got[g], gop_tile_counts(gops[g], p)) << n << " GoP " << g;
      EXPECT_EQ(got[g], reference_counts(gops[g], p)) << n << " GoP " << g;
    }
  }
}

TEST(Tiling, ParamsFromConfig) {
  Config c = default_config();
  c.system.tile_rows = 3;
  c.system.tile_cols = 5;
  c.system.frames_per_gop = 8;
  c.gaze.fov_lon_deg = 90;
  c.gaze.fov_lat_deg = 80;
  c.gaze.neighbourhood = Neighbourhood::kManhattan;
  c.gaze.neighbourhood_radius = 2;
  const TilingParams p = tiling_params(c);
  EXPECT_EQ(p.tile_rows, 3);
  EXPECT_EQ(p.tile_cols, 5);
  EXPECT_EQ(p.frames_per_gop, 8);
  EXPECT_EQ(p.fov_lon_deg, 90);
  EXPECT_EQ(p.fov_lat_deg, 80);
  EXPECT_TRUE(p.manhattan);
  EXPECT_EQ(p.neighbourhood_radius, 2);
  EXPECT_EQ(tiling_params(default_config()), TilingParams{});
}

TEST(Tiling, InvalidParamsAreRejected) {
  TilingParams p;
  p.tile_rows = 0;
  EXPECT_THROW(validate_tiling(p), InputError);
  p = {};
  p.frames_per_gop = 0;
  EXPECT_THROW(validate_tiling(p), InputError);
  p = {};
  p.fov_lon_deg = 0;
  EXPECT_THROW(validate_tiling(p), InputError);
  p = {};
  p.neighbourhood_radius = -1;
  EXPECT_THROW(gop_tile_counts({}, p), InputError);
  p = {};
  p.tile_rows = p.tile_cols = 300;  // 90000 tiles do not fit 16-bit counts
  EXPECT_THROW(validate_tiling(p), InputError);
}

}  // namespace
}  // namespace dtec::gaze
