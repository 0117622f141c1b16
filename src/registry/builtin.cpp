// The built-in table: one row per algorithm, in the order of messages and
// help (docs/extending.md adds one).
#include <cmath>

#include "dtec/baseline/adaptive_average.hpp"
#include "dtec/baseline/two_k_average.hpp"
#include "dtec/learner/learner_policy.hpp"
#include "dtec/oracle/oracle.hpp"
#include "dtec/oracle/risk_planner.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/registry/registry.hpp"

namespace dtec::registry {
namespace {

using policy::PolicyInfo;
using policy::Training;
using replay::ReplayKind;

/// A learner's round: its networks grow with the users (input and output layers).
double learner_round(double users) { return 1.0 + users / 16.0; }
/// A rule's round: one closed-form decision per slot.
double rule_round(double) { return 0.005; }
/// The oracle's round: a convex solve per user and slot, coupled by the budgets.
double oracle_round(double users) { return 0.02 * std::pow(users / 4.0, 1.5); }
/// dt-opt's round: one solve per searched risk (6) and slot.
double dt_opt_round(double users) { return 6 * oracle_round(users); }
/// The causal bound's round: the common risks, then every risk per user.
double causal_round(double users) { return (6 + 5 * users) * oracle_round(users); }

/// The full-knowledge per-slot upper bound (docs/oracle.md).
std::unique_ptr<policy::Policy> make_oracle(const PolicyInfo&, const Config& config,
                                            const policy::PolicyOptions&,
                                            const policy::WorldTruth& truth) {
  return std::make_unique<oracle::OraclePolicy>(config, truth);
}

/// The built-in policies, in the order of messages and help. Colours are
/// Okabe-Ito (distinguishable in colour-blind vision and in grey); learners
/// are solid, rules dashed, the bound dotted.
std::vector<PolicyInfo> builtin_policies() {
  using L = learner::LearnerPolicy;
  return {
      {.name = policy::kFperCddpg, .display_name = "FPER-CDDPG", .style = {"#D55E00", 1},
       .make = L::make, .replay = ReplayKind::kFreshness, .training = Training::kContinual,
       .in_paper = true, .round_cost = learner_round, .bytes = L::bytes},
      {.name = policy::kPerCddpg, .display_name = "PER-CDDPG", .style = {"#0072B2", 1},
       .make = L::make, .replay = ReplayKind::kPrioritized, .training = Training::kContinual,
       .in_paper = true, .round_cost = learner_round, .bytes = L::bytes},
      {.name = policy::kCddpg, .display_name = "CDDPG", .style = {"#009E73", 1},
       .make = L::make, .replay = ReplayKind::kUniform, .training = Training::kContinual,
       .in_paper = true, .round_cost = learner_round, .bytes = L::bytes},
      {.name = policy::kOfflineDdpg, .display_name = "offline DDPG", .style = {"#CC79A7", 1},
       .make = L::make, .replay = ReplayKind::kUniform, .training = Training::kOffline,
       .in_paper = true, .round_cost = learner_round, .bytes = L::bytes},
      {.name = policy::kAvg, .display_name = "Average Allocation", .style = {"#E69F00", 2},
       .make = policy::from_config<baseline::AdaptiveAverage>, .in_paper = true, .round_cost = rule_round},
      {.name = policy::kAvg2k, .display_name = "2K + Average Allocation",
       .style = {"#56B4E9", 2}, .make = policy::from_config<baseline::TwoKAverage>,
       .in_paper = true, .round_cost = rule_round},
      {.name = policy::kOracle, .display_name = "Oracle (myopic)", .style = {"#000000", 3},
       .make_with_truth = make_oracle, .round_cost = oracle_round},
      {.name = policy::kCausal, .display_name = "Causal bound", .style = {"#777777", 3},
       .make_with_truth = oracle::make_causal, .round_cost = causal_round},
      {.name = policy::kDtOpt, .display_name = "DT-Opt", .style = {"#6A3D9A", 4},
       .make = oracle::make_dt_opt, .round_cost = dt_opt_round},
  };
}

}  // namespace

const Registry& builtin() {
  static const Registry table(builtin_policies());
  return table;
}

}  // namespace dtec::registry
