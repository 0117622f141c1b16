#pragma once
/// Which channel belief a learner with one of its own plans on
/// (docs/learning.md, "The learner's own channel belief"): the DTEC twin's,
/// until dt-opt's plan on the learner's own belief, executed on a share of
/// the slots, measures better than dt-opt's plan on the twin.
///
/// Why: a belief that predicts the measured gains better can still plan
/// worse (the log score that picks it weighs the bulk of the distribution,
/// a plan is decided by its deep-fade tail), and pricing the two plans in
/// hindsight on the measured gains does not settle it either: under Rician
/// fading with blockage that pricing preferred the fitted belief's plan,
/// which executed scored less (docs/learning.md). So the selector executes
/// both: of the slots that execute dt-opt's plan behind the gate, a share
/// gate_probe_share executes the plan it does not trust (plan_probe), drawn
/// from its own stream, and it compares their outcomes as the gate does,
/// y = r_world(executed) − r13(twin's plan, measured), a control variate
/// that a deep fade lowers alike.
///
/// The decision is the gate's rule (PairedRounds) on d = this round's mean
/// y of the slots that executed the own belief's plan − that of the twin's
/// plan's: over the last gate_window_rounds rounds (from half of them on),
/// trusted once the 95% confidence interval of their mean lies above 0,
/// untrusted again once the mean falls to 0 or below. Trusted, the learner's view
/// (BeliefView) is its own belief and the dt_opt baseline (the plan a
/// closed gate executes and tests the learner against) is dt-opt's plan on
/// it; untrusted, both are the twin's.
#include <cstdint>
#include <iosfwd>

#include "dtec/config/config.hpp"
#include "dtec/learner/belief_view.hpp"
#include "dtec/learner/paired_rounds.hpp"
#include "dtec/learner/planned_risk.hpp"
#include "dtec/learner/reward_label.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/oracle/oracle.hpp"
#include "dtec/policy/decision_context.hpp"

namespace dtec::learner {

class PlanSelector {
public:
  PlanSelector(const Config& config, const LearnerConfig& learner, std::uint64_t seed);

  /// A new run (slot 0): untrusted, its window empty.
  void reset();
  /// dt-opt's planned allocations of context's slot on the twin's view and
  /// on `belief`'s own, into slot.twin_plan and slot.own_plan, with
  /// slot.own_belief and slot.own_trusted set. Allocates nothing.
  void plan(const policy::DecisionContext& context, const BeliefView& belief,
            const oracle::Admission* admission, DecidedSlot& slot);
  /// This slot: whether a slot that executes dt-opt's plan executes the
  /// untrusted one instead (a draw every slot, executed or not).
  bool probes() { return test_.probe(); }
  /// The executed slot's outcome, if it executed one of the two plans (its
  /// measured gains and physical reward filled in; where the label waits for
  /// the round's end, on the view it prices). Allocates nothing.
  void record(const DecidedSlot& slot);
  /// The round's end: its d into the window, then the decision.
  void end_round();

  bool trusts_own() const { return test_.taken(); }
  /// The window's mean of d and the half-width of its 95% CI.
  double mean_advantage() const { return test_.mean(); }
  double advantage_ci95() const { return test_.ci95(); }

  void save(std::ostream& out) const;
  void load(std::istream& in);

private:
  PlannedRiskSolve twin_, own_;
  model::SlotConditions view_;
  oracle::SlotEvaluator evaluator_;
  model::SlotConditions scratch_;
  PairedRounds test_;  ///< taken: trusted; arm 0 the own belief's plan, 1 the twin's
};

}  // namespace dtec::learner
