#pragma once
// Helpers shared by the gaze tests: a scratch directory (tests/support) and
// hand-placed gaze samples.
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/temp_dir.hpp"
#include "dtec/gaze/gaze_sample.hpp"
#include "dtec/gaze/tiling_params.hpp"

namespace dtec::gaze::test {

using dtec::test::TempDir;

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// A sample whose gaze lies at the centre of tile (row, col), head looking
/// at (0.5, 0.5): longitude offset (col + ½)·W/J − W/2, latitude offset
/// H/2 − (row + ½)·H/I. With the default 4×4 tiles of 100°×100° (25° each)
/// tile (1, 2) is at +12.5° longitude, +12.5° latitude.
inline GazeSample in_tile(int row, int col, const TilingParams& p = {}) {
  GazeSample s;
  s.head_x = 0.5;
  s.head_y = 0.5;
  s.gaze_x = 0.5 + ((col + 0.5) * p.fov_lon_deg / p.tile_cols - 0.5 * p.fov_lon_deg) / 360.0;
  s.gaze_y = 0.5 + (0.5 * p.fov_lat_deg - (row + 0.5) * p.fov_lat_deg / p.tile_rows) / 180.0;
  return s;
}

}  // namespace dtec::gaze::test
