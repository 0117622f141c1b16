// `dtec reproduce` (the paper's figures and Table IV from one command,
// shardable) and `dtec merge` (shard outputs into one report).
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "dtec/cli/cli.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/reproduce/reproduce.hpp"
#include "dtec/util/error.hpp"

namespace dtec::cli {
namespace {

struct ReproduceArgs {
  std::string profile;
  std::string out;
  int jobs = 0;
  std::string shard = "1/1";
  bool force = false;
  std::vector<std::string> sets;
  double progress_every_s = 30;
};

struct MergeArgs {
  std::string out;
  std::vector<std::string> shards;
  bool force = false;
};

int default_jobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

}  // namespace

void add_reproduce_commands(CLI::App& app) {
  auto ra = std::make_shared<ReproduceArgs>();
  auto* rep = app.add_subcommand(
      "reproduce", "Run the experiments of the paper's Figs. 4-10 and Table IV, with plots and "
                   "REPORT.md");
  rep->add_option("--profile", ra->profile,
                  "smoke (< 1 min), quick (< 15 min on 2 cores), long (1000 rounds x 5 seeds, "
                  "about half an hour on 2 cores), paper-length (Figs. 4-5 at 5000 rounds x 5 "
                  "seeds, about 80 min on 2 cores), full (the paper's scale), scenarios, users, "
                  "scenarios-long (the default learner against the twins in every world, 1000 rounds "
                  "x 5 seeds), realistic-sweeps (Fig. 6 in world indoor-realistic), or the path of "
                  "a profile file (configs/reproduce/*.toml)")
      ->required();
  rep->add_option("--out", ra->out, "output directory (default out/reproduce-PROFILE)");
  rep->add_option("--jobs", ra->jobs, "runs in parallel (default: the machine's cores)")
      ->check(CLI::Range(1, 1024));
  rep->add_option("--shard", ra->shard,
                  "run only slice I of N of the run list (then `dtec merge` the shards)");
  rep->add_flag("--force", ra->force,
                "reuse an output directory that holds another reproduction (its differing runs "
                "are run again)");
  add_set_option(rep, ra->sets);
  add_progress_option(rep, ra->progress_every_s);
  rep->callback([ra] {
    reproduce::ReproduceOptions o;
    o.profile = ra->profile;
    o.overrides = ra->sets;
    o.out = ra->out.empty() ? "out/reproduce-" + ra->profile : ra->out;
    if (ra->out.empty() && ra->profile.find('/') != std::string::npos) {
      throw InputError("--out is required when --profile is a path");
    }
    o.jobs = ra->jobs > 0 ? ra->jobs : default_jobs();
    o.shard = reproduce::parse_shard(ra->shard);
    o.force = ra->force;
    o.terminal = ::isatty(STDERR_FILENO) != 0 && spdlog::should_log(spdlog::level::info);
    o.progress_every_s = ::isatty(STDERR_FILENO) != 0 ? 0 : ra->progress_every_s;
    const auto report = reproduce::reproduce(registry::builtin(), o);
    if (report.empty()) {
      std::printf("shard %d/%d done in %s; combine the shards with `dtec merge --out DIR "
                  "SHARD_DIR...`\n",
                  o.shard.index, o.shard.count, o.out.c_str());
    } else {
      std::printf("report: %s\n", report.c_str());
    }
  });

  auto ma = std::make_shared<MergeArgs>();
  auto* merge = app.add_subcommand(
      "merge", "Combine the output directories of `dtec reproduce --shard I/N` into one report");
  merge->add_option("--out", ma->out, "output directory of the merged reproduction")->required();
  merge->add_option("shards", ma->shards, "shard output directories")->required();
  merge->add_flag("--force", ma->force,
                  "reuse an output directory that holds another reproduction");
  merge->callback([ma] {
    std::vector<std::filesystem::path> dirs(ma->shards.begin(), ma->shards.end());
    const auto report = reproduce::merge(registry::builtin(), ma->out, dirs, ma->force);
    std::printf("report: %s\n", report.c_str());
  });
}

}  // namespace dtec::cli
