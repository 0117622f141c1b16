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
#include "dtec/learner/async_learning.hpp"
#include "dtec/learner/action_mapping.hpp"
#include "dtec/learner/belief_view.hpp"
#include "dtec/learner/deployment_gate.hpp"
#include "dtec/learner/feedback_features.hpp"
#include "dtec/learner/plan_selector.hpp"
#include "dtec/learner/planned_risk.hpp"
#include "dtec/learner/reward_label.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"
#include "dtec/oracle/risk_planner.hpp"
#include "dtec/policy/policy.hpp"
#include "dtec/policy/policy_info.hpp"

namespace dtec::learner {

/// A DDPG agent on the DTEC environment; which learner (its name, replay and
/// whether it trains offline) comes from its registry row.
class LearnerPolicy final : public policy::Policy {
public:
  /// The actor's output size and how it begins come from the profile's
  /// action space (ActionMapping); `start` overrides the latter (tests).
  /// `state_dim` is the environment's (eq. 12); the networks see it and the
  /// profile's state features (FeedbackFeatures).
  LearnerPolicy(const policy::PolicyInfo& info, const Config& config, const AgentConfig& agent,
                int state_dim, std::uint64_t seed,
                std::optional<agent::ActorStart> start = std::nullopt);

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

  /// From now on its updates run on a thread of its own and it acts with
  /// the actor that thread last published (AsyncLearning); false for a
  /// frozen learner (offline DDPG), which has nothing to train.
  bool learn_asynchronously() override;
  double learner_lag_slots() const override { return async_ ? async_->lag_slots() : 0.0; }
  void decision_published() override {
    if (async_) async_->decision_published();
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
  /// Where this slot's decision is kept: the round's next pending slot if
  /// the label waits for the round's end, else the one reused slot.
  DecidedSlot& next_slot();
  /// The twin's view of the slot about to execute into `out`: the action
  /// mapping's where it read one (guided, residual), else read.
  void read_view(const policy::DecisionContext& context, model::SlotConditions& out) const;
  /// Labels and stores the round's pending transitions (labels that wait
  /// for the round's end), with the context after the round's feedback.
  void store_pending(const policy::DecisionContext& context);
  /// μ(s) with the agent's actor, or the one its training thread published.
  void act(std::span<const float> state, std::span<float> action);
  /// The exploring action, likewise.
  void explore(std::span<const float> state, std::span<float> action);
  /// The networks' state of `context`'s slot into `out`: its observation,
  /// then the profile's state features.
  void observe(const policy::DecisionContext& context, std::span<float> out);
  /// Into the replay, or staged for the training thread.
  void store(std::span<const float> state, std::span<const float> action, double reward,
             std::span<const float> next_state, bool terminated);

  std::string name_;
  bool offline_;
  LearnerConfig learner_;
  /// The channel belief of the learner's view (docs/learning.md).
  BeliefView belief_;
  PlannedRiskSolve planned_;      ///< dt-opt's plan on the learner's view: residual's base
  /// With a channel belief of its own: whether the learner plans on it.
  std::optional<PlanSelector> selector_;
  ActionMapping mapping_;
  FeedbackFeatures features_;
  std::unique_ptr<RewardLabel> label_;
  /// deployment = "gated", online learners: which plan each slot executes.
  std::optional<DeploymentGate> gate_;
  /// The gate's hfQoE guard (docs/learning.md, "Deployment gate"): dt-opt
  /// itself, with its 2K fallback, which is what keeps the constraint; it
  /// decides the slots whose measured hfQoE history is under guard_below_
  /// (only with a gate_hfqoe_margin above 0).
  std::optional<oracle::ExpectedRewardPolicy> guard_;
  double guard_below_ = 0;
  agent::DdpgAgent agent_;
  bool training_ = true;
  std::vector<float> state_, next_state_, action_, greedy_action_;
  model::Allocation greedy_allocation_;
  policy::RoundStats stats_;
  DecidedSlot current_;               ///< the slot, for labels given at once
  std::vector<DecidedSlot> pending_;  ///< labels that wait: one per slot of a round
  std::size_t pending_count_ = 0;
  /// The environment the pending slots ran in.
  const policy::DecisionContext* env_ = nullptr;
  int state_dim_;  ///< the networks' (the environment's and the features')
  std::size_t slots_per_round_;
  /// Learning on its own thread (null: in step()). Last, so that its thread
  /// stops before the agent it trains is destroyed.
  std::unique_ptr<AsyncLearning> async_;
};

}  // namespace dtec::learner
