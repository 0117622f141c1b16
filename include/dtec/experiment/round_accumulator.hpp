#pragma once
/// Sums one round's slots into its metrics row and its users' rows.
#include <optional>
#include <span>
#include <vector>

#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/round_metrics.hpp"
#include "dtec/experiment/user_metrics.hpp"

namespace dtec::experiment {

/// Accumulates one round's steps into a RoundMetrics row and one
/// UserRoundMetrics row per user. Allocates only when constructed (the
/// latency buffer of p95_latency_ms, the per-user sums).
class RoundAccumulator {
public:
  /// For rounds of `system`: at most slots_per_round slots of its users,
  /// its deadline T_th; `starvation_slots` as UserRoundAccumulator's.
  RoundAccumulator(const SystemConfig& system, int starvation_slots);
  /// Adds the slot just executed in `env`, whose step reported `info`.
  /// `greedy_reward`: what the policy reported for this slot
  /// (the run loop prices policy::Policy::greedy_allocation; nullopt: the
  /// executed reward).
  /// std::logic_error past the (user, slot) pairs it was sized for.
  void add(const env::DtecEnv& env, const env::StepInfo& info,
           std::optional<double> greedy_reward = std::nullopt);
  /// The finished round's row (learner columns zero); resets the accumulator.
  RoundMetrics finish(int round);
  /// The users' rows of the round finish() last returned, user k at [k];
  /// valid until the next finish().
  std::span<const UserRoundMetrics> user_rows() const { return users_.rows(); }

private:
  /// The round's sums, reset by finish().
  struct Sums {
    int slots = 0, user_slots = 0, finite = 0, twin_finite = 0, delivered = 0;
    int qoe_penalties = 0, hf_penalties = 0, infinite = 0;
    double reward = 0, greedy_reward = 0, latency = 0, delivered_latency = 0, qoe = 0,
           hfqoe = 1, twin_reward = 0, desync = 0;
    double twin_latency = 0, rate_true = 0, rate_est = 0, cpu_true = 0, cpu_est = 0;
  };
  double deadline_s_;
  Sums sums_;
  /// Every (user, slot) pair's physical T_k (s) of the round, in the first
  /// sums_.user_slots entries; sized once, for the percentile.
  std::vector<double> latencies_s_;
  UserRoundAccumulator users_;
};

}  // namespace dtec::experiment
