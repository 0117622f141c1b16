// The oracle's solver (docs/oracle.md has the derivation): one slot's
// search, put together from its parts, each with its own state —
//   slot_problem.*        the set-up and the slot's per-user problems,
//   root_finding.hpp      bracket walk and Brent's method,
//   decomposition.*       the dual decomposition of one combination,
//   incumbent.*           candidates and the best one so far,
//   combination_search.*  greedy start, swap search, branch and bound,
//   hfqoe_search.*        the lowering and compass searches for hfQoE.
#include <algorithm>
#include <stdexcept>

#include "combination_search.hpp"
#include "decomposition.hpp"
#include "dtec/oracle/oracle.hpp"
#include "hfqoe_search.hpp"
#include "incumbent.hpp"
#include "slot_problem.hpp"

namespace dtec::oracle {

struct SlotOracle::Impl {
  detail::OracleSetup setup;
  detail::SlotProblem slot;
  detail::Combination combo;  ///< persists across slots (warm starts)
  detail::Incumbent incumbent;
  detail::SearchState search;
  detail::HfqoeSearch hfqoe;
  OracleStats stats;
  std::vector<int> order;            ///< admission scratch: required entries in admission order
  std::vector<double> bottom_cost;   ///< admission scratch: each entry's cost at the bottoms

  Impl(const model::SystemParams& params, const OracleOptions& options)
      : setup(params, options),
        slot(params.users()),
        combo(params.users()),
        incumbent(params),
        search(params.users(), options),
        hfqoe(params.users()),
        order(static_cast<std::size_t>(params.users()), 0),
        bottom_cost(static_cast<std::size_t>(params.users()), 0.0) {}

  /// The admission's required users, in priority order, each kept if it
  /// fits at the bottoms with those admitted before it (the same fit test
  /// as the search's); the rest are refused: not servable this slot. Then
  /// the deferred users are kept out too if the admitted users and all the
  /// others (neither required nor deferred) do not fit together.
  void admit(const Admission& admission, int& admitted, int& refused, int& deferred) {
    using namespace detail;
    const int users = setup.users;
    std::fill(combo.mode.begin(), combo.mode.end(), kOut);
    // Within a tier, the cheapest at the bottoms first (shares of both
    // budgets at equal prices): the most required users fit.
    for (int i = 0; i < admission.count; ++i) {
      const int k = admission.required[static_cast<std::size_t>(i)];
      order[static_cast<std::size_t>(i)] = i;
      if (slot.servable[k]) {
        bottom_point(slot.up[k], 1.0, combo.tmp[k]);
        bottom_cost[static_cast<std::size_t>(i)] = combo.tmp[k].e;
      } else {
        bottom_cost[static_cast<std::size_t>(i)] = kInf;
      }
    }
    // std::sort with the list position as the last key: a total order, and
    // no buffer (std::stable_sort may allocate one).
    std::sort(order.begin(), order.begin() + admission.count, [&](int a, int b) {
      const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
      if (admission.tier[ua] != admission.tier[ub]) return admission.tier[ua] < admission.tier[ub];
      if (bottom_cost[ua] != bottom_cost[ub]) return bottom_cost[ua] < bottom_cost[ub];
      return a < b;
    });
    for (int j = 0; j < admission.count; ++j) {
      const int k = admission.required[static_cast<std::size_t>(order[static_cast<std::size_t>(j)])];
      if (slot.required[k]) continue;  // listed twice: once is enough
      if (slot.servable[k]) {
        combo.mode[k] = kFree;
        if (fits(setup, slot, combo)) {
          slot.required[k] = 1;
          ++admitted;
          continue;
        }
        combo.mode[k] = kOut;
      }
      keep_out(k);
      ++refused;
    }
    if (admission.deferred_count == 0) return;
    std::fill(slot.deferred.begin(), slot.deferred.end(), 0);
    for (int i = 0; i < admission.deferred_count; ++i) {
      slot.deferred[admission.deferred[static_cast<std::size_t>(i)]] = 1;
    }
    for (int k = 0; k < users; ++k) {
      const bool others = slot.servable[k] && !slot.deferred[k];
      combo.mode[k] = slot.required[k] || others ? kFree : kOut;
    }
    if (fits(setup, slot, combo)) return;  // room for all: the reward decides
    for (int k = 0; k < users; ++k) {
      if (slot.deferred[k] && !slot.required[k] && slot.servable[k]) {
        keep_out(k);
        ++deferred;
      }
    }
  }

  /// User k is not servable this slot.
  void keep_out(int k) { slot.servable[k] = slot.liftable[k] = slot.servable2k[k] = 0; }

  void solve(const model::SlotConditions& truth, const model::HorizonFairness* fairness,
             model::Allocation& out, const Admission* admission) {
    using namespace detail;
    const int users = setup.users;
    const OracleOptions& opt = setup.opt;
    Incumbent& inc = incumbent;
    inc.reset();
    search.reset();
    combo.convex_solves = 0;
    combo.lambda = 0;
    prepare_slot(setup, truth, fairness, slot);
    std::fill(slot.required.begin(), slot.required.end(), 0);
    int admitted = 0, refused = 0, deferred = 0;
    if (admission) admit(*admission, admitted, refused, deferred);

    for (int k = 0; k < users; ++k) combo.mode[k] = slot.servable[k] ? kFree : kOut;
    const bool greedy = !fits(setup, slot, combo);
    if (greedy) greedy_start(setup, slot, combo, search);
    remember(setup, combo, search);
    if (!solve_combo(setup, slot, combo)) {
      // Cannot happen for a combination that fits; keep a valid answer anyway.
      std::fill(combo.mode.begin(), combo.mode.end(), kOut);
      solve_combo(setup, slot, combo);
    }
    consider(setup, slot, combo, inc);
    if (greedy) swap_search(setup, slot, combo, inc, search);
    branch_and_bound(setup, slot, combo, inc, search, inc.best_lambda, inc.best_theta,
                     inc.best_saturated);
    if (opt.hfqoe_search && fairness && inc.best_hf_penalty) {
      // The best candidate pays the hfQoE penalty: look for one that does not.
      save_seed_from_best(inc, hfqoe);
      lowering_search(setup, slot, combo, inc, hfqoe);
      compass_search(setup, slot, combo, inc, hfqoe, opt.max_hfqoe_evaluations);
    } else if (setup.psd && !inc.best_saturated) {
      // psd: the decomposition froze each user's spectral efficiency at its
      // own bandwidth (a fixed point, not the exact KKT point, which prices
      // bandwidth at dR/dB < R/B); a local search on the true reward
      // finishes the job.
      save_seed_from_best(inc, hfqoe);
      compass_search(setup, slot, combo, inc, hfqoe, opt.max_hfqoe_evaluations);
    }

    out.resolution = inc.best.resolution;  // same sizes: copy-assignment reuses storage
    out.bandwidth_hz = inc.best.bandwidth_hz;
    out.cpu_hz = inc.best.cpu_hz;
    stats = OracleStats{};
    stats.convex_solves = combo.convex_solves;
    stats.candidates = inc.candidates;
    stats.proven = search.proven;
    stats.reward = inc.best_reward;
    stats.upper_bound = search.upper_bound;
    stats.hfqoe = inc.best_hfqoe;
    stats.admitted = admitted;
    stats.refused = refused;
    stats.deferred = deferred;
    for (int k = 0; k < users; ++k) {
      stats.served += inc.best_mode[k] != kOut;
      stats.lifted += inc.best_mode[k] == kFloor;
      stats.twok += inc.best_mode[k] == kTwoK;
    }
  }
};

SlotOracle::SlotOracle(const model::SystemParams& params, const OracleOptions& options)
    : impl_(std::make_unique<Impl>(params, options)) {}

SlotOracle::~SlotOracle() = default;

void SlotOracle::solve(const model::SlotConditions& truth, const model::HorizonFairness* fairness,
                       model::Allocation& out, const Admission* admission) {
  const int users = impl_->setup.users;
  if (truth.users() != users || out.users() != users) {
    throw std::invalid_argument("SlotOracle::solve: wrong number of users");
  }
  if (truth.bias_unit != model::BiasUnit::kFraction) {
    throw std::invalid_argument("SlotOracle::solve: the truth's biases must be fractions");
  }
  if (admission) {
    if (admission->count < 0 || admission->count > static_cast<int>(admission->required.size())) {
      throw std::invalid_argument("SlotOracle::solve: admission count outside its list");
    }
    if (admission->deferred_count < 0 ||
        admission->deferred_count > static_cast<int>(admission->deferred.size())) {
      throw std::invalid_argument("SlotOracle::solve: deferred count outside its list");
    }
    for (int i = 0; i < admission->count; ++i) {
      const int k = admission->required[static_cast<std::size_t>(i)];
      if (k < 0 || k >= users) throw std::invalid_argument("SlotOracle::solve: admitted user out of range");
    }
    for (int i = 0; i < admission->deferred_count; ++i) {
      const int k = admission->deferred[static_cast<std::size_t>(i)];
      if (k < 0 || k >= users) throw std::invalid_argument("SlotOracle::solve: deferred user out of range");
    }
  }
  impl_->solve(truth, fairness, out, admission);
}

const OracleStats& SlotOracle::stats() const { return impl_->stats; }

namespace {
OracleOptions with_twok_resolution(OracleOptions o, const Config& config) {
  o.twok_resolution = config.baseline.twok_resolution;
  return o;
}
}  // namespace

OraclePolicy::OraclePolicy(const Config& config, const policy::WorldTruth& truth,
                           const OracleOptions& options)
    : world_(&truth),
      params_(config.system),
      oracle_(params_, with_twok_resolution(options, config)),
      truth_(config.system.users) {}

void OraclePolicy::decide(const policy::DecisionContext& context, model::Allocation& out) {
  const world::PhysicalWorld& world = world_->world();
  world.conditions(truth_);
  oracle_.solve(truth_, &context.fairness(), out);
  if (world.has_render_contention()) {
    // Plan again on the CPU that the first plan's load would leave: planned
    // on less CPU, the second plan usually loads the server less and meets
    // what it planned for (docs/oracle.md, "Load-dependent rendering").
    world.apply_render_contention(out, truth_);
    oracle_.solve(truth_, &context.fairness(), out);
  }
}

}  // namespace dtec::oracle
