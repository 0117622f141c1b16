// `dtec simulate` / `dtec run`: the continual loop with a policy, writing
// metrics.csv, summary.json and the resolved config.toml.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>
#include <string>
#include <unistd.h>

#include "dtec/baseline/policy.hpp"
#include "dtec/cli/cli.hpp"
#include "dtec/config/config.hpp"
#include "dtec/experiment/learner.hpp"
#include "dtec/experiment/policies.hpp"
#include "dtec/experiment/simulation.hpp"
#include "dtec/util/error.hpp"

namespace dtec::cli {
namespace {

struct SimulateArgs {
  std::string config;
  std::string algorithm;
  int rounds = 0;
  std::int64_t seed = 1;
  std::string out;
  std::string profile;
  bool force = false;
};

void run_simulate(const SimulateArgs& a) {
  const Config config = load_config(a.config);
  experiment::check_policy_name(a.algorithm);
  const std::string profile = a.profile.empty() ? config.agent.default_profile : a.profile;
  config.agent.profile(profile);  // rejects an unknown profile before any work
  experiment::RunOptions options;
  options.algorithm = a.algorithm;
  options.profile = profile;
  options.rounds = a.rounds;
  options.seed = static_cast<std::uint64_t>(a.seed);
  options.out_dir = a.out.empty() ? fmt::format("out/{}-seed{}", a.algorithm, a.seed) : a.out;
  options.force = a.force;
  options.progress = ::isatty(STDERR_FILENO) != 0;
  experiment::prepare_output_dir(options.out_dir, options.force);

  const long long slots =
      static_cast<long long>(experiment::rounds_of_data(a.algorithm, config, profile, a.rounds)) *
      config.system.slots_per_round;
  if (slots > 2'000'000'000LL) throw InputError("--rounds: too many slots for one run");
  spdlog::info("{}: attention data for {} users x {} slots from gaze.source = \"{}\"",
               a.algorithm, config.system.users, slots, config.gaze.source);
  auto trace = experiment::make_attention_trace(config, static_cast<int>(slots), options.seed);
  env::DtecEnv env(config, trace);
  auto policy = experiment::make_policy(
      a.algorithm, config, {profile, options.seed, env.state_dim(), env.action_dim()});
  if (experiment::learner_kind(a.algorithm) == experiment::LearnerKind::kOfflineDdpg) {
    spdlog::info("ddpg: offline training on {} rounds of twin data",
                 config.agent.profile(profile).offline_rounds);
  }
  policy->prepare(config, trace, options.seed);
  const experiment::RunResult result = experiment::simulate(config, options, *policy, env);
  experiment::write_outputs(config, options, result);
  spdlog::info("{}: {} rounds done in {:.2f} s", a.algorithm, a.rounds, result.wall_s);

  const auto summary = experiment::summary_json(config, options, result);
  const auto& all = summary["all_rounds"];
  std::printf(
      "%s, %d rounds, seed %llu: reward %.3f, latency %.1f ms, delivery rate %.4f, QoE %.3f, "
      "hfQoE %.4f, desync %.2f ms (%.1f s)\n",
      a.algorithm.c_str(), a.rounds, static_cast<unsigned long long>(a.seed),
      all["reward"].get<double>(), all["latency_ms"].get<double>(),
      all["delivery_rate"].get<double>(), all["qoe"].get<double>(), all["hfqoe"].get<double>(),
      all["desync_ms"].get<double>(), result.wall_s);
  std::printf("outputs: %s/{metrics.csv,summary.json,config.toml}\n",
              options.out_dir.string().c_str());
}

void add_common(CLI::App* cmd, const std::shared_ptr<SimulateArgs>& a) {
  cmd->add_option("--config", a->config, "configuration file (TOML)")->required();
  cmd->add_option("--rounds", a->rounds, "DT-update rounds to run")
      ->required()
      ->check(CLI::Range(1, 100000000));
  cmd->add_option("--seed", a->seed, "run seed, a non-negative integer (default 1)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", a->out, "output directory (default out/ALGORITHM-seedS)");
  cmd->add_flag("--force", a->force, "overwrite the results of a finished run in --out");
  cmd->add_option("--profile", a->profile,
                  "agent hyper-parameters: paper | tuned (default: agent.default_profile)")
      ->check(CLI::IsMember({"paper", "tuned"}));
}

}  // namespace

void add_simulate_commands(CLI::App& app) {
  auto sim_args = std::make_shared<SimulateArgs>();
  auto* sim = app.add_subcommand(
      "simulate", "Run the continual loop with a baseline policy (alias of `run`)");
  add_common(sim, sim_args);
  sim->add_option("--policy", sim_args->algorithm, "policy name (see --help of run)")->required();
  sim->callback([sim_args] { run_simulate(*sim_args); });

  auto run_args = std::make_shared<SimulateArgs>();
  auto* run = app.add_subcommand("run", "Run the continual loop of Algorithm 1 with an algorithm");
  add_common(run, run_args);
  run->add_option("--algorithm", run_args->algorithm,
                  "one of: " + std::string(experiment::policy_names()))
      ->required();
  run->callback([run_args] { run_simulate(*run_args); });
}

}  // namespace dtec::cli
