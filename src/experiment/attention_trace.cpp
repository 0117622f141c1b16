#include "dtec/experiment/attention_trace.hpp"

#include <fmt/format.h>

#include "dtec/util/error.hpp"

namespace dtec::experiment {

namespace {

/// A synthetic or dataset source's trace: the one place both
/// make_attention_trace and make_gaze_trace assemble it, so that the
/// recorded samples are those the counts were tiled from.
gaze::AttentionTrace assemble(const Config& config, int slots, std::uint64_t seed,
                              gaze::GazeTrace* samples) {
  const int users = config.system.users;
  const std::uint64_t assembly_seed = seed;
  if (config.gaze.source == GazeSource::kSynthetic) {
    return gaze::build_synthetic_trace(config, users, slots, config.gaze.synthetic_seed,
                                       assembly_seed, samples);
  }
  const auto files = gaze::list_dataset(config.gaze.dataset_dir);
  return gaze::build_trace(files, gaze::tiling_params(config), users, slots, assembly_seed,
                           samples);
}

}  // namespace

bool attention_has_gaze(const Config& config) { return config.gaze.source != GazeSource::kCache; }

gaze::GazeTrace make_gaze_trace(const Config& config, int slots, std::uint64_t seed) {
  if (!attention_has_gaze(config)) {
    throw InputError(config.source_name +
                     ": the attention data comes from a trace cache (gaze.source = \"cache\"), "
                     "which holds tile counts, not gaze samples; gaze samples need gaze.source "
                     "= \"synthetic\" or \"dataset\"");
  }
  gaze::GazeTrace samples;
  assemble(config, slots, seed, &samples);
  return samples;
}

std::shared_ptr<const gaze::AttentionTrace> make_attention_trace(const Config& config, int slots,
                                                                 std::uint64_t seed) {
  const int users = config.system.users;
  if (attention_has_gaze(config)) {
    return std::make_shared<const gaze::AttentionTrace>(assemble(config, slots, seed, nullptr));
  }
  auto trace = gaze::load_trace(config.gaze.cache_file);
  const std::string& f = config.gaze.cache_file;
  if (!(trace.tiling == gaze::tiling_params(config))) {
    throw InputError(f + ": the cache was tiled with other parameters than " +
                     config.source_name + " (tile_rows, tile_cols, frames_per_gop, FoV or "
                     "neighbourhood); rebuild it with `dtec gaze build --config`");
  }
  if (trace.users < users) {
    throw InputError(fmt::format("{}: holds {} users, the configuration needs {}", f, trace.users,
                                 users));
  }
  if (trace.slots < slots) {
    throw InputError(fmt::format("{}: holds {} slots, the run needs {} ({} rounds x {} slots)", f,
                                 trace.slots, slots, slots / config.system.slots_per_round,
                                 config.system.slots_per_round));
  }
  if (trace.users > users) {  // keep the first K users
    gaze::AttentionTrace cut;
    cut.users = users;
    cut.slots = trace.slots;
    cut.tiling = trace.tiling;
    cut.counts.reserve(static_cast<std::size_t>(users) * trace.slots);
    for (int t = 0; t < trace.slots; ++t) {
      for (int k = 0; k < users; ++k) cut.counts.push_back(trace.at(t, k));
    }
    trace = std::move(cut);
  }
  return std::make_shared<const gaze::AttentionTrace>(std::move(trace));
}

}  // namespace dtec::experiment
