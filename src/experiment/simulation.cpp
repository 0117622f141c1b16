#include "dtec/experiment/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include "dtec/agent/ddpg.hpp"
#include "dtec/experiment/round_accumulator.hpp"
#include "dtec/oracle/oracle.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {
namespace {

/// metrics.csv's greedy_reward: the physical reward (eq. 13) that a
/// policy's greedy allocation would have had in the slot it explored, under
/// the same fading, biases and hfQoE history, and with the render slowdown
/// its own load would have caused (`[world] render_contention`), as the
/// world executes it. The run loop keeps the slot's truth before the
/// policy's step; the policy never sees it.
class GreedyPricing {
public:
  explicit GreedyPricing(const Config& config)
      : params_(config.system),
        evaluator_(params_),
        truth_(config.system.users),
        loaded_(config.system.users),
        fairness_(config.system.users, config.system.hfqoe_horizon,
                  config.system.hfqoe_window_slots) {}

  /// Before the step: the slot's true conditions and the hfQoE history.
  void keep_truth(const env::DtecEnv& env) {
    world_ = &env.world();
    world_->conditions(truth_);
    fairness_ = env.fairness();  // same sizes: copies into the existing storage
  }
  /// After it: the greedy allocation's reward, or nullopt if none was given.
  std::optional<double> reward(const model::Allocation* greedy) {
    if (!greedy) return std::nullopt;
    if (!world_->has_render_contention()) return evaluator_.reward(truth_, *greedy, &fairness_);
    loaded_ = truth_;  // same sizes: copies, allocates nothing
    world_->apply_render_contention(*greedy, loaded_);
    return evaluator_.reward(loaded_, *greedy, &fairness_);
  }

private:
  model::SystemParams params_;
  oracle::SlotEvaluator evaluator_;
  const world::PhysicalWorld* world_ = nullptr;
  model::SlotConditions truth_, loaded_;
  model::HorizonFairness fairness_;
};

}  // namespace

void run_rounds(const Config& config, const RunOptions& options, policy::Policy& policy,
                env::DtecEnv& env, RunResult& result,
                const std::function<void(int round)>& after_round) {
  const auto start = std::chrono::steady_clock::now();
  const int first = static_cast<int>(result.rounds.size());
  result.rounds.reserve(static_cast<std::size_t>(options.rounds));
  result.users.reserve(static_cast<std::size_t>(options.rounds) *
                       static_cast<std::size_t>(config.system.users));
  // sized here: no allocation per round
  RoundAccumulator acc(env.params().config, config.fairness.starvation_slots);
  GreedyPricing greedy(config);
  const int per_round = config.system.slots_per_round;
  for (int round = first; round < options.rounds; ++round) {
    policy::RoundStats stats;
    try {
      for (int i = 0; i < per_round; ++i) {
        const bool explores = policy.explores();
        if (explores) greedy.keep_truth(env);
        const env::StepResult r = policy.step(env);
        acc.add(env, *r.info, explores ? greedy.reward(policy.greedy_allocation()) : std::nullopt);
      }
      // Before the round's row and checkpoint: only finite states are kept.
      stats = policy.on_round_end();
    } catch (const agent::DivergenceError& e) {
      throw RunFailure(fmt::format("training diverged in round {} of {}: {}", round + 1,
                                   options.rounds, e.what()));
    }
    RoundMetrics m = acc.finish(round);
    m.critic_loss = stats.critic_loss;
    m.mean_abs_td = stats.mean_abs_td;
    m.actor_q = stats.actor_q;
    m.updates = stats.updates;
    result.rounds.push_back(m);
    const auto users = acc.user_rows();
    result.users.insert(result.users.end(), users.begin(), users.end());
    if (after_round) after_round(round);
    if (options.progress && ((round + 1) % 10 == 0 || round + 1 == options.rounds)) {
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double rate = (round + 1 - first) / std::max(s, 1e-9);
      std::fprintf(stderr, "\r%s: round %d/%d, %.1f rounds/s, ETA %.0f s   ",
                   std::string(policy.name()).c_str(), round + 1, options.rounds, rate,
                   (options.rounds - round - 1) / std::max(rate, 1e-9));
      if (round + 1 == options.rounds) std::fprintf(stderr, "\n");
    }
  }
  result.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

RunResult simulate(const Config& config, const RunOptions& options, policy::Policy& policy,
                   env::DtecEnv& env) {
  RunResult result;
  env.reset(options.seed);
  run_rounds(config, options, policy, env, result);
  return result;
}

}  // namespace dtec::experiment
