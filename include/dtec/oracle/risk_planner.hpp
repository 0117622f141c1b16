#pragma once
/// Controllers that maximise the expected reward of the slot over its
/// fading (docs/oracle.md, "Causal bound and dt-opt"): what the best policy
/// that does not see the current fading can do.
///
/// Method: a miss risk q turns the unknown gain into a known one, the gain
/// h_q that the fading exceeds with probability 1 − q (the quantile of the
/// known conditions' model::FadingDistribution; −ln(1 − q) for Rayleigh). The full-knowledge solver (SlotOracle) at gains
/// h_q gives the best allocation that misses each user with probability at
/// most q; its exact expected reward (ExpectedReward) prices that risk. The
/// planner searches q over a grid (one q for all users, then, optionally,
/// one user at a time) and the fallback allocations it is given (the 2K
/// baseline's), and keeps the one of highest expected reward.
#include <memory>
#include <span>
#include <vector>

#include "dtec/baseline/two_k_average.hpp"
#include "dtec/config/config.hpp"
#include "dtec/model/fairness.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"
#include "dtec/oracle/expected_reward.hpp"
#include "dtec/oracle/fair_admission.hpp"
#include "dtec/oracle/oracle.hpp"
#include "dtec/policy/policy.hpp"
#include "dtec/policy/policy_info.hpp"

namespace dtec::oracle {

struct RiskPlannerOptions {
  /// The miss risks searched, each one convex solve per slot.
  std::vector<double> miss_risks{3e-4, 1e-3, 2e-3, 5e-3, 1.5e-2, 5e-2};
  /// After the common risk, try every risk for one user at a time (K·|grid|
  /// more solves): the causal bound does, dt-opt does not.
  bool per_user_risks = false;
  /// Hand the hfQoE horizon to the solver too (its hfQoE search runs on
  /// every solve); otherwise only the expected reward prices hfQoE, when it
  /// compares the candidates.
  bool hfqoe_in_solver = false;
  /// The hfQoE term in the expected reward (summed over delivery outcomes).
  double prune_probability = 1e-9;
};

/// What the last plan() chose.
struct RiskPlanStats {
  double expected_reward = 0;  ///< E[eq. 13] of the returned allocation
  double miss_risk = 0;        ///< user 0's risk in the best solve (−1: a fallback won)
  int solves = 0;              ///< convex problems solved
};

class RiskPlanner {
public:
  RiskPlanner(const model::SystemParams& params, const OracleOptions& oracle_options,
              RiskPlannerOptions options);

  /// The allocation of highest expected reward for the slot `known`
  /// describes (tiles and bias fractions; its gains are not read), hfQoE
  /// from `fairness` plus this slot; `fallbacks` are also candidates.
  /// `admission`: the users every solve must serve (SlotOracle::solve).
  /// Allocates nothing.
  void plan(const model::SlotConditions& known, const model::HorizonFairness* fairness,
            std::span<const model::Allocation* const> fallbacks, model::Allocation& out,
            const Admission* admission = nullptr);
  const RiskPlanStats& stats() const { return stats_; }

  /// One solve at a miss risk per user (`miss_risks`, each in (0, 1)): the
  /// best allocation that misses user k with probability at most q_k on
  /// `known`'s tiles and biases (the guided learners' action space,
  /// learner/action_mapping.hpp). Allocates nothing.
  void solve_at(const model::SlotConditions& known, std::span<const double> miss_risks,
                model::Allocation& out, const Admission* admission = nullptr);

private:
  /// Per user, the largest miss risk `admission` allows (1, or its
  /// overdue_miss_risk for an overdue user).
  void take_admission(const Admission* admission);
  /// Copies the tiles and bias fractions of `known` into at_risk_.
  void take_conditions(const model::SlotConditions& known);
  /// Solves at planned_risk_ capped by risk_cap_ into `out`; again
  /// at the overloaded caps if the caps leave a required user refused or a
  /// deferred one out (the cell is overloaded).
  void solve_capped(const model::SlotConditions& known, const model::HorizonFairness* fairness,
                    model::Allocation& out, const Admission* admission);
  /// Solves at the risks in risk_index_ and keeps the result if better.
  void try_risks(const model::SlotConditions& known, const model::HorizonFairness* fairness,
                 model::Allocation& out, const Admission* admission);
  /// Copies `candidate` to `out` (and its value to stats_) if its expected
  /// reward beats the best so far.
  void keep_if_better(const model::SlotConditions& known, const model::HorizonFairness* fairness,
                      const model::Allocation& candidate, double miss_risk,
                      model::Allocation& out);

  model::SystemParams params_;
  RiskPlannerOptions options_;
  SlotOracle solver_;
  ExpectedReward expected_;
  model::SlotConditions at_risk_;
  model::Allocation candidate_;
  std::vector<int> risk_index_;    ///< per user, into miss_risks
  std::vector<double> risk_cap_;   ///< per user, the admission's largest miss risk
  std::vector<double> overloaded_cap_;  ///< the same in an overloaded cell
  std::vector<double> planned_risk_;  ///< per user, the risk of the solve at hand
  RiskPlanStats stats_;
  double best_ = 0;
};

/// The two policies on a RiskPlanner; they differ only in what they know.
/// - `--algorithm causal`, the causal upper bound (built with the world's
///   truth): the slot's true tiles and bias fractions and the channel's
///   distribution of the fading given the past (world().conditions());
///   risks searched in common and per user. A bound, not deployable.
/// - `--algorithm dt-opt`, the deployable DT controller (built without it):
///   the user twins' predicted tiles, the DTEC's bias estimates and the
///   fading the twin believes (twin().conditions()); one planned risk,
///   baseline.dt_opt_miss_risk.
/// Both read the hfQoE history of the QoE the users experienced (the
/// context's fairness(): the DTEC learns each slot's delivery from the
/// users' acknowledgements) and keep the 2K allocation as a candidate.
class ExpectedRewardPolicy final : public policy::Policy {
public:
  /// dt-opt: decides on the twin.
  explicit ExpectedRewardPolicy(const Config& config);
  /// The causal bound: decides on `truth`'s world, which must outlive it.
  ExpectedRewardPolicy(const Config& config, const policy::WorldTruth& truth);
  std::string_view name() const override;
  void decide(const policy::DecisionContext& context, model::Allocation& out) override;
  const RiskPlanStats& stats() const { return planner_.stats(); }

private:
  const policy::WorldTruth* world_;  ///< the causal bound's; nullptr for dt-opt
  RiskPlanner planner_;
  FairAdmission admission_;          ///< dt-opt's guarantee (the causal bound's is off)
  baseline::TwoKAverage twok_;
  model::SlotConditions known_;
  model::Allocation fallback_;
};

/// dt-opt's planner (its solver settings and planned risk), for the
/// learners that plan through it (learner/action_mapping.hpp).
RiskPlanner make_twin_planner(const Config& config);

/// The registry's factories of the two rows.
std::unique_ptr<policy::Policy> make_causal(const policy::PolicyInfo&, const Config& config,
                                            const policy::PolicyOptions&,
                                            const policy::WorldTruth& truth);
std::unique_ptr<policy::Policy> make_dt_opt(const policy::PolicyInfo&, const Config& config,
                                            const policy::PolicyOptions&);

}  // namespace dtec::oracle
