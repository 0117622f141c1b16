#pragma once
/// What a DDPG learner's actor outputs, and how that becomes the slot's
/// allocation (docs/learning.md, "Action spaces"). The agent sees only
/// vectors in [−1, 1]; this is the one place that gives them a meaning.
/// - direct: the paper's 4K values (DtecEnv::map_action).
/// - guided: K values, one miss risk per user on a log scale over
///   guided_miss_risk_range; dt-opt's solver (oracle::RiskPlanner::solve_at)
///   turns them into resolutions and shares on the twin's view of the slot.
///   Every action respects the deadline at its risk: exploring costs little.
/// - residual: 4K values added to dt-opt's planned allocation (its solve at
///   baseline.dt_opt_miss_risk, learner::PlannedRiskSolve) written as 4K
///   values (DtecEnv::action_of), then mapped as direct. The actor starts at
///   zero (actor_start), so the learner starts as dt-opt and learns a
///   correction.
/// With `[fairness] mode = "guarantee"` the guided and residual spaces solve
/// with dt-opt's admission (oracle::FairAdmission): the users it requires
/// are served. The direct space has no solve to admit in; a learner refuses
/// that combination (docs/fairness.md).
#include <span>
#include <vector>

#include "dtec/agent/ddpg.hpp"
#include "dtec/config/agent_config.hpp"
#include "dtec/config/config.hpp"
#include "dtec/learner/belief_view.hpp"
#include "dtec/learner/planned_risk.hpp"
#include "dtec/policy/decision_context.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"
#include "dtec/oracle/risk_planner.hpp"

namespace dtec::learner {

class ActionMapping {
public:
  /// `planned` is the learner's dt-opt plan at the planned risk (residual's
  /// base); `belief`, the view the guided and residual spaces solve on.
  /// Both must outlive the mapping.
  ActionMapping(const Config& config, const LearnerConfig& learner, PlannedRiskSolve& planned,
                const BeliefView& belief);

  /// The actor's output size for `users` users.
  static int dim_for(ActionSpace space, int users);
  /// How the actor begins in `space`: residual starts at zero and warms up
  /// around it (uniform corrections would undo dt-opt); the others as the
  /// agent's defaults. Derived, never written into the configuration.
  static agent::ActorStart actor_start(ActionSpace space);

  ActionSpace space() const { return space_; }
  int dim() const { return dim_; }

  /// A new slot: reads what it needs (guided: the twin's view; residual:
  /// dt-opt's allocation) and starts the planned-risk solve's slot. Once
  /// per slot, before map().
  void begin_slot(const policy::DecisionContext& context);
  /// The actor output → the allocation, for the slot begin_slot() read.
  /// Allocates nothing.
  void map(const policy::DecisionContext& context, std::span<const float> action,
           model::Allocation& out);

  /// guided: the miss risk that actor value `a` stands for.
  double miss_risk(float a) const;

  /// The learner's view of the slot begin_slot() read (guided, residual),
  /// or nullptr (direct reads none). Lets the learner price the slot
  /// without building the view a second time.
  const model::SlotConditions* planning_view() const {
    return space_ == ActionSpace::kDirect ? nullptr : &view_;
  }
  /// The fairness guarantee's admission of the slot begin_slot() read.
  const oracle::Admission* admission() const { return admission_; }
private:
  ActionSpace space_;
  int dim_;
  double log_risk_lo_, log_risk_hi_;
  oracle::RiskPlanner planner_;          ///< guided: dt-opt's solver at the actor's risks
  oracle::FairAdmission fair_;           ///< the fairness guarantee's admission (guided, residual)
  const oracle::Admission* admission_ = nullptr;  ///< of the slot begin_slot() read
  PlannedRiskSolve& planned_;            ///< residual: the base it corrects
  const BeliefView& belief_;             ///< the view it solves on
  model::SlotConditions view_;           ///< the learner's view (BeliefView) of the slot
  std::vector<float> base_action_, total_;
  std::vector<double> risks_;
  int slot_ = -1;                        ///< the slot begin_slot() read
};

}  // namespace dtec::learner
