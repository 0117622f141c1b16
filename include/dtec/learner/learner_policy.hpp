#pragma once
/// The paper's learners on the DTEC environment: CDDPG, PER-CDDPG and
/// FPER-CDDPG learn continually (every slot of Algorithm 1: act with
/// exploration, execute, store, update), offline DDPG trains on the twin
/// data of the first rounds and then executes frozen.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dtec/agent/ddpg.hpp"
#include "dtec/learner/action_mapping.hpp"
#include "dtec/model/fairness.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"
#include "dtec/oracle/expected_reward.hpp"
#include "dtec/oracle/oracle.hpp"
#include "dtec/oracle/risk_planner.hpp"
#include "dtec/policy/policy.hpp"
#include "dtec/policy/policy_info.hpp"

namespace dtec::learner {

/// A DDPG agent on the DTEC environment; which learner (its name, replay and
/// whether it trains offline) comes from its registry row.
class LearnerPolicy final : public policy::Policy {
public:
  /// The actor's output size comes from the profile's action space.
  LearnerPolicy(const policy::PolicyInfo& info, const Config& config, const AgentConfig& agent,
                int state_dim, std::uint64_t seed);

  /// The registry's factory of every learner row: the agent profile with
  /// its replay sized to what the run can fill.
  static std::unique_ptr<policy::Policy> make(const policy::PolicyInfo& info, const Config& config,
                                              const policy::PolicyOptions& options);
  /// The registry's memory estimate of every learner row (replay and networks).
  static std::size_t bytes(const policy::PolicyInfo& info, const Config& config,
                           const policy::PolicyOptions& options);

  std::string_view name() const override { return name_; }
  /// μ(s) of the current observation, mapped to an allocation by the
  /// profile's action space.
  void decide(const policy::DecisionContext& context, model::Allocation& out) override;
  /// Algorithm 1, lines 6–22 for one slot (only act and execute once frozen).
  policy::StepResult step(policy::Environment& env) override;
  /// Offline DDPG: trains on offline_rounds rounds of twin data, then freezes.
  void prepare(const Config& config, std::shared_ptr<const gaze::AttentionTrace> trace,
               std::uint64_t seed) override;

  void save(std::ostream& out) const override;
  void load(std::istream& in) override;
  /// While training (docs/learning.md, "Greedy and executed reward").
  bool explores() const override { return training_; }
  /// While training: the greedy action's allocation in the slot just explored.
  const model::Allocation* greedy_allocation() const override {
    return training_ ? &greedy_allocation_ : nullptr;
  }

  bool training() const { return training_; }
  agent::DdpgAgent& agent() { return agent_; }
  const agent::DdpgAgent& agent() const { return agent_; }

  /// Checks the networks are finite (agent::DivergenceError if not), then
  /// the mean critic loss and |δ| since the last call (0 if no update ran).
  policy::RoundStats on_round_end() override;

private:
  policy::StepResult learn_step(policy::Environment& env);
  /// gradient_steps updates, their statistics into stats_.
  void train();
  /// The twin's view of the slot about to execute: the action mapping's
  /// where it read one (guided, residual), else read into twin_view_.
  const model::SlotConditions& slot_view(const policy::DecisionContext& context);
  /// dt-opt's plan at its planned risk on `view`: the mapping's where it
  /// solved one (residual), else solved into baseline_allocation_.
  const model::Allocation& dt_opt_plan(const model::SlotConditions& view);
  /// reward_source = twin_hindsight: labels and stores the round's pending
  /// transitions on the twin's bias estimates after the round's feedback.
  void store_pending(const policy::DecisionContext& context);

  /// One transition of the current round, held until its label is known.
  struct PendingSlot {
    std::vector<float> state, action, next_state;
    bool terminated = false;
    model::SlotConditions view;      ///< the twin's view when the slot was decided
    model::Allocation executed, baseline;
    model::HorizonFairness fairness; ///< the twin's hfQoE horizon before the slot
    PendingSlot(int state_dim, int action_dim, const Config& config);
  };

  std::string name_;
  bool offline_;
  LearnerConfig learner_;
  model::SystemParams params_;
  model::Allocation greedy_allocation_;
  std::vector<float> greedy_action_;
  oracle::ExpectedReward twin_expected_;  ///< reward_source = twin_expected, reward_baseline
  model::SlotConditions twin_view_;
  oracle::RiskPlanner baseline_planner_;  ///< reward_baseline = dt_opt: dt-opt's solver
  std::vector<double> baseline_risks_;    ///< dt-opt's planned risk, per user
  model::Allocation baseline_allocation_;
  model::Allocation executed_allocation_;
  ActionMapping mapping_;
  agent::DdpgAgent agent_;
  bool training_ = true;
  std::vector<float> state_, action_;
  policy::RoundStats stats_;
  std::vector<PendingSlot> pending_;  ///< twin_hindsight: one per slot of a round
  std::size_t pending_count_ = 0;
  /// The environment the pending slots ran in.
  const policy::DecisionContext* env_ = nullptr;
};

}  // namespace dtec::learner
