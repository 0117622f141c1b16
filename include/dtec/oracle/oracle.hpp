#pragma once
/// The full-knowledge per-slot oracle: the upper bound every learner is read
/// against (docs/oracle.md). For the slot about to execute it sees the
/// physical truth (model::SlotConditions from world::PhysicalWorld::
/// conditions: tiles, channel gains, true rate and CPU biases) and
/// chooses r_{k,1}, r_{k,2}, B_k, f_k for all users to maximise that slot's
/// reward (eq. 13) under Σ B_k ≤ B_max, Σ f_k ≤ f_max and the resolution
/// ranges. It is myopic: one slot at a time, with the hfQoE horizon's state
/// as it stands; an upper bound per slot, not over a run.
///
/// Method: for a fixed choice of which users are served and which are held
/// at QoE_th, the problem is convex in (ln r, ln B, ln f) and solved exactly
/// by a Lagrangian decomposition over the two budgets (prices λ for
/// bandwidth, θλ for CPU; per-user closed-form least cost and a 2-variable
/// Newton). The discrete choices are searched by branch and bound with the
/// Lagrangian bound (a local search first when not every user fits); the
/// hfQoE term is evaluated exactly on every candidate and, when its penalty
/// is paid, searched locally.
#include <memory>
#include <string_view>
#include <vector>

#include "dtec/baseline/policy.hpp"
#include "dtec/config/config.hpp"
#include "dtec/policy/decision_context.hpp"
#include "dtec/gaze/tile_counts.hpp"
#include "dtec/model/fairness.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"

namespace dtec::oracle {

/// Evaluates an allocation under a slot's conditions with the function the
/// physical world uses (model::evaluate_slot), with eq. 13's reward. The
/// hfQoE term comes from a horizon state plus this slot, on a preallocated
/// scratch copy: nothing allocates after construction.
class SlotEvaluator {
public:
  /// Sized for params.users(); the scratch horizon has the configured shape.
  explicit SlotEvaluator(const model::SystemParams& params);

  /// Reward (eq. 13) of `a` under `truth` (any BiasUnit); without
  /// `fairness` the hfQoE penalty is 0.
  double reward(const model::SlotConditions& truth, const model::Allocation& a,
                const model::HorizonFairness* fairness);
  /// hfQoE after adding one slot with per-user QoE `qoe` to `fairness`.
  double hfqoe_after(const model::HorizonFairness& fairness, const std::vector<double>& qoe);

  const model::SlotOutcome& outcome() const { return outcome_; }  ///< of the last reward()
  double hfqoe() const { return hfqoe_; }                          ///< of the last reward()
  int hfqoe_penalty() const { return hfqoe_penalty_; }             ///< of the last reward()
  /// Σ QoE − ϖ1·Σ q^QoE of the last reward(): the reward without the hfQoE term.
  double reward_without_hfqoe() const;

private:
  model::SystemParams params_;
  model::SlotOutcome outcome_;
  model::HorizonFairness scratch_;
  std::vector<double> qoe_;
  double hfqoe_ = 1;
  int hfqoe_penalty_ = 0;
};

/// Tuning of the oracle's search (defaults are what the docs measure).
struct OracleOptions {
  /// Convex solves the branch and bound may spend beyond the first; when it
  /// runs out the best allocation found is returned and stats().proven is false.
  int max_search_solves = 32;
  /// When the best candidate pays the hfQoE penalty, search for one that
  /// avoids it: lowered resolutions, then a local search over shares.
  bool hfqoe_search = true;
  /// Allocations that local search may evaluate.
  int max_hfqoe_evaluations = 1000;
  /// Also allow a user the 2K baseline's stream (r = twok_resolution at every
  /// level, outside the adaptive ranges at levels 1 and 3), so that the
  /// oracle bounds avg2k slot by slot too. Off: the resolution ranges
  /// only (what a learner's action space covers).
  bool twok_stream = false;
  /// The 2K stream's resolution (baseline.twok_resolution; OraclePolicy sets it).
  double twok_resolution = 4.0 / 9.0;
};

/// Whom a solve must serve, and whom it may not: the fairness guarantee's
/// explicit admission (docs/fairness.md). Three tiers of users:
/// - `required` (the first `count` entries, in priority order: by `tier`,
///   lower first, and within a tier the cheapest at its lowest resolutions
///   first, so that as many fit as can): the solve admits each in turn if
///   it fits, together with the users admitted before it, at the lowest
///   resolutions (the solver's own fit test), and serves every admitted
///   user; a required user that does not fit is refused (kept out of this
///   slot);
/// - `deferred` (the first `deferred_count` entries): kept out of this slot
///   when the admitted users and every user in neither list do not all fit
///   at the lowest resolutions, so that the cell's room goes to the users
///   in neither list first; otherwise served or not as the reward decides;
/// - everyone else: served or not as the reward decides.
/// Sized once: building one allocates nothing.
struct Admission {
  std::vector<int> required;  ///< capacity K; the first `count` are in use
  std::vector<int> tier;      ///< of required[i]: lower is admitted first; < 0: overdue
  int count = 0;
  std::vector<int> deferred;  ///< capacity K; the first `deferred_count` are in use
  int deferred_count = 0;
  /// The miss risk a planner plans an overdue user (tier < 0) for at most
  /// (oracle::RiskPlanner): its last chance within the starvation bound;
  /// in an overloaded cell, where that would cost other users their turn,
  /// the larger `overloaded_miss_risk`.
  double overdue_miss_risk = 1;
  double overloaded_miss_risk = 1;
  explicit Admission(int users = 0)
      : required(static_cast<std::size_t>(users), 0),
        tier(static_cast<std::size_t>(users), 0),
        deferred(static_cast<std::size_t>(users), 0) {}
};

/// What the last solve did.
struct OracleStats {
  int convex_solves = 0;    ///< convex problems solved (each a full decomposition)
  int candidates = 0;       ///< allocations evaluated under the truth
  bool proven = false;      ///< the bound certifies the reward without hfQoE optimal
  double reward = 0;        ///< eq. 13 of the returned allocation
  double upper_bound = 0;   ///< Lagrangian bound on Σ QoE − ϖ1·Σ q^QoE
  double hfqoe = 1;         ///< hfQoE after the returned allocation
  int served = 0;           ///< users given resources
  int lifted = 0;           ///< users held at QoE_th by a floor
  int twok = 0;             ///< users given the 2K stream (OracleOptions::twok_stream)
  int admitted = 0;         ///< required users admitted (Admission)
  int refused = 0;          ///< required users refused: they did not fit
  int deferred = 0;         ///< deferred users kept out (Admission)
};

/// Solves one slot's problem. Sized for params.users(); solve() does not
/// allocate.
class SlotOracle {
public:
  /// Copies `params`; sizes every buffer for params.users().
  explicit SlotOracle(const model::SystemParams& params, const OracleOptions& options = {});
  ~SlotOracle();
  SlotOracle(const SlotOracle&) = delete;
  SlotOracle& operator=(const SlotOracle&) = delete;

  /// The allocation that maximises eq. 13 for `truth` (biases as
  /// fractions, model::BiasUnit::kFraction, as the physical world gives
  /// them), written to `out`; hfQoE from `fairness` plus this slot
  /// (nullptr: no hfQoE term). With `admission`, the admitted users are
  /// served and the refused ones kept out (Admission); nullptr: none.
  void solve(const model::SlotConditions& truth, const model::HorizonFairness* fairness,
             model::Allocation& out, const Admission* admission = nullptr);
  /// What the last solve() did.
  const OracleStats& stats() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The oracle as a policy ("--algorithm oracle"): reads the world's truth
/// of the slot (`truth`, given at construction), which no deployable policy
/// may see, and the experienced hfQoE history of the context.
class OraclePolicy final : public baseline::Policy {
public:
  /// For `config`'s system; the 2K stream's resolution from config.baseline.
  /// `truth` must outlive the policy.
  OraclePolicy(const Config& config, const policy::WorldTruth& truth,
               const OracleOptions& options = {});
  std::string_view name() const override { return "oracle"; }
  /// The oracle's allocation for the slot `context` executes next, from
  /// the truth's world().conditions() (no allocation).
  void decide(const policy::DecisionContext& context, model::Allocation& out) override;
  /// What the last decide() did.
  const OracleStats& stats() const { return oracle_.stats(); }

private:
  const policy::WorldTruth* world_;
  model::SystemParams params_;
  SlotOracle oracle_;
  model::SlotConditions truth_;
};

}  // namespace dtec::oracle
