// What a run asks of a table's rows (factory, memory, transitions, data),
// the run loop's round hook, and a policy added by one row with `with`
// (docs/extending.md's example) run as `dtec run` runs it, with that table.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "../support/temp_dir.hpp"
#include "../support/uniform_lowest.hpp"
#include "dtec/agent/ddpg.hpp"
#include "dtec/baseline/average_shares.hpp"
#include "dtec/experiment/attention_trace.hpp"
#include "dtec/experiment/policies.hpp"
#include "dtec/experiment/round_metrics.hpp"
#include "dtec/experiment/run.hpp"
#include "dtec/experiment/simulation.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {
namespace {

namespace fs = std::filesystem;
using policy::PolicyInfo;
using policy::Training;

// --- The toy policy of docs/extending.md: one class (tests/support) ...

using test::UniformLowest;

// ... and one row, in a table of the test's own.
PolicyInfo uniform_lowest_row() {
  return {
      .name = "uniform-lowest",
      .display_name = "Uniform, lowest resolutions",
      .style = {"#F0E442", 4, 5},
      .make = policy::from_config<UniformLowest>,
      .round_cost = [](double) { return 0.005; },
  };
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
  const registry::Registry& table = registry::builtin();
  const Config c = default_config();
  ASSERT_GE(table.rows().size(), 7u);
  for (const PolicyInfo& row : table.rows()) {
    const auto p = make_policy(table, row.name, c, options_for(c), default_env());
    EXPECT_EQ(p->name(), row.name);
    EXPECT_EQ(policy_bytes(table, row.name, c, options_for(c)) > 0,
              row.training != Training::kNone)
        << row.name;
  }
  EXPECT_EQ(make_policy(table, "avg2k", c, {}, default_env())->name(), "avg2k");
  EXPECT_EQ(make_policy(table, "avg", c, {}, default_env())->name(), "avg");
}

TEST(PolicyRegistry, WhatARunNeedsFollowsTheRow) {
  const registry::Registry& table = registry::builtin();
  Config c = default_config();
  c.agent.paper.learner.offline_rounds = 30;
  const int slots = c.system.slots_per_round;
  EXPECT_EQ(transitions_stored(table, "fper-cddpg", c, "paper", 10), 10LL * slots);
  EXPECT_EQ(transitions_stored(table, "ddpg", c, "paper", 10), 30LL * slots);
  EXPECT_EQ(transitions_stored(table, "oracle", c, "paper", 10), 0);
  EXPECT_EQ(rounds_of_data(table, "ddpg", c, "paper", 10), 30);
  EXPECT_EQ(rounds_of_data(table, "ddpg", c, "paper", 40), 40);
  EXPECT_EQ(rounds_of_data(table, "cddpg", c, "paper", 10), 10);
}

TEST(PolicyRegistry, UnknownNamesAreInputErrorsNamingTheAccepted) {
  const registry::Registry& table = registry::builtin();
  const Config c = default_config();
  try {
    make_policy(table, "nope", c, {}, default_env());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'nope' (expected one of: fper-cddpg,"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(policy_bytes(table, "nope", c, {}), InputError);
  EXPECT_THROW(transitions_stored(table, "nope", c, "paper", 1), InputError);
  EXPECT_THROW(rounds_of_data(table, "nope", c, "paper", 1), InputError);
  // A row of another table is not one of this.
  const registry::Registry more = table.with(uniform_lowest_row());
  EXPECT_EQ(make_policy(more, "uniform-lowest", c, {}, default_env())->name(), "uniform-lowest");
  EXPECT_THROW(make_policy(table, "uniform-lowest", c, {}, default_env()), InputError);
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

TEST(PolicyRegistry, ARowAddedWithWithRunsAsDtecRunRunsIt) {
  const registry::Registry table = registry::builtin().with(uniform_lowest_row());
  EXPECT_EQ(table.at("uniform-lowest").display_name, "Uniform, lowest resolutions");
  EXPECT_EQ(table.names(), registry::builtin().names() + ", uniform-lowest");
  EXPECT_EQ(registry::builtin().find("uniform-lowest"), nullptr);  // unchanged
  const Config c = default_config();
  const test::TempDir dir("dtec-registry");
  RunSpec spec;
  spec.algorithm = "uniform-lowest";
  spec.profile = "paper";
  spec.rounds = 3;
  spec.seed = 2;
  const RunResult toy = start_run(table, c, spec, dir / "toy", false, false);
  spec.algorithm = "avg";
  const RunResult avg = start_run(table, c, spec, dir / "avg", false, false);

  const std::vector<RoundMetrics> rows =
      parse_metrics_csv(read_file(dir / "toy" / "metrics.csv"), "metrics.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(metrics_csv(rows), metrics_csv(toy.rounds));
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir / "toy" / "summary.json"));
  EXPECT_EQ(summary["algorithm"], "uniform-lowest");
  EXPECT_EQ(summary["all_rounds"]["rounds"], 3);
  EXPECT_EQ(read_run_spec(table, dir / "toy").algorithm, "uniform-lowest");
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

TEST(PolicyRegistry, ARunResumesThroughTheTableItWasStartedWith) {
  const registry::Registry table = registry::builtin().with(uniform_lowest_row());
  const Config c = default_config();
  const test::TempDir dir("dtec-registry-resume");
  RunSpec spec;
  spec.algorithm = "uniform-lowest";
  spec.profile = "paper";
  spec.rounds = 3;
  spec.seed = 2;
  spec.checkpoint_every = 1;
  const RunResult whole = start_run(table, c, spec, dir / "whole", false, false);
  // Stopped after round 2, as a reproduction's cancellation stops a run.
  struct Stop {};
  EXPECT_THROW(start_run(table, c, spec, dir / "cut", false, false,
                         [](int round) {
                           if (round == 1) throw Stop{};
                         }),
               Stop);
  // The built-in table does not know the run's algorithm: run.json names the key.
  try {
    resume_run(registry::builtin(), dir / "cut", false, nullptr);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.json: /algorithm: unknown algorithm "
                                         "'uniform-lowest' (expected one of: fper-cddpg,"),
              std::string::npos)
        << e.what();
  }
  bool finished = true;
  const RunResult resumed = resume_run(table, dir / "cut", false, &finished);
  EXPECT_FALSE(finished);
  EXPECT_EQ(metrics_csv(resumed.rounds), metrics_csv(whole.rounds));
  EXPECT_EQ(read_file(dir / "cut" / "metrics.csv"), read_file(dir / "whole" / "metrics.csv"));
}

}  // namespace
}  // namespace dtec::experiment
