#pragma once
/// The reward a learner's critic learns for one slot (docs/learning.md,
/// "Reward source" and "Reward baseline"): a strategy chosen once, when the
/// learner is built, from agent.PROFILE.reward_source, and the dt_opt
/// baseline as a decorator around it (agent.PROFILE.reward_baseline).
/// - twin: eq. (13) in the twin, as executed (Algorithm 1).
/// - physical: eq. (13) in the world, as executed.
/// - twin_expected: the twin's reward integrated over the fading
///   (oracle::ExpectedReward) on the view the slot was decided on.
/// - twin_hindsight: the same, priced at the round's end on the bias
///   estimates that the round's own feedback gave.
/// - dt_opt baseline: minus the same expected reward of dt-opt's planned
///   allocation on that view (learner::PlannedRiskSolve).
/// - dt_opt_measured baseline: minus eq. (13) of that planned allocation on
///   the view with the slot's measured gains and rate biases. Behind the
///   deployment gate (DeploymentGate), a slot that executed dt-opt's plan
///   labels the learner's own unexecuted action by its eq. (13) on that
///   same measured view: the counterfactual label. Where the twin's
///   attention lags the world's by L slots, that label waits for the
///   round's end and prices both allocations with the tiles that the users'
///   reports of slot t + L carried, slot t's own (the last L slots of a
///   round keep the tiles they were decided on: their reports come with the
///   next round).
#include <memory>
#include <vector>

#include "dtec/config/agent_config.hpp"
#include "dtec/config/config.hpp"
#include "dtec/learner/planned_risk.hpp"
#include "dtec/model/fairness.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"
#include "dtec/oracle/oracle.hpp"
#include "dtec/policy/decision_context.hpp"

namespace dtec::learner {

/// One decided slot, as far as its label needs it; preallocated, reused.
struct DecidedSlot {
  model::SlotConditions view;       ///< the learner's view the slot was decided on
  /// A learner with a channel belief of its own (PlanSelector): dt-opt's
  /// plans on the twin's view and on that belief, and whether the selector
  /// trusted the belief for this slot. The dt_opt baseline is the trusted
  /// one's plan; without a belief of its own, dt-opt's plan on `view`.
  model::Allocation twin_plan, own_plan;
  bool own_belief = false, own_trusted = false;
  model::HorizonFairness fairness;  ///< the twin's hfQoE history before the slot
  model::Allocation executed;       ///< what was executed
  model::Allocation baseline;       ///< dt_opt baseline: dt-opt's planned allocation (above)
  /// The learner's own (exploring) allocation; `executed` too unless the
  /// deployment gate executed `baseline` instead, or its hfQoE guard
  /// dt-opt's own decision (proposal_executed false).
  model::Allocation proposed;
  bool proposal_executed = true;
  /// The gate's hfQoE guard executed dt-opt's decision: not one of the
  /// gate's randomised comparisons, so the gate does not record it.
  bool guarded = false;
  /// The plan selector's probe executed the plan it does not trust (the
  /// twin's or the own belief's): not one of the gate's comparisons either.
  bool plan_probe = false;
  int slot = 0;                     ///< the slot's index in the run (DecisionContext::slot)
  double twin_reward = 0;           ///< eq. (13) of the executed slot in the twin
  double physical_reward = 0;       ///< and in the world
  /// The slot's feedback: the measured h_k(t) and ρ_R,k (fractions).
  std::vector<double> measured_gain, measured_rate_bias;
  /// The transition, held while its label waits for the round's end.
  std::vector<float> state, action, next_state;
  bool terminated = false;
  DecidedSlot(const Config& config, int state_dim, int action_dim);
};

class RewardLabel {
public:
  virtual ~RewardLabel() = default;
  /// Whether value() prices the decision's view: the learner then fills
  /// the slot's view and fairness before decided().
  virtual bool prices_view() const { return false; }
  /// Whether labels are given at the round's end, after round_ended().
  virtual bool waits_for_round_end() const { return false; }
  /// Before the slot executes.
  virtual void decided(DecidedSlot& slot);
  /// At the round's end, with the context after the round's feedback,
  /// before value() (labels that wait only).
  virtual void round_ended(const policy::DecisionContext& context, DecidedSlot& slot);
  /// The reward the critic learns for the slot. Allocates nothing.
  virtual double value(const DecidedSlot& slot) = 0;
};

/// Eq. (13) of `a` on `slot`'s view with the slot's measured gains and rate
/// biases (its CPU biases stay the view's: under render contention the
/// measured one depends on the executed load), with the slot's hfQoE
/// history. `scratch` is sized for the users; allocates nothing.
double measured_reward(oracle::SlotEvaluator& evaluator, model::SlotConditions& scratch,
                       const DecidedSlot& slot, const model::Allocation& a);

/// The label of `learner` (source, then the baseline around it), for a
/// twin configured by `twin`. `planned` must outlive it.
std::unique_ptr<RewardLabel> make_reward_label(const LearnerConfig& learner,
                                               const model::SystemParams& params,
                                               const TwinConfig& twin, PlannedRiskSolve& planned);

}  // namespace dtec::learner
