#pragma once
/// The continual loop of Algorithm 1 on the execution side: every round a
/// DT update, then ΔT slots of decide / execute in twin and physical world /
/// record. One code path for every policy; per-round metrics (docs/model.md)
/// go to metrics.csv, the run's summary to summary.json, and the resolved
/// configuration to config.toml.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "dtec/baseline/policy.hpp"
#include "dtec/config/config.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/gaze/gaze.hpp"

namespace dtec::experiment {

/// One row of metrics.csv: means over the round's slots (and users), all
/// measured in the physical world except the twin_* columns.
struct RoundMetrics {
  int round = 0;
  double reward = 0;            ///< eq. (13), physical
  double latency_ms = 0;        ///< mean T_k over users and slots (finite ones)
  double delivery_rate = 0;     ///< share of (user, slot) with T_k ≤ T_th
  double qoe = 0;               ///< mean QoE_k per user
  double hfqoe = 0;             ///< hfQoE at the round's last slot
  double twin_reward = 0;       ///< eq. (13) in the twin (the learning signal)
  double desync_ms = 0;         ///< mean |T_k twin − T_k physical|
  double twin_latency_ms = 0;   ///< mean T_k predicted by the twin
  double qoe_penalty_rate = 0;  ///< share of (user, slot) with QoE_k < QoE_th
  double hfqoe_penalty_rate = 0;  ///< share of slots with hfQoE < hfQoE_th
  double rate_bias_true = 0;    ///< mean true ρ_R over users and slots
  double rate_bias_est = 0;     ///< mean DTEC estimate ρ̂_R
  double cpu_bias_true = 0;
  double cpu_bias_est = 0;
  int infinite_latencies = 0;   ///< (user, slot) pairs with T_k = +∞
  double critic_loss = 0;       ///< learners: mean critic loss of the round's updates
  double mean_abs_td = 0;       ///< learners: mean |δ|
  std::uint64_t updates = 0;    ///< learners: gradient updates in the round
};

/// Accumulates one round's steps into a RoundMetrics row. No allocation.
class RoundAccumulator {
public:
  void add(const env::DtecEnv& env, const env::StepInfo& info);
  /// The finished round's row; resets the accumulator.
  RoundMetrics finish(int round);

private:
  int slots_ = 0, user_slots_ = 0, finite_ = 0, twin_finite_ = 0, delivered_ = 0;
  int qoe_penalties_ = 0, hf_penalties_ = 0, infinite_ = 0;
  double reward_ = 0, latency_ = 0, qoe_ = 0, hfqoe_ = 1, twin_reward_ = 0, desync_ = 0;
  double twin_latency_ = 0, rate_true_ = 0, rate_est_ = 0, cpu_true_ = 0, cpu_est_ = 0;
};

/// The run's attention data for `slots` slots from the configured source
/// (synthetic, dataset or cache); the run seed picks the files.
std::shared_ptr<const gaze::AttentionTrace> make_attention_trace(const Config& config, int slots,
                                                                 std::uint64_t seed);

struct RunOptions {
  std::string algorithm;    ///< policy name
  std::string profile;      ///< agent profile (learners only)
  int rounds = 0;
  std::uint64_t seed = 0;
  std::filesystem::path out_dir;
  bool force = false;       ///< allow an output directory that holds a finished run
  bool progress = false;    ///< print progress to stderr
};

struct RunResult {
  std::vector<RoundMetrics> rounds;
  double wall_s = 0;
};

/// Runs rounds [result.rounds.size(), options.rounds) with an environment
/// already positioned at the first of them, appending one row per round and
/// calling `after_round(round)` after each (checkpoints hook in here).
void run_rounds(const Config& config, const RunOptions& options, baseline::Policy& policy,
                env::DtecEnv& env, RunResult& result,
                const std::function<void(int round)>& after_round = {});

/// A whole run from slot 0: env.reset(seed), then run_rounds. The caller
/// prepares the policy (offline training) first.
RunResult simulate(const Config& config, const RunOptions& options, baseline::Policy& policy,
                   env::DtecEnv& env);

/// Checks an output directory before any work, creating nothing: it is a
/// directory, or the nearest existing parent is one that it can be created
/// in; it is writable; and unless `force` it holds no run (run.json,
/// checkpoint.bin, metrics.csv or summary.json). Throws InputError.
void check_output_dir(const std::filesystem::path& dir, bool force);

/// check_output_dir, then creates the directory.
void prepare_output_dir(const std::filesystem::path& dir, bool force);

/// metrics.csv text (fixed formatting, so that equal runs give equal bytes).
std::string metrics_csv(const std::vector<RoundMetrics>& rounds);

/// Reads metrics.csv text back (as metrics_csv writes it: same header, one
/// row per round from 1, finite numbers). InputError naming `name`, the line
/// and the column.
std::vector<RoundMetrics> parse_metrics_csv(std::string_view text, std::string_view name);

/// summary.json: means over all rounds and over the last min(100, N) rounds.
nlohmann::json summary_json(const Config& config, const RunOptions& options,
                            const RunResult& result);

/// Writes config.toml, metrics.csv and summary.json atomically into out_dir.
void write_outputs(const Config& config, const RunOptions& options, const RunResult& result);

}  // namespace dtec::experiment
