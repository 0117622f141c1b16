// `dtec gaze synth` and `dtec gaze build` (docs/gaze.md): write a synthetic
// data set in the Xu et al. format, and turn a data set into the binary
// N_{k,a} cache that long runs load instead of re-parsing text.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "dtec/cli/cli.hpp"
#include "dtec/config/config.hpp"
#include "dtec/gaze/gaze.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

namespace dtec::cli {
namespace {

/// The paper builds 8,000,000 frames per user: 500,000 GoPs at F = 16, i.e.
/// 5000 rounds × 100 slots.
constexpr int kDefaultSlots = 500000;

struct SynthArgs {
  std::string config;
  std::string out;
  int viewers = 0;         // 0: gaze.synthetic_viewers
  int videos = 0;          // 0: gaze.synthetic_videos
  std::string seed;        // empty: gaze.synthetic_seed
};

struct BuildArgs {
  std::string config;
  std::string dataset;
  std::string out;
  int users = 0;   // 0: system.users
  int frames = 0;  // 0: system.frames_per_gop
  int slots = kDefaultSlots;
  std::string seed;
};

Config config_from(const std::string& path) {
  return path.empty() ? default_config() : load_config(path);
}

void run_synth(const SynthArgs& a) {
  const Config config = config_from(a.config);
  const int viewers = a.viewers > 0 ? a.viewers : config.gaze.synthetic_viewers;
  const int videos = a.videos > 0 ? a.videos : config.gaze.synthetic_videos;
  const auto seed = a.seed.empty() ? config.gaze.synthetic_seed : parse_seed(a.seed, "--seed");
  require_creatable_dir(a.out, "output folder");
  gaze::write_synthetic_dataset(a.out, config.gaze, viewers, videos, seed);
  std::printf("gaze synth: %d viewers x %d videos (seed %llu) -> %s/Gaze_txt_files\n", viewers,
              videos, static_cast<unsigned long long>(seed), a.out.c_str());
}

void run_build(const BuildArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  Config config = config_from(a.config);
  if (a.users > 0) config.system.users = a.users;
  if (a.frames > 0) config.system.frames_per_gop = a.frames;
  const std::uint64_t seed = parse_seed(a.seed, "--seed");
  const gaze::TilingParams tiling = gaze::tiling_params(config);
  const auto files = gaze::list_dataset(a.dataset);
  // Before the work (minutes for the paper's 500,000 slots), not after it.
  const std::filesystem::path out(a.out);
  if (std::filesystem::is_directory(out)) {
    throw InputError("--out " + a.out + ": is a directory, expected the cache file to write");
  }
  require_writable_dir(out.has_parent_path() ? out.parent_path() : ".",
                       "folder of the cache file (--out)");
  const gaze::AttentionTrace trace =
      gaze::build_trace(files, tiling, config.system.users, a.slots, seed);
  gaze::save_trace(a.out, trace);  // atomic: a failed run leaves no cache behind

  double mean[3] = {0, 0, 0};
  for (const auto& c : trace.counts) {
    for (int l = 0; l < 3; ++l) mean[l] += c[static_cast<std::size_t>(l)];
  }
  for (double& m : mean) m /= static_cast<double>(trace.counts.size());
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "gaze build: %d users x %d slots (F=%d, %dx%d tiles, %s r=%d) from %zu files, seed %llu: "
      "mean N_1 %.3f, N_2 %.3f, N_3 %.3f -> %s (%.1f s)\n",
      trace.users, trace.slots, tiling.frames_per_gop, tiling.tile_rows, tiling.tile_cols,
      tiling.manhattan ? "manhattan" : "chebyshev", tiling.neighbourhood_radius, files.size(),
      static_cast<unsigned long long>(seed), mean[0], mean[1], mean[2], a.out.c_str(), wall);
}

}  // namespace

void add_gaze_commands(CLI::App& app) {
  auto* gaze_cmd = app.add_subcommand("gaze", "Gaze data: synthetic data sets and N_{k,a} caches");
  gaze_cmd->require_subcommand(1);

  auto s = std::make_shared<SynthArgs>();
  auto* synth = gaze_cmd->add_subcommand(
      "synth", "Write a synthetic data set in the Xu et al. (CVPR 2018) format");
  synth->add_option("--out", s->out, "output folder (files go to OUT/Gaze_txt_files/pNNN/)")
      ->required()
      ->check(non_empty());
  synth->add_option("--viewers", s->viewers, "viewers (default gaze.synthetic_viewers)")
      ->check(CLI::Range(1, 100000));
  synth->add_option("--videos", s->videos, "videos per viewer (default gaze.synthetic_videos)")
      ->check(CLI::Range(1, 100000));
  synth->add_option("--seed", s->seed, "data-set seed in [0, 2^64) (default gaze.synthetic_seed)")
      ->check(non_empty("UINT64"));
  synth->add_option("--config", s->config, "configuration file (TOML; default: the paper's)")
      ->check(non_empty());
  synth->callback([s] { run_synth(*s); });

  auto b = std::make_shared<BuildArgs>();
  auto* build = gaze_cmd->add_subcommand(
      "build", "Assemble long traces from a data set and cache N_{k,a} per slot and user");
  build->add_option("--dataset", b->dataset, "data set folder (DIR/Gaze_txt_files/pNNN/*.txt)")
      ->required()
      ->check(non_empty());
  build->add_option("--out", b->out, "cache file to write")->required()->check(non_empty());
  build->add_option("--seed", b->seed, "assembly seed, an integer in [0, 2^64)")
      ->required()
      ->check(non_empty("UINT64"));
  build->add_option("--users", b->users, "K, simulated users (default system.users)")
      ->check(CLI::Range(1, 100000));
  build->add_option("--frames", b->frames, "F, frames per GoP (overrides system.frames_per_gop)")
      ->check(CLI::Range(1, 10000));
  build
      ->add_option("--slots", b->slots,
                   fmt::format("GoPs per user (default {}: the paper's 8,000,000 frames at F=16)",
                               kDefaultSlots))
      ->check(CLI::Range(1, 100000000));
  build->add_option("--config", b->config, "configuration file (TOML; default: the paper's)")
      ->check(non_empty());
  build->callback([b] { run_build(*b); });
}

}  // namespace dtec::cli
