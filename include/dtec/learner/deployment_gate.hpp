#pragma once
/// The deployment gate (agent.PROFILE.deployment = "gated", docs/learning.md
/// "Deployment gate"): each slot, a learner executes either its own action
/// or dt-opt's planned allocation, and the gate picks which from a paired
/// test of the two plans' measured outcomes.
///
/// Why: where the twin is right, dt-opt's plan is as good as any (a learner
/// can at best match it, and its exploration costs); where the twin is
/// wrong, a learner taught by the world can beat it. The gate executes
/// dt-opt's plan until the learner's measures better, so a learner costs
/// little where it has nothing to add and pays where it has.
///
/// The statistic: each slot's outcome relative to dt-opt's plan priced at
/// the slot's measured gains, y = r_world(executed) − r13(plan, measured),
/// the dt_opt_measured label (a control variate: a deep fade lowers both
/// terms alike). Per round, d = mean y of the slots that executed the
/// learner's action − mean y of those that executed the plan; the second
/// term cancels what the measured pricing gets wrong about the plan (the
/// lagging attention, the CPU's contention). A share gate_probe_share of
/// the slots always executes the plan the gate did not pick, drawn from the
/// gate's own stream, so both terms stay measured every round.
///
/// The decision, at each round's end, over the last gate_window_rounds
/// values of d (PairedRounds, from half of them on): closed, it opens when
/// the 95% confidence interval of their mean lies above 0; open, it closes
/// when their mean falls to 0 or below.
#include <cstdint>
#include <iosfwd>

#include "dtec/config/agent_config.hpp"
#include "dtec/learner/paired_rounds.hpp"
#include "dtec/learner/reward_label.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"
#include "dtec/oracle/oracle.hpp"

namespace dtec::learner {

class DeploymentGate {
public:
  DeploymentGate(const LearnerConfig& learner, const model::SystemParams& params,
                 std::uint64_t seed);

  /// This slot: whether the learner's own action executes (else dt-opt's plan).
  bool learner_executes();
  /// The executed slot's outcome, for the test (its measured gains and
  /// physical reward filled in; where the learner's label waits for the
  /// round's end, then, on the view its label prices). Allocates nothing.
  void record(const DecidedSlot& slot);
  /// The round's end: its d into the window, then the decision.
  void end_round();

  bool open() const { return test_.taken(); }
  /// The window's mean of d and the half-width of its 95% CI (0 and NaN
  /// with fewer than two values).
  double mean_advantage() const { return test_.mean(); }
  double advantage_ci95() const { return test_.ci95(); }

  void save(std::ostream& out) const;
  void load(std::istream& in);

private:
  oracle::SlotEvaluator evaluator_;
  model::SlotConditions scratch_;
  PairedRounds test_;  ///< taken: open; arm 0 the learner's action, 1 dt-opt's plan
};

}  // namespace dtec::learner
