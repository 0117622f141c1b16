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
/// bytes instead of a GazeSample's forty (the samples are kept too only
/// when the caller records them). Loaded files are never empty (the reader
/// rejects empty files, a synthetic video has at least one frame), so an
/// empty entry means "not loaded yet".
class TilePool {
public:
  TilePool(std::size_t files, const TilingParams& p, bool keep_samples)
      : p_(p), keep_samples_(keep_samples), tiles_(files), samples_(keep_samples ? files : 0) {}

  /// The frame tiles of file i; `load(i)` returns its samples.
  template <class Load>
  const std::vector<std::uint16_t>& get(std::size_t i, Load&& load) {
    if (tiles_[i].empty()) {
      std::vector<GazeSample> samples = load(i);
      tiles_[i] = frame_tiles(samples, p_);
      if (keep_samples_) samples_[i] = std::move(samples);
    }
    return tiles_[i];
  }
  /// The samples of a file get() loaded (only when keeping them).
  const std::vector<GazeSample>& samples(std::size_t i) const { return samples_[i]; }

private:
  TilingParams p_;
  bool keep_samples_;
  std::vector<std::vector<std::uint16_t>> tiles_;
  std::vector<std::vector<GazeSample>> samples_;
};

/// The assembly both entry points share, so that the in-memory synthetic
/// path and the file path cannot drift apart. `load(i)` returns the frame
/// samples of file i of `files`; it is called only for files drawn. With
/// `recorded`, the samples of each GoP are copied there as it is counted.
template <class Load>
AttentionTrace assemble(std::size_t files, Load&& load, const TilingParams& p, int users, int slots,
                        std::uint64_t seed, GazeTrace* recorded) {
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

  const auto frames = static_cast<std::size_t>(p.frames_per_gop);
  if (recorded) {
    recorded->users = users;
    recorded->slots = slots;
    recorded->frames_per_gop = p.frames_per_gop;
    recorded->samples.resize(trace.counts.size() * frames);
  }
  TilePool pool(files, p, recorded != nullptr);
  TileCounter counter(p);
  Rng rng = make_rng(seed, RngStream::kGazeAssembly);
  for (int u = 0; u < users; ++u) {
    const std::vector<std::uint16_t>* file = nullptr;
    std::size_t index = 0;  // of *file in the pool
    std::size_t next = 0;   // next frame of *file
    for (int t = 0; t < slots; ++t) {
      counter.reset();
      std::size_t need = frames;
      while (need > 0) {
        if (file == nullptr || next == file->size()) {
          index = rng.uniform_index(files);
          file = &pool.get(index, load);
          next = 0;
        }
        const std::size_t take = std::min(need, file->size() - next);
        counter.add(file->data() + next, take);
        if (recorded) {
          const auto& from = pool.samples(index);
          std::copy_n(from.begin() + static_cast<std::ptrdiff_t>(next), take,
                      recorded->samples.begin() +
                          static_cast<std::ptrdiff_t>(
                              (static_cast<std::size_t>(t) * users + u) * frames + frames - need));
        }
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
                           int slots, std::uint64_t seed, GazeTrace* samples) {
  return assemble(
      files.size(), [&](std::size_t i) { return read_gaze_file(files[i].path); }, p, users, slots,
      seed, samples);
}

AttentionTrace build_synthetic_trace(const Config& config, int users, int slots,
                                     std::uint64_t data_seed, std::uint64_t assembly_seed,
                                     GazeTrace* samples) {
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
        return synthesize_video(config.gaze, data_seed, static_cast<int>(i / per_viewer) + 1,
                                static_cast<int>(i % per_viewer) + 1);
      },
      p, users, slots, assembly_seed, samples);
}

}  // namespace dtec::gaze
