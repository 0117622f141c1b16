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
///   baseline.dt_opt_miss_risk) written as 4K values (DtecEnv::action_of),
///   then mapped as direct. The actor starts at zero, so the learner starts
///   as dt-opt and learns a correction.
#include <span>
#include <vector>

#include "dtec/config/agent_config.hpp"
#include "dtec/config/config.hpp"
#include "dtec/policy/decision_context.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"
#include "dtec/oracle/risk_planner.hpp"

namespace dtec::learner {

class ActionMapping {
public:
  ActionMapping(const Config& config, const LearnerConfig& learner);

  /// The actor's output size for `users` users.
  static int dim_for(ActionSpace space, int users);
  /// The agent settings the action space needs: residual starts its actor
  /// at zero and warms up around it (uniform corrections would undo dt-opt).
  static AgentConfig adapt(AgentConfig agent);

  ActionSpace space() const { return space_; }
  int dim() const { return dim_; }

  /// Reads what the slot about to execute needs (guided: the twin's view;
  /// residual: dt-opt's allocation). Once per slot, before map().
  void begin_slot(const policy::DecisionContext& context);
  /// The actor output → the allocation, for the slot begin_slot() read.
  /// Allocates nothing.
  void map(const policy::DecisionContext& context, std::span<const float> action,
           model::Allocation& out);

  /// guided: the miss risk that actor value `a` stands for.
  double miss_risk(float a) const;

  /// The twin's view of the slot begin_slot() read (guided, residual), or
  /// nullptr (direct reads none). Lets the learner price the slot without
  /// building the view a second time.
  const model::SlotConditions* twin_view() const {
    return space_ == ActionSpace::kDirect ? nullptr : &twin_view_;
  }
  /// residual: dt-opt's allocation at baseline.dt_opt_miss_risk for that
  /// slot; nullptr otherwise.
  const model::Allocation* dt_opt_allocation() const {
    return space_ == ActionSpace::kResidual ? &base_ : nullptr;
  }

private:
  ActionSpace space_;
  int dim_;
  double log_risk_lo_, log_risk_hi_;
  oracle::RiskPlanner planner_;          ///< dt-opt's solver
  model::SlotConditions twin_view_;
  model::Allocation base_;
  std::vector<float> base_action_, total_;
  std::vector<double> risks_;
  std::vector<double> base_risks_;       ///< residual: dt-opt's planned risk, per user
  int slot_ = -1;                        ///< the slot begin_slot() read
};

}  // namespace dtec::learner
