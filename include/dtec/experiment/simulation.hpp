#pragma once
/// The continual loop of Algorithm 1 on the execution side: every round a
/// DT update, then ΔT slots of decide / execute in twin and physical world /
/// record. One code path for every policy (policy::Policy); per-round
/// metrics (round_metrics.hpp) go to metrics.csv and the run's summary to
/// summary.json (summary.hpp).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/round_metrics.hpp"
#include "dtec/experiment/user_metrics.hpp"
#include "dtec/policy/policy.hpp"

namespace dtec::experiment {

/// What a run is, as the loop and the outputs need it.
struct RunOptions {
  std::string algorithm;    ///< policy name
  std::string profile;      ///< agent profile (learners only)
  int rounds = 0;
  std::uint64_t seed = 0;
  std::filesystem::path out_dir;
  bool force = false;       ///< allow an output directory that holds a finished run
  bool progress = false;    ///< print progress to stderr
};

/// The rows of the rounds run so far and their wall time.
struct RunResult {
  std::vector<RoundMetrics> rounds;  ///< metrics.csv
  /// users.csv: system.users rows per round, [round·users + k]
  std::vector<UserRoundMetrics> users;
  double wall_s = 0;
};

/// Runs rounds [result.rounds.size(), options.rounds) with an environment
/// already positioned at the first of them, appending one row per round and
/// calling `after_round(round)` after each (checkpoints hook in here). A
/// policy whose training diverges (agent::DivergenceError, from a step or
/// its on_round_end) stops the run with RunFailure naming the round.
void run_rounds(const Config& config, const RunOptions& options, policy::Policy& policy,
                env::DtecEnv& env, RunResult& result,
                const std::function<void(int round)>& after_round = {});

/// A whole run from slot 0: env.reset(seed), then run_rounds. The caller
/// prepares the policy (offline training) first.
RunResult simulate(const Config& config, const RunOptions& options, policy::Policy& policy,
                   env::DtecEnv& env);

}  // namespace dtec::experiment
