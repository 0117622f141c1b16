#pragma once
/// Which channel belief a learner with one of its own plans on
/// (docs/learning.md, "The learner's own channel belief"): the DTEC twin's,
/// until dt-opt's plan on the learner's own belief measures better than
/// dt-opt's plan on the twin, both priced in hindsight on every slot.
///
/// Why: a belief that predicts the measured gains better can still plan
/// worse (the log score that picks it weighs the bulk of the distribution,
/// a plan is decided by its deep-fade tail). The selector asks the question
/// that matters, directly: on the slot's measured gains and rate biases
/// (eq. 13, as the dt_opt_measured label prices), which of the two plans
/// would have scored more? Both are priced on every slot, executed or not,
/// so it costs no exploration; the two share everything but the channel
/// belief, so what the hindsight pricing gets wrong about a plan (the
/// lagging attention, the CPU's contention) is nearly the same for both.
///
/// The decision is the deployment gate's rule on d = this round's mean of
/// r13(own plan) − r13(twin plan): over the last gate_window_rounds rounds
/// (from half of them on), trusted once the 95% confidence interval of
/// their mean lies above 0, untrusted again once the mean falls to 0 or
/// below. Trusted, the learner's view (BeliefView) is its own belief and
/// the dt_opt baseline (the plan a closed gate executes and tests the
/// learner against) is dt-opt's plan on it; untrusted, both are the twin's.
#include <cstddef>
#include <iosfwd>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/learner/belief_view.hpp"
#include "dtec/learner/planned_risk.hpp"
#include "dtec/learner/reward_label.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/oracle/oracle.hpp"
#include "dtec/policy/decision_context.hpp"

namespace dtec::learner {

class PlanSelector {
public:
  PlanSelector(const Config& config, const LearnerConfig& learner);

  /// A new run (slot 0): untrusted, its window empty.
  void reset();
  /// dt-opt's planned allocations of context's slot on the twin's view and
  /// on `belief`'s own, into slot.twin_plan and slot.own_plan, with
  /// slot.own_belief and slot.own_trusted set. Allocates nothing.
  void plan(const policy::DecisionContext& context, const BeliefView& belief,
            const oracle::Admission* admission, DecidedSlot& slot);
  /// The slot's hindsight difference, once its measured gains are filled in
  /// (where the label waits for the round's end, on the view it prices).
  void record(const DecidedSlot& slot);
  /// The round's end: its d into the window, then the decision.
  void end_round();

  bool trusts_own() const { return trusted_; }
  /// The window's mean of d and the half-width of its 95% CI.
  double mean_advantage() const { return mean_; }
  double advantage_ci95() const { return ci95_; }

  void save(std::ostream& out) const;
  void load(std::istream& in);

private:
  PlannedRiskSolve twin_, own_;
  model::SlotConditions view_;
  oracle::SlotEvaluator evaluator_;
  model::SlotConditions scratch_;
  std::size_t window_;
  bool trusted_ = false;
  double sum_ = 0;
  long long count_ = 0;
  std::vector<double> window_d_;  ///< ring of the last window_ rounds' d
  std::size_t next_ = 0, filled_ = 0;
  double mean_ = 0, ci95_ = 0;
};

}  // namespace dtec::learner
