#include "dtec/experiment/policy_registry.hpp"

#include <cmath>
#include <stdexcept>

#include "dtec/baseline/adaptive_average.hpp"
#include "dtec/baseline/two_k_average.hpp"
#include "dtec/learner/learner_policy.hpp"
#include "dtec/oracle/oracle.hpp"
#include "dtec/oracle/risk_planner.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {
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
std::deque<PolicyInfo> builtin_policies() {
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

std::deque<PolicyInfo>& registry() {
  static std::deque<PolicyInfo> rows = builtin_policies();
  return rows;
}

void check_row(const PolicyInfo& row) {
  auto bad = [&](const std::string& why) {
    throw std::logic_error("register_policy '" + row.name + "': " + why);
  };
  if (row.name.empty()) bad("empty name");
  for (char c : row.name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) {
      bad("a name is of [a-z0-9-] (it names run directories)");
    }
  }
  if (find_policy(row.name)) bad("the name is taken");
  if (row.display_name.empty()) bad("no display name");
  if (!row.make == !row.make_with_truth) bad("not exactly one factory (make or make_with_truth)");
  if (!row.round_cost) bad("no round cost");
  if (row.training != Training::kNone && !row.replay) bad("a learner without a replay");
}

}  // namespace

const std::deque<PolicyInfo>& policies() { return registry(); }

const PolicyInfo* find_policy(std::string_view name) {
  for (const PolicyInfo& row : registry()) {
    if (row.name == name) return &row;
  }
  return nullptr;
}

const PolicyInfo& policy_info(std::string_view name) {
  check_policy_name(name);
  return *find_policy(name);
}

const PolicyInfo& register_policy(PolicyInfo row) {
  check_row(row);
  registry().push_back(std::move(row));
  return registry().back();
}

std::string policy_names() {
  std::string out;
  for (const PolicyInfo& row : registry()) out += (out.empty() ? "" : ", ") + row.name;
  return out;
}

void check_policy_name(std::string_view name) {
  if (find_policy(name)) return;
  throw InputError("--algorithm: unknown algorithm '" + std::string(name) +
                   "' (expected one of: " + policy_names() + ")");
}

}  // namespace dtec::experiment
