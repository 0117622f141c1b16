// `dtec run` / `dtec simulate`: the continual loop of Algorithm 1 with any
// policy, writing metrics.csv, summary.json, config.toml and run.json;
// checkpoints and --resume.
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dtec/cli/cli.hpp"
#include "dtec/config/config.hpp"
#include "dtec/experiment/episode.hpp"
#include "dtec/experiment/policies.hpp"
#include "dtec/experiment/run.hpp"
#include "dtec/experiment/summary.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/util/error.hpp"
#include "dtec/util/progress_ticker.hpp"

namespace dtec::cli {
namespace {

struct RunArgs {
  std::string config;
  std::string algorithm;
  int rounds = 0;
  std::string seed;  // empty: not given (default 1)
  std::string out;
  std::string profile;
  int checkpoint_every = 0;
  std::string resume;
  bool force = false;
  std::vector<std::string> sets;  ///< --set section.key=value, in order
  double progress_every_s = 30;
};

/// Progress of `dtec run` when stderr is not a terminal: a log line every
/// `every_s` (rounds done, rounds/s, ETA) from a ticker thread, fed by the
/// run's round observer. Silent under --quiet (spdlog's level).
class LogProgress {
public:
  LogProgress(std::string name, int rounds, double every_s) : name_(std::move(name)), rounds_(rounds) {
    if (every_s > 0 && spdlog::should_log(spdlog::level::info)) {
      ticker_.emplace(std::chrono::duration<double>(every_s), [this] { log(); });
    }
  }
  experiment::RoundObserver observer() {
    return [this](int round) {
      done_ = round + 1;
      ++new_rounds_;
    };
  }

private:
  void log() const {
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const int fresh = new_rounds_;
    if (fresh == 0) {
      spdlog::info("{}: no round finished yet ({:.0f} s)", name_, s);
      return;
    }
    const int done = done_;
    const double rate = fresh / s;
    spdlog::info("{}: round {}/{}, {:.2f} rounds/s, ETA {:.0f} s", name_, done, rounds_, rate,
                 (rounds_ - done) / rate);
  }
  std::string name_;
  int rounds_;
  std::atomic<int> done_{0}, new_rounds_{0};
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::optional<ProgressTicker> ticker_;  // last: stops before the counters go
};

void print_summary(const experiment::RunSpec& spec, const Config& config,
                   const experiment::RunResult& result, const std::string& dir) {
  experiment::RunOptions o;
  o.algorithm = spec.algorithm;
  o.rounds = spec.rounds;
  o.seed = spec.seed;
  const auto all = experiment::summary_json(config, o, result)["all_rounds"];
  std::printf(
      "%s, %d rounds, seed %llu: reward %.3f, latency %.1f ms, delivery rate %.4f, QoE %.3f, "
      "hfQoE %.4f, desync %.2f ms (%.1f s)\n",
      spec.algorithm.c_str(), spec.rounds, static_cast<unsigned long long>(spec.seed),
      all["reward"].get<double>(), all["latency_ms"].get<double>(),
      all["delivery_rate"].get<double>(), all["qoe"].get<double>(), all["hfqoe"].get<double>(),
      all["desync_ms"].get<double>(), result.wall_s);
  std::printf("outputs: %s/{metrics.csv,users.csv,summary.json,config.toml,run.json}\n",
              dir.c_str());
}

void run_command(const RunArgs& a, const char* algorithm_flag) {
  const registry::Registry& table = registry::builtin();
  // A live line on a terminal; log lines from a ticker elsewhere (a Slurm log).
  const bool progress = ::isatty(STDERR_FILENO) != 0 && spdlog::should_log(spdlog::level::info);
  const double log_every_s = ::isatty(STDERR_FILENO) != 0 ? 0 : a.progress_every_s;
  if (!a.resume.empty()) {
    if (!a.config.empty() || !a.algorithm.empty() || a.rounds != 0 || !a.out.empty() ||
        !a.profile.empty() || a.checkpoint_every != 0 || !a.seed.empty() || a.force ||
        !a.sets.empty()) {
      throw InputError("--resume DIR takes the run's stored config.toml and run.json; do not "
                       "combine it with --config, --set, --algorithm, --rounds, --seed, "
                       "--profile, --checkpoint-every, --out or --force");
    }
    bool finished = false;
    const experiment::RunSpec spec = experiment::read_run_spec(table, a.resume);
    spdlog::info("{}: resuming the run in {}", spec.algorithm, a.resume);
    LogProgress log(spec.algorithm, spec.rounds, log_every_s);
    const auto result =
        experiment::resume_run(table, a.resume, progress, &finished, log.observer());
    if (finished) {
      std::printf("%s: the run is already finished (summary.json)\n", a.resume.c_str());
      return;
    }
    print_summary(spec, load_config(a.resume + "/config.toml"), result, a.resume);
    return;
  }
  if (a.config.empty()) throw InputError("--config is required (or --resume DIR)");
  if (a.algorithm.empty()) {
    throw InputError(fmt::format("{} is required (or --resume DIR)", algorithm_flag));
  }
  // Before any file is read (the episode builder checks these again).
  experiment::check_episode_arguments(table, {a.algorithm, "", a.rounds, 0},
                                      experiment::kCliArguments);
  const Config config = apply_overrides(load_config(a.config), a.sets);
  experiment::RunSpec spec;
  spec.algorithm = a.algorithm;
  spec.profile = a.profile.empty() ? config.agent.default_profile : a.profile;
  spec.rounds = a.rounds;
  spec.seed = a.seed.empty() ? 1 : parse_seed(a.seed, "--seed");
  spec.checkpoint_every = a.checkpoint_every;
  const std::string dir =
      a.out.empty() ? fmt::format("out/{}-seed{}", a.algorithm, spec.seed) : a.out;
  const policy::PolicyInfo& row = table.at(a.algorithm);
  if (!row.deployable()) {
    spdlog::info("{}: not deployable (it reads what the DTEC cannot know): a reference bound",
                 a.algorithm);
  }
  if (row.training == policy::Training::kOffline) {
    spdlog::info("{}: offline training on {} rounds of twin data, then frozen",
                 a.algorithm, config.agent.profile(spec.profile).learner.offline_rounds);
  }
  spdlog::info("{}: {} rounds of {} slots, {} users, seed {}", a.algorithm, a.rounds,
               config.system.slots_per_round, config.system.users, spec.seed);
  LogProgress log(a.algorithm, a.rounds, log_every_s);
  const auto result =
      experiment::start_run(table, config, spec, dir, a.force, progress, log.observer());
  spdlog::info("{}: {} rounds done in {:.2f} s", a.algorithm, a.rounds, result.wall_s);
  print_summary(spec, config, result, dir);
}

void add_common(CLI::App* cmd, const std::shared_ptr<RunArgs>& a) {
  cmd->add_option("--config", a->config, "configuration file (TOML)")->check(non_empty());
  cmd->add_option("--rounds", a->rounds, "DT-update rounds to run")->check(CLI::Range(1, 100000000));
  cmd->add_option("--seed", a->seed, "run seed, an integer in [0, 2^64) (default 1)")
      ->check(non_empty("UINT64"));
  cmd->add_option("--out", a->out, "output directory (default out/ALGORITHM-seedS)")
      ->check(non_empty());
  cmd->add_flag("--force", a->force, "overwrite the results of a run in --out");
  cmd->add_option("--profile", a->profile,
                  "agent hyper-parameters: paper | tuned | feedback | gated (default: agent.default_profile)")
      ->check(CLI::IsMember(std::vector<std::string>(kAgentProfileNames.begin(), kAgentProfileNames.end())));
  cmd->add_option("--checkpoint-every", a->checkpoint_every,
                  "write a checkpoint every N rounds (0: none)")
      ->check(CLI::Range(0, 100000000));
  cmd->add_option("--resume", a->resume, "continue the run stored in DIR")
      ->check(non_empty());
  add_set_option(cmd, a->sets);
  add_progress_option(cmd, a->progress_every_s);
}

}  // namespace

void add_simulate_commands(CLI::App& app) {
  const std::string names(registry::builtin().names());
  auto run_args = std::make_shared<RunArgs>();
  auto* run = app.add_subcommand("run", "Run the continual loop of Algorithm 1 with an algorithm");
  add_common(run, run_args);
  run->add_option("--algorithm", run_args->algorithm, "one of: " + names);
  run->callback([run_args] { run_command(*run_args, "--algorithm"); });

  auto sim_args = std::make_shared<RunArgs>();
  auto* sim = app.add_subcommand("simulate", "Alias of `run` with --policy for --algorithm");
  add_common(sim, sim_args);
  sim->add_option("--policy", sim_args->algorithm, "one of: " + names);
  sim->callback([sim_args] { run_command(*sim_args, "--policy"); });
}

}  // namespace dtec::cli
