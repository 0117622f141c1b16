// Long attention traces: random concatenation of (viewer, video) files per
// user, cut into GoPs, each GoP turned into N_{k,a} (docs/gaze.md).
#include <algorithm>
#include <string>

#include "dtec/gaze/gaze_sample.hpp"
#include "dtec/gaze/synthetic.hpp"
#include "dtec/gaze/tile_counter.hpp"
#include "dtec/gaze/tiling_params.hpp"
#include "dtec/gaze/trace_assembly.hpp"
#include "dtec/util/error.hpp"
#include "dtec/util/rng.hpp"
#include "frame_tiles.hpp"

namespace dtec::gaze {
namespace {

/// Files are reduced to their per-frame gaze tiles on first use and kept:
/// a file is parsed (or synthesised) at most once, and a frame costs two
/// bytes instead of a GazeSample's forty. Loaded files are never empty (the
/// reader rejects empty files, a synthetic video has at least one frame),
/// so an empty entry means "not loaded yet".
class TilePool {
public:
  explicit TilePool(std::size_t files) : tiles_(files) {}

  template <class Load>
  const std::vector<std::uint16_t>& get(std::size_t i, Load&& load) {
    if (tiles_[i].empty()) tiles_[i] = load(i);
    return tiles_[i];
  }

private:
  std::vector<std::vector<std::uint16_t>> tiles_;
};

/// The assembly both entry points share, so that the in-memory synthetic
/// path and the file path cannot drift apart. `load(i)` returns the frame
/// tiles of file i of `files`; it is called only for files drawn.
template <class Load>
AttentionTrace assemble(std::size_t files, Load&& load, const TilingParams& p, int users, int slots,
                        std::uint64_t seed) {
  validate_tiling(p);
  if (files == 0) throw InputError("gaze trace: no gaze files to assemble from");
  if (users < 1) throw InputError("gaze trace: users must be >= 1, got " + std::to_string(users));
  if (slots < 1) throw InputError("gaze trace: slots must be >= 1, got " + std::to_string(slots));
  if (static_cast<long long>(users) * slots > (1LL << 30)) {
    throw InputError("gaze trace: users x slots = " + std::to_string(users) + " x " +
                     std::to_string(slots) + " is more than 2^30 GoPs (6 GiB of counts)");
  }
  AttentionTrace trace;
  trace.users = users;
  trace.slots = slots;
  trace.tiling = p;
  trace.counts.resize(static_cast<std::size_t>(users) * static_cast<std::size_t>(slots));

  TilePool pool(files);
  TileCounter counter(p);
  Rng rng = make_rng(seed, RngStream::kGazeAssembly);
  const auto frames = static_cast<std::size_t>(p.frames_per_gop);
  for (int u = 0; u < users; ++u) {
    const std::vector<std::uint16_t>* file = nullptr;
    std::size_t next = 0;  // next frame of *file
    for (int t = 0; t < slots; ++t) {
      counter.reset();
      std::size_t need = frames;
      while (need > 0) {
        if (file == nullptr || next == file->size()) {
          file = &pool.get(rng.uniform_index(files), load);
          next = 0;
        }
        const std::size_t take = std::min(need, file->size() - next);
        counter.add(file->data() + next, take);
        next += take;
        need -= take;
      }
      trace.counts[static_cast<std::size_t>(t) * users + u] = counter.counts();
    }
  }
  return trace;
}

}  // namespace

AttentionTrace build_trace(std::span<const GazeFileRef> files, const TilingParams& p, int users,
                           int slots, std::uint64_t seed) {
  return assemble(
      files.size(), [&](std::size_t i) { return frame_tiles(read_gaze_file(files[i].path), p); }, p,
      users, slots, seed);
}

AttentionTrace build_synthetic_trace(const Config& config, int users, int slots,
                                     std::uint64_t data_seed, std::uint64_t assembly_seed) {
  const TilingParams p = tiling_params(config);
  const int viewers = config.gaze.synthetic_viewers;
  const int videos = config.gaze.synthetic_videos;
  if (viewers < 1 || videos < 1) {
    throw InputError(config.source_name +
                     ": gaze.synthetic_viewers and gaze.synthetic_videos must be >= 1");
  }
  // Index i is list_dataset's i-th file of the written data set: viewer
  // major, video minor.
  const auto per_viewer = static_cast<std::size_t>(videos);
  return assemble(
      static_cast<std::size_t>(viewers) * per_viewer,
      [&](std::size_t i) {
        return frame_tiles(
            synthesize_video(config.gaze, data_seed, static_cast<int>(i / per_viewer) + 1,
                             static_cast<int>(i % per_viewer) + 1),
            p);
      },
      p, users, slots, assembly_seed);
}

}  // namespace dtec::gaze
