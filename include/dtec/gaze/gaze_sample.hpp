#pragma once
/// One gaze sample and the Xu et al. (CVPR 2018) text format that holds the
/// samples of one (viewer, video) (rules in docs/gaze.md).
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

namespace dtec::gaze {

/// One line of a gaze file. Directions are fractions 0..1 of the
/// equirectangular panorama (x = longitude, y = latitude, origin bottom-left).
struct GazeSample {
  std::int64_t frame = 0;  ///< column 1
  double head_x = 0.5;     ///< column 3
  double head_y = 0.5;     ///< column 4
  double gaze_x = 0.5;     ///< column 6
  double gaze_y = 0.5;     ///< column 7
};

/// Reads one gaze file (rules in docs/gaze.md). Other columns are ignored;
/// only trailing empty lines are skipped. A malformed line throws
/// InputError "FILE:LINE: what was expected, got what"; a missing, empty or
/// directory path throws InputError naming the file.
std::vector<GazeSample> read_gaze_file(const std::filesystem::path& path);

/// Same, from text already in memory; `name` is used in messages.
std::vector<GazeSample> parse_gaze_text(std::string_view text, std::string_view name);

/// Writes one gaze file in the same format, atomically: 8 columns
/// (timestamp = frame / frame_rate_hz in s, frame, 0, head x, head y, 0,
/// gaze x, gaze y), doubles in shortest round-trip form so that reading the
/// file back gives the same samples bit for bit.
void write_gaze_file(const std::filesystem::path& path, std::span<const GazeSample> samples,
                     double frame_rate_hz = 30.0);

}  // namespace dtec::gaze
