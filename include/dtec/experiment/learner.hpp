#pragma once
/// The paper's learners on the DTEC environment: CDDPG, PER-CDDPG and
/// FPER-CDDPG learn continually (every slot of Algorithm 1: act with
/// exploration, execute, store, update), offline DDPG trains on the twin
/// data of the first rounds and then executes frozen.
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "dtec/agent/ddpg.hpp"
#include "dtec/baseline/policy.hpp"

namespace dtec::experiment {

enum class LearnerKind { kCddpg, kPerCddpg, kFperCddpg, kOfflineDdpg };

/// The learner called `name` (cddpg, per-cddpg, fper-cddpg, ddpg), if any.
std::optional<LearnerKind> learner_kind(std::string_view name);

/// The replay each learner uses (uniform for CDDPG and offline DDPG).
replay::ReplayKind replay_of(LearnerKind kind);

class LearnerPolicy final : public baseline::Policy {
public:
  LearnerPolicy(LearnerKind kind, const AgentConfig& config, int state_dim, int action_dim,
                std::uint64_t seed);

  std::string_view name() const override;
  /// μ(s) of the current observation, mapped to an allocation.
  void decide(const env::DtecEnv& env, model::Allocation& out) override;
  /// Algorithm 1, lines 6–22 for one slot (only act and execute once frozen).
  env::StepResult step(env::DtecEnv& env) override;
  /// Offline DDPG: trains on offline_rounds rounds of twin data, then freezes.
  void prepare(const Config& config, std::shared_ptr<const gaze::AttentionTrace> trace,
               std::uint64_t seed) override;

  void save(std::ostream& out) const override;
  void load(std::istream& in) override;

  bool training() const { return training_; }
  agent::DdpgAgent& agent() { return agent_; }
  const agent::DdpgAgent& agent() const { return agent_; }

  /// Mean critic loss and |δ| since the last call (0 if no update ran).
  struct Stats {
    double critic_loss = 0, mean_abs_td = 0, actor_q = 0;
    std::uint64_t updates = 0;
  };
  Stats take_stats();

private:
  env::StepResult learn_step(env::DtecEnv& env);

  LearnerKind kind_;
  LearnerConfig learner_;
  agent::DdpgAgent agent_;
  bool training_ = true;
  std::vector<float> state_, action_;
  Stats stats_;
};

}  // namespace dtec::experiment
