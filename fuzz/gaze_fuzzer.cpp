// The gaze text reader (parse_gaze_text, what read_gaze_file calls on a
// file's text), and the tiling of what it accepts, GoP by GoP as a trace is
// built: accepted samples must tile without undefined behaviour.
#include <algorithm>
#include <span>

#include "dtec/gaze/gaze.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  static const dtec::gaze::TilingParams tiling = dtec::gaze::tiling_params(dtec::default_config());
  dtec::fuzz::expect_only_input_errors([&] {
    const auto samples = dtec::gaze::parse_gaze_text(dtec::fuzz::as_text(data, size), "fuzz.txt");
    const std::span<const dtec::gaze::GazeSample> all(samples);
    const auto gop = static_cast<std::size_t>(tiling.frames_per_gop);
    for (std::size_t at = 0; at < all.size(); at += gop) {
      const auto counts = dtec::gaze::gop_tile_counts(all.subspan(at, std::min(gop, all.size() - at)), tiling);
      dtec::fuzz::require(counts[0] + counts[1] + counts[2] == tiling.tile_rows * tiling.tile_cols,
                          "tile counts do not sum to N");
    }
  });
  return 0;
}
