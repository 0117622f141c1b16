// The policy registry: the built-in rows, what a row decides (factory,
// replay, training, memory, data), the run loop's round hook, and a policy
// added by one row (docs/extending.md's example) run as `dtec run` runs it.
#include "dtec/experiment/policy_registry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "../support/temp_dir.hpp"
#include "dtec/agent/ddpg.hpp"
#include "dtec/baseline/average_shares.hpp"
#include "dtec/experiment/attention_trace.hpp"
#include "dtec/experiment/policies.hpp"
#include "dtec/experiment/round_metrics.hpp"
#include "dtec/experiment/run.hpp"
#include "dtec/experiment/simulation.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {
namespace {

namespace fs = std::filesystem;
using policy::PolicyInfo;
using policy::Training;

// --- The toy policy of docs/extending.md: one class ...

/// Always the uniform allocation at the lowest resolutions of every level.
class UniformLowest final : public policy::Policy {
public:
  explicit UniformLowest(const Config&) {}
  std::string_view name() const override { return "uniform-lowest"; }
  void decide(const policy::DecisionContext& context, model::Allocation& out) override {
    const model::SystemParams& p = context.params();
    baseline::average_shares(p, out);
    for (auto& r : out.resolution) {
      for (int a = 0; a < model::kLevels; ++a) r[a] = p.resolution_lo(a);
    }
  }
};

// ... and one row.
const PolicyInfo& uniform_lowest() {
  static const PolicyInfo& row = register_policy({
      .name = "uniform-lowest",
      .display_name = "Uniform, lowest resolutions",
      .style = {"#F0E442", 4, 5},
      .make = policy::from_config<UniformLowest>,
      .round_cost = [](double) { return 0.005; },
  });
  return row;
}

policy::PolicyOptions options_for(const Config& c) {
  return {"paper", 1, env::DtecEnv::state_dim_for(c.system.users),
          env::DtecEnv::action_dim_for(c.system.users), 500};
}

/// An environment of the default configuration, for the factories' truth.
env::DtecEnv& default_env() {
  static const Config c = default_config();
  static env::DtecEnv env(c, make_attention_trace(c, 2 * c.system.slots_per_round, 1));
  return env;
}

TEST(PolicyRegistry, EveryBuiltInRowBuildsThePolicyOfItsName) {
  const Config c = default_config();
  ASSERT_GE(policies().size(), 7u);
  for (const PolicyInfo& row : policies()) {
    const auto p = make_policy(row.name, c, options_for(c), default_env());
    EXPECT_EQ(p->name(), row.name);
    EXPECT_FALSE(row.display_name.empty()) << row.name;
    EXPECT_EQ(row.training != Training::kNone, row.replay.has_value()) << row.name;
    EXPECT_EQ(policy_bytes(row.name, c, options_for(c)) > 0, row.training != Training::kNone)
        << row.name;
  }
  EXPECT_EQ(make_policy("avg2k", c, {}, default_env())->name(), "avg2k");
  EXPECT_EQ(make_policy("avg", c, {}, default_env())->name(), "avg");
  EXPECT_EQ(policy_info("avg").training, Training::kNone);  // a baseline, not a learner
  EXPECT_NE(policy_info("fper-cddpg").training, Training::kNone);
}

TEST(PolicyRegistry, TheRowsSayWhatEachAlgorithmIs) {
  using replay::ReplayKind;
  EXPECT_EQ(policy_info(policy::kFperCddpg).replay, ReplayKind::kFreshness);
  EXPECT_EQ(policy_info(policy::kPerCddpg).replay, ReplayKind::kPrioritized);
  EXPECT_EQ(policy_info(policy::kCddpg).replay, ReplayKind::kUniform);
  EXPECT_EQ(policy_info(policy::kOfflineDdpg).replay, ReplayKind::kUniform);
  EXPECT_EQ(policy_info(policy::kOfflineDdpg).training, Training::kOffline);
  EXPECT_EQ(policy_info(policy::kCddpg).training, Training::kContinual);
  EXPECT_FALSE(policy_info(policy::kAvg2k).replay.has_value());
  // Only the oracle reads what the DTEC cannot know; it is ours, not the paper's.
  for (const char* name : {policy::kFperCddpg, policy::kPerCddpg, policy::kCddpg,
                           policy::kOfflineDdpg, policy::kAvg, policy::kAvg2k}) {
    EXPECT_TRUE(policy_info(name).deployable()) << name;
    EXPECT_TRUE(policy_info(name).in_paper) << name;
  }
  EXPECT_FALSE(policy_info(policy::kOracle).deployable());
  EXPECT_FALSE(policy_info(policy::kCausal).deployable());
  EXPECT_TRUE(policy_info(policy::kDtOpt).deployable());
  EXPECT_FALSE(policy_info(policy::kOracle).in_paper);
}

TEST(PolicyRegistry, WhatARunNeedsFollowsTheRow) {
  Config c = default_config();
  c.agent.paper.learner.offline_rounds = 30;
  const int slots = c.system.slots_per_round;
  EXPECT_EQ(transitions_stored("fper-cddpg", c, "paper", 10), 10LL * slots);
  EXPECT_EQ(transitions_stored("ddpg", c, "paper", 10), 30LL * slots);
  EXPECT_EQ(transitions_stored("oracle", c, "paper", 10), 0);
  EXPECT_EQ(rounds_of_data("ddpg", c, "paper", 10), 30);
  EXPECT_EQ(rounds_of_data("ddpg", c, "paper", 40), 40);
  EXPECT_EQ(rounds_of_data("cddpg", c, "paper", 10), 10);
}

TEST(PolicyRegistry, UnknownNamesAreInputErrorsNamingTheAccepted) {
  EXPECT_EQ(policy_names().rfind("fper-cddpg, per-cddpg, cddpg, ddpg, avg, avg2k, oracle", 0), 0u);
  EXPECT_EQ(find_policy("nope"), nullptr);
  try {
    check_policy_name("nope");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'nope' (expected one of: fper-cddpg,"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(make_policy("nope", default_config(), {}, default_env()), InputError);
}

TEST(PolicyRegistry, RejectsRowsThatWouldBreakIt) {
  PolicyInfo row{.name = "avg", .display_name = "x", .make = policy::from_config<UniformLowest>,
                 .round_cost = [](double) { return 1.0; }};
  EXPECT_THROW(register_policy(row), std::logic_error);  // taken
  row.name = "Bad Name";
  EXPECT_THROW(register_policy(row), std::logic_error);
  row.name = "no-factory";
  row.make = nullptr;
  EXPECT_THROW(register_policy(row), std::logic_error);
  row.make = policy::from_config<UniformLowest>;
  row.training = Training::kContinual;  // a learner without a replay
  EXPECT_THROW(register_policy(row), std::logic_error);
  EXPECT_EQ(find_policy("no-factory"), nullptr);
}

/// A policy that reports learner statistics, or diverges, at a round's end.
class Reporting final : public policy::Policy {
public:
  explicit Reporting(int diverge_in) : diverge_in_(diverge_in) {}
  std::string_view name() const override { return "reporting"; }
  void decide(const policy::DecisionContext& context, model::Allocation& out) override {
    baseline::average_shares(context.params(), out);
    for (auto& r : out.resolution) r = {0.125, 0.25, 1.0};
  }
  policy::RoundStats on_round_end() override {
    if (++rounds_ == diverge_in_) throw agent::DivergenceError("critic weight is NaN");
    return {0.5 * rounds_, 0.25, 0, static_cast<std::uint64_t>(rounds_)};
  }

private:
  int diverge_in_, rounds_ = 0;
};

TEST(RunLoop, TheRoundHookFillsTheLearnerColumnsAndStopsADivergedRun) {
  Config c = default_config();
  c.system.slots_per_round = 5;
  env::DtecEnv env(c, make_attention_trace(c, 3 * 5, 1));
  RunOptions o;
  o.algorithm = "reporting";
  o.rounds = 3;
  Reporting fine(0);
  const RunResult r = simulate(c, o, fine, env);
  ASSERT_EQ(r.rounds.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(r.rounds[i].critic_loss, 0.5 * (i + 1));
    EXPECT_DOUBLE_EQ(r.rounds[i].mean_abs_td, 0.25);
    EXPECT_EQ(r.rounds[i].updates, static_cast<std::uint64_t>(i + 1));
  }
  Reporting diverging(2);
  try {
    simulate(c, o, diverging, env);
    FAIL();
  } catch (const RunFailure& e) {
    EXPECT_NE(std::string(e.what()).find("training diverged in round 2 of 3"), std::string::npos)
        << e.what();
  }
}

TEST(PolicyRegistry, ARegisteredPolicyRunsAsDtecRunRunsIt) {
  const PolicyInfo& row = uniform_lowest();
  EXPECT_EQ(&policy_info("uniform-lowest"), &row);
  EXPECT_NE(policy_names().find(", uniform-lowest"), std::string::npos);
  const Config c = default_config();
  const test::TempDir dir("dtec-registry");
  RunSpec spec;
  spec.algorithm = "uniform-lowest";
  spec.profile = "paper";
  spec.rounds = 3;
  spec.seed = 2;
  const RunResult toy = start_run(c, spec, dir / "toy", false, false);
  spec.algorithm = "avg";
  const RunResult avg = start_run(c, spec, dir / "avg", false, false);

  const std::vector<RoundMetrics> rows =
      parse_metrics_csv(read_file(dir / "toy" / "metrics.csv"), "metrics.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(metrics_csv(rows), metrics_csv(toy.rounds));
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir / "toy" / "summary.json"));
  EXPECT_EQ(summary["algorithm"], "uniform-lowest");
  EXPECT_EQ(summary["all_rounds"]["rounds"], 3);
  EXPECT_EQ(read_run_spec(dir / "toy").algorithm, "uniform-lowest");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_TRUE(std::isfinite(rows[i].reward));
    EXPECT_EQ(rows[i].updates, 0u);  // it does not train
    EXPECT_EQ(rows[i].critic_loss, 0.0);
    // The same shares as Average Allocation at resolutions no higher than
    // its: no user waits longer.
    EXPECT_LE(rows[i].latency_ms, avg.rounds[i].latency_ms * (1 + 1e-12));
    EXPECT_GE(rows[i].delivery_rate, avg.rounds[i].delivery_rate);
  }
  EXPECT_NE(metrics_csv(toy.rounds), metrics_csv(avg.rounds));
}

}  // namespace
}  // namespace dtec::experiment
