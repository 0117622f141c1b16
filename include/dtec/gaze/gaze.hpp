#pragma once
/// Gaze data → attention levels (docs/gaze.md): the Xu et al. (CVPR 2018)
/// text format, a synthetic generator writing that format, long-trace
/// assembly by random concatenation, tiling to N_{k,a} per GoP, and a binary
/// cache of the result. Knows nothing of the network model or of RL.
#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/gaze/tile_counts.hpp"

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

/// One (viewer, video) file of a data set.
struct GazeFileRef {
  std::string viewer;  ///< e.g. "p001"
  std::string video;   ///< file stem
  std::filesystem::path path;
};

/// Lists the files of a data set: `dir/Gaze_txt_files/pNNN/*.txt` or
/// `dir/pNNN/*.txt`, sorted (so assembly is deterministic). Throws
/// InputError if the folder is missing or holds no gaze file.
std::vector<GazeFileRef> list_dataset(const std::filesystem::path& dir);

/// Synthetic viewing behaviour of one (viewer, video): fixations, saccades
/// and smooth pursuit, with behaviour parameters that change between videos
/// and a personal bias per viewer (model in docs/gaze.md). `viewer` and
/// `video` are 1-based (viewer 1 is folder p001). Deterministic in
/// (seed, viewer, video).
std::vector<GazeSample> synthesize_video(const GazeConfig& config, std::uint64_t seed, int viewer,
                                         int video);

/// Writes `viewers` × `videos` synthetic files under `dir/Gaze_txt_files/`:
/// `pNNN/vNNN.txt`, zero-padded to at least 3 digits (wider when the count
/// needs it) so that list_dataset's order is (viewer, video) order.
void write_synthetic_dataset(const std::filesystem::path& dir, const GazeConfig& config,
                             int viewers, int videos, std::uint64_t seed);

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

/// Heatmap over one GoP: per frame, the gaze tile is level 3 and tiles
/// within the neighbourhood level 2; a tile's level is its highest over the
/// frames. Returns the count of tiles at each level.
TileCounts gop_tile_counts(std::span<const GazeSample> frames, const TilingParams& p);

/// N_{k,a} for every slot and user of a run.
struct AttentionTrace {
  int users = 0;
  int slots = 0;
  TilingParams tiling;
  std::vector<TileCounts> counts;  ///< [slot * users + user]
  const TileCounts& at(int slot, int user) const {
    return counts[static_cast<std::size_t>(slot) * users + user];
  }
};

/// Long traces from a data set: per user (0..K−1 in order, one
/// kGazeAssembly stream of `seed`), files chosen uniformly at random (with
/// replacement) and concatenated until `slots` GoPs of F frames are filled;
/// a GoP may span two files, the rest of the last file is dropped. Each file
/// is parsed at most once.
AttentionTrace build_trace(std::span<const GazeFileRef> files, const TilingParams& p, int users,
                           int slots, std::uint64_t seed);

/// The same from the in-memory synthetic data set of `config.gaze`
/// (synthetic_viewers × synthetic_videos, synthesised with `data_seed`):
/// identical to write_synthetic_dataset + list_dataset + build_trace, but
/// only the videos drawn are synthesised (each once).
AttentionTrace build_synthetic_trace(const Config& config, int users, int slots,
                                     std::uint64_t data_seed, std::uint64_t assembly_seed);

/// Binary cache (versioned, checksummed), written atomically.
void save_trace(const std::filesystem::path& path, const AttentionTrace& trace);
/// Throws InputError naming the file for a missing, truncated, corrupt or
/// foreign file.
AttentionTrace load_trace(const std::filesystem::path& path);
/// Same, from the file's bytes already in memory; `name` is used in messages.
AttentionTrace parse_trace(std::string_view bytes, std::string_view name);

}  // namespace dtec::gaze
