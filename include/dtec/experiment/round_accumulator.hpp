#pragma once
#include <optional>
/// Sums one round's slots into its metrics row.
#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/round_metrics.hpp"

namespace dtec::experiment {

/// Accumulates one round's steps into a RoundMetrics row. No allocation.
class RoundAccumulator {
public:
  /// Adds the slot just executed in `env`, whose step reported `info`.
  /// `greedy_reward`: what the policy reported for this slot
  /// (policy::Policy::greedy_reward; nullopt: the executed reward).
  void add(const env::DtecEnv& env, const env::StepInfo& info,
           std::optional<double> greedy_reward = std::nullopt);
  /// The finished round's row (learner columns zero); resets the accumulator.
  RoundMetrics finish(int round);

private:
  int slots_ = 0, user_slots_ = 0, finite_ = 0, twin_finite_ = 0, delivered_ = 0;
  int qoe_penalties_ = 0, hf_penalties_ = 0, infinite_ = 0;
  double reward_ = 0, greedy_reward_ = 0, latency_ = 0, qoe_ = 0, hfqoe_ = 1, twin_reward_ = 0, desync_ = 0;
  double twin_latency_ = 0, rate_true_ = 0, rate_est_ = 0, cpu_true_ = 0, cpu_est_ = 0;
};

}  // namespace dtec::experiment
