#include "dtec/oracle/risk_planner.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "dtec/model/fading.hpp"
#include "dtec/policy/names.hpp"

namespace dtec::oracle {

RiskPlanner::RiskPlanner(const model::SystemParams& params, const OracleOptions& oracle_options,
                         RiskPlannerOptions options)
    : params_(params),
      options_(std::move(options)),
      solver_(params_, oracle_options),
      expected_(params_, options_.prune_probability),
      at_risk_(params.users()),
      candidate_(params.users()),
      risk_index_(static_cast<std::size_t>(params.users()), 0),
      risk_cap_(static_cast<std::size_t>(params.users()), 1.0),
      overloaded_cap_(static_cast<std::size_t>(params.users()), 1.0),
      planned_risk_(static_cast<std::size_t>(params.users()), 0.0) {
  if (options_.miss_risks.empty()) throw std::invalid_argument("RiskPlanner: no miss risks");
  for (const double q : options_.miss_risks) {
    if (!(q >= 0 && q < 1)) throw std::invalid_argument("RiskPlanner: a miss risk outside [0, 1)");
  }
}

void RiskPlanner::solve_capped(const model::SlotConditions& known,
                               const model::HorizonFairness* fairness, model::Allocation& out,
                               const Admission* admission) {
  const int users = params_.users();
  auto solve_below = [&](const std::vector<double>& cap) {
    bool capped = false;
    for (int k = 0; k < users; ++k) {
      const double q = std::min(planned_risk_[k], cap[k]);
      capped = capped || q < planned_risk_[k];
      at_risk_.channel_gain[k] = known.fading->quantile(k, q);
    }
    solver_.solve(at_risk_, fairness, out, admission);
    return capped;
  };
  if (!solve_below(risk_cap_)) return;
  const OracleStats& s = solver_.stats();
  if (s.refused == 0 && s.deferred == 0) return;
  // The caps are spent only where the cell has room for every user who is
  // due: when they leave a required user refused or a deferred one out, a
  // certain gap costs more than a likelier miss; plan the overdue users at
  // the overloaded cap instead.
  solve_below(overloaded_cap_);
  ++stats_.solves;
}

void RiskPlanner::try_risks(const model::SlotConditions& known,
                            const model::HorizonFairness* fairness, model::Allocation& out,
                            const Admission* admission) {
  const int users = params_.users();
  for (int k = 0; k < users; ++k) planned_risk_[k] = options_.miss_risks[risk_index_[k]];
  solve_capped(known, options_.hfqoe_in_solver ? fairness : nullptr, candidate_, admission);
  ++stats_.solves;
  keep_if_better(known, fairness, candidate_, options_.miss_risks[risk_index_[0]], out);
}

void RiskPlanner::keep_if_better(const model::SlotConditions& known,
                                 const model::HorizonFairness* fairness,
                                 const model::Allocation& candidate, double miss_risk,
                                 model::Allocation& out) {
  const double value = expected_.evaluate(known, candidate, fairness);
  if (value > best_) {
    best_ = value;
    out = candidate;  // same shape: copies into out's storage
    stats_.expected_reward = value;
    stats_.miss_risk = miss_risk;
  }
}

void RiskPlanner::take_admission(const Admission* admission) {
  std::fill(risk_cap_.begin(), risk_cap_.end(), 1.0);
  std::fill(overloaded_cap_.begin(), overloaded_cap_.end(), 1.0);
  if (!admission) return;
  for (int i = 0; i < admission->count; ++i) {
    const auto at = static_cast<std::size_t>(i);
    if (admission->tier[at] >= 0) continue;
    risk_cap_[admission->required[at]] = admission->overdue_miss_risk;
    overloaded_cap_[admission->required[at]] = admission->overloaded_miss_risk;
  }
}

void RiskPlanner::take_conditions(const model::SlotConditions& known) {
  const int users = params_.users();
  if (known.users() != users || known.bias_unit != model::BiasUnit::kFraction) {
    throw std::invalid_argument("RiskPlanner: conditions not for K users with bias fractions");
  }
  at_risk_.bias_unit = known.bias_unit;
  at_risk_.fading = known.fading;
  for (int k = 0; k < users; ++k) {
    at_risk_.tiles[k] = known.tiles[k];
    at_risk_.rate_bias[k] = known.rate_bias[k];
    at_risk_.cpu_bias[k] = known.cpu_bias[k];
  }
}

void RiskPlanner::solve_at(const model::SlotConditions& known, std::span<const double> miss_risks,
                           model::Allocation& out, const Admission* admission) {
  const int users = params_.users();
  if (static_cast<int>(miss_risks.size()) != users) {
    throw std::invalid_argument("RiskPlanner::solve_at: one miss risk per user expected");
  }
  take_conditions(known);
  take_admission(admission);
  for (int k = 0; k < users; ++k) planned_risk_[k] = miss_risks[k];
  stats_ = RiskPlanStats{};
  solve_capped(known, nullptr, out, admission);
  stats_.miss_risk = miss_risks[0];
  ++stats_.solves;
}

void RiskPlanner::plan(const model::SlotConditions& known, const model::HorizonFairness* fairness,
                       std::span<const model::Allocation* const> fallbacks,
                       model::Allocation& out, const Admission* admission) {
  const int users = params_.users();
  take_conditions(known);
  take_admission(admission);
  stats_ = RiskPlanStats{};
  best_ = -std::numeric_limits<double>::infinity();
  for (const model::Allocation* f : fallbacks) keep_if_better(known, fairness, *f, -1, out);
  const int grid = static_cast<int>(options_.miss_risks.size());
  int best_common = 0;
  for (int j = 0; j < grid; ++j) {
    std::fill(risk_index_.begin(), risk_index_.end(), j);
    const double before = best_;
    try_risks(known, fairness, out, admission);
    if (best_ > before) best_common = j;
  }
  if (!options_.per_user_risks) return;
  // One user at a time from the best common risk: coordinate ascent, one pass.
  std::fill(risk_index_.begin(), risk_index_.end(), best_common);
  for (int k = 0; k < users; ++k) {
    int keep = risk_index_[k];
    for (int j = 0; j < grid; ++j) {
      if (j == best_common) continue;
      risk_index_[k] = j;
      const double before = best_;
      try_risks(known, fairness, out, admission);
      if (best_ > before) keep = j;
    }
    risk_index_[k] = keep;
  }
}

namespace {

OracleOptions solver_options(const Config& config, int max_search_solves) {
  OracleOptions o;
  o.twok_resolution = config.baseline.twok_resolution;
  o.max_search_solves = max_search_solves;
  return o;
}

RiskPlannerOptions causal_options() {
  RiskPlannerOptions o;
  o.per_user_risks = true;  // the risks are searched per user; hfQoE is priced by the expectation
  return o;
}

/// dt-opt's branch and bound over which users to serve (only when not every
/// user fits: K = 16, not K = 4) stops after 8 solves instead of 32: 1.3 ms
/// a decision at K = 16 instead of 3.4 ms, for 0.1% of expected reward
/// (docs/causal.md).
constexpr int kDtOptSearchSolves = 8;

/// dt-opt plans for one fixed miss risk: on the twin's estimates, searching
/// the risk per slot chose riskier allocations than the world bears
/// (docs/causal.md).
RiskPlannerOptions dt_opt_options(const Config& config) {
  RiskPlannerOptions o;
  o.miss_risks = {config.baseline.dt_opt_miss_risk};
  return o;
}

/// The bounds bound the reward: they plan without the fairness guarantee.
Config reward_only(Config config) {
  config.fairness.mode = FairnessMode::kNone;
  return config;
}

RiskPlanner make_causal_planner(const Config& config) {
  return RiskPlanner(model::SystemParams(config.system),
                     solver_options(config, OracleOptions{}.max_search_solves), causal_options());
}

}  // namespace

RiskPlanner make_twin_planner(const Config& config) {
  return RiskPlanner(model::SystemParams(config.system),
                     solver_options(config, kDtOptSearchSolves), dt_opt_options(config));
}

ExpectedRewardPolicy::ExpectedRewardPolicy(const Config& config)
    : world_(nullptr),
      planner_(make_twin_planner(config)),
      admission_(config),
      twok_(config),
      known_(config.system.users),
      fallback_(config.system.users) {}

ExpectedRewardPolicy::ExpectedRewardPolicy(const Config& config, const policy::WorldTruth& truth)
    : world_(&truth),
      planner_(make_causal_planner(config)),
      admission_(reward_only(config)),
      twok_(config),
      known_(config.system.users),
      fallback_(config.system.users) {}

std::string_view ExpectedRewardPolicy::name() const {
  return world_ ? policy::kCausal : policy::kDtOpt;
}

void ExpectedRewardPolicy::decide(const policy::DecisionContext& context,
                                  model::Allocation& out) {
  if (world_) {
    world_->world().conditions(known_);
  } else {
    context.twin().conditions(context.slot(), known_);
  }
  twok_.decide(context, fallback_);
  const model::Allocation* fallbacks[] = {&fallback_};
  const Admission* admission = admission_.for_slot(context.deliveries(), context.slot());
  planner_.plan(known_, &context.fairness(), fallbacks, out, admission);
  if (world_ && world_->world().has_render_contention()) {
    // The causal bound knows the load-dependence too: as the oracle does,
    // it plans again on the CPU its first plan's load would leave.
    world_->world().apply_render_contention(out, known_);
    planner_.plan(known_, &context.fairness(), fallbacks, out, admission);
  }
}

std::unique_ptr<policy::Policy> make_causal(const policy::PolicyInfo&, const Config& config,
                                            const policy::PolicyOptions&,
                                            const policy::WorldTruth& truth) {
  return std::make_unique<ExpectedRewardPolicy>(config, truth);
}

std::unique_ptr<policy::Policy> make_dt_opt(const policy::PolicyInfo&, const Config& config,
                                            const policy::PolicyOptions&) {
  return std::make_unique<ExpectedRewardPolicy>(config);
}

}  // namespace dtec::oracle
