// The reproduction's pieces: statistics, profiles (and their bad inputs),
// the run list and its shards, metrics.csv read back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <vector>

#include "dtec/config/config.hpp"
#include "dtec/experiment/round_metrics.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/reproduce/plan.hpp"
#include "dtec/reproduce/profile.hpp"
#include "dtec/reproduce/stats.hpp"
#include "dtec/util/error.hpp"

namespace dtec::reproduce {
namespace {

namespace fs = std::filesystem;

const std::string kTiny = std::string(DTEC_SOURCE_DIR) + "/tests/data/reproduce/tiny.toml";
const registry::Registry& kTable = registry::builtin();

TEST(Stats, StudentQuantilesAndInterval) {
  EXPECT_NEAR(student_t975(1), 12.706, 1e-3);
  EXPECT_NEAR(student_t975(4), 2.776, 1e-3);
  EXPECT_NEAR(student_t975(60), 2.000, 2e-3);
  EXPECT_THROW(student_t975(0), std::invalid_argument);
  const std::vector<double> x = {1.0, 2.0, 3.0};
  const MeanCi m = mean_ci95(x);
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  EXPECT_EQ(m.n, 3);
  EXPECT_NEAR(m.ci95, 4.3027 * 1.0 / std::sqrt(3.0), 1e-4);  // s = 1
  const std::vector<double> one = {5.0};
  EXPECT_TRUE(std::isnan(mean_ci95(one).ci95));
  // The allocation-free kernel the deployment gate shares gives the same bits.
  const MeanHalfWidth k = mean_ci95_of(x);
  EXPECT_EQ(k.mean, m.mean);
  EXPECT_EQ(k.ci95, m.ci95);
  EXPECT_EQ(mean_ci95_of(one).mean, 5.0);
  EXPECT_TRUE(std::isnan(mean_ci95_of(one).ci95));
  EXPECT_TRUE(std::isnan(mean_ci95_of({}).mean));
}

TEST(Profile, RealisticSweepsIsFigure6InTheMostRealisticWorld) {
  const Profile p = load_profile(
      kTable, (fs::path(DTEC_SOURCE_DIR) / "configs/reproduce/realistic-sweeps.toml").string());
  EXPECT_TRUE(p.curve_algorithms.empty());
  EXPECT_TRUE(p.scenarios.empty());
  ASSERT_EQ(p.grids.size(), 3u);
  EXPECT_EQ(p.grids[0].parameter, SweepParameter::kAlpha);
  EXPECT_EQ(p.grids[1].parameter, SweepParameter::kBeta);
  EXPECT_EQ(p.grids[2].parameter, SweepParameter::kMu);
  EXPECT_EQ(p.agent_profile, "gated");
  EXPECT_LE(p.sweep_rounds, 250);  // the trace holds 25000 slots
  EXPECT_EQ(p.sweep_seeds.size(), 5u);
  // The world: indoor-realistic's trace, render contention and lagging twin.
  EXPECT_EQ(p.config.world.channel, ChannelModel::kTrace);
  EXPECT_NE(p.config.world.render_contention, RenderContention::kNone);
  EXPECT_EQ(p.config.twin.attention_prediction, AttentionPrediction::kLag);
  EXPECT_EQ(p.config.agent.gated.learner.deployment, Deployment::kGated);
}

TEST(Profile, ShippedProfilesLoad) {
  for (const char* name : {"smoke", "quick", "long", "paper-length", "full"}) {
    const fs::path path = fs::path(DTEC_SOURCE_DIR) / "configs/reproduce" / (std::string(name) + ".toml");
    const Profile p = load_profile(kTable, path.string());
    EXPECT_FALSE(p.curve_algorithms.empty()) << name;
    // `long` and `paper-length` are Figs. 4-5 only; every other profile
    // sweeps every parameter of the paper (users_scaled, Fig. 8s, is the
    // `users` profile's).
    const bool curves_only = std::string(name) == "long" || std::string(name) == "paper-length";
    EXPECT_EQ(p.grids.size(), curves_only ? 0u : static_cast<std::size_t>(kSweepParameters - 1))
        << name;
    for (const SweepGrid& g : p.grids) EXPECT_NE(g.parameter, SweepParameter::kUsersScaled) << name;
    EXPECT_TRUE(p.sweep_fairness.empty()) << name;
    EXPECT_GE(p.curve_seeds.size(), 2u) << name;
  }
  const Profile quick =
      load_profile(kTable, (fs::path(DTEC_SOURCE_DIR) / "configs/reproduce/quick.toml").string());
  EXPECT_GE(quick.sweep_seeds.size(), 3u);  // 2 seeds give t = 12.7: intervals that say nothing
  EXPECT_GE(quick.curve_seeds.size(), 3u);
  const Profile full =
      load_profile(kTable, (fs::path(DTEC_SOURCE_DIR) / "configs/reproduce/full.toml").string());
  EXPECT_EQ(full.curve_rounds, 5000);
  EXPECT_GE(full.curve_seeds.size(), 5u);
  // The paper's length: 5000 rounds, seeds 1-5, every algorithm, resumable,
  // offline DDPG on the first 1000 rounds as in the paper.
  const Profile length = load_profile(
      kTable, (fs::path(DTEC_SOURCE_DIR) / "configs/reproduce/paper-length.toml").string());
  EXPECT_EQ(length.curve_rounds, 5000);
  EXPECT_EQ(length.curve_seeds.size(), 5u);
  EXPECT_EQ(length.curve_algorithms.size(), 9u);
  EXPECT_GT(length.checkpoint_every, 0);
  EXPECT_EQ(length.config.agent.tuned.learner.offline_rounds, 1000);
}

TEST(Profile, OverridesApplyToTheBaseConfiguration) {
  const Profile p = load_profile(kTable, kTiny);
  EXPECT_EQ(p.config.system.slots_per_round, 50);
  EXPECT_EQ(p.config.agent.tuned.ddpg.hidden_units, 16);
  EXPECT_EQ(p.config.system.users, 4);  // from the base configuration
}

/// Writes `text` as a profile next to tiny.toml (so base_config resolves).
std::string write_profile(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "dtec-profile-test";
  fs::create_directories(dir / "a" / "b" / "c");
  const fs::path file = dir / "a" / "b" / "c" / (name + ".toml");
  std::ofstream(file) << text;
  return file.string();
}

TEST(Profile, BadProfilesAreRejectedWithFileLineAndKey) {
  const std::string base = "base_config = \"" + std::string(DTEC_SOURCE_DIR) + "/configs/paper.toml\"\n";
  const std::string head = "[reproduce]\n" + base +
                           "description = \"d\"\nagent_profile = \"tuned\"\nseeds = [1, 2]\n"
                           "checkpoint_every = 0\ntiming_repetitions = 0\n";
  const std::string curves = "[reproduce.curves]\nrounds = 4\ntail_rounds = 2\nalgorithms = [\"avg2k\"]\n";
  const std::string sweeps = "[reproduce.sweeps]\nrounds = 4\ntail_rounds = 2\nalgorithms = [\"avg2k\"]\n";
  struct Case {
    const char* name;
    std::string text;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"empty", "", "needs the key 'base_config'"},
      {"not_toml", "[reproduce\n", "invalid TOML"},
      {"no_tables", head, "an empty profile: it needs at least one of [reproduce.curves]"},
      {"sweeps_without_grids", head + sweeps, "an empty profile: it runs nothing"},
      {"unknown_key", head + "colour = 3\n" + curves + sweeps, "unknown key 'reproduce.colour'"},
      {"unknown_sweep", head + curves + sweeps + "gamma = [0.5]\n", "unknown key 'reproduce.sweeps.gamma'"},
      {"grid_without_algorithms", head + curves + "[reproduce.sweeps]\nrounds = 4\ntail_rounds = 2\nusers = [2]\n",
       "reproduce.sweeps.algorithms: expected a non-empty array of strings: the users grid"},
      {"bad_algorithm", head + "[reproduce.curves]\nrounds = 4\ntail_rounds = 2\nalgorithms = [\"sac\"]\n" + sweeps,
       "reproduce.curves.algorithms"},
      {"tail_too_long", head + "[reproduce.curves]\nrounds = 4\ntail_rounds = 9\nalgorithms = [\"avg2k\"]\n" + sweeps,
       "reproduce.curves.tail_rounds: expected an integer in [1, 4]"},
      {"rounds_string", head + "[reproduce.curves]\nrounds = \"4\"\ntail_rounds = 2\nalgorithms = [\"avg2k\"]\n" + sweeps,
       "reproduce.curves.rounds"},
      {"duplicate_seeds", "[reproduce]\n" + base + "description = \"d\"\nagent_profile = \"tuned\"\nseeds = [1, 1]\n"
       "checkpoint_every = 0\ntiming_repetitions = 0\n" + curves + sweeps, "reproduce.seeds: expected a non-empty array of distinct"},
      {"negative_seed", "[reproduce]\n" + base + "description = \"d\"\nagent_profile = \"tuned\"\nseeds = [-1]\n"
       "checkpoint_every = 0\ntiming_repetitions = 0\n" + curves + sweeps, "reproduce.seeds"},
      {"bad_agent_profile", "[reproduce]\n" + base + "description = \"d\"\nagent_profile = \"fast\"\nseeds = [1]\n"
       "checkpoint_every = 0\ntiming_repetitions = 0\n" + curves + sweeps, "agent_profile: expected paper, tuned, feedback or gated"},
      {"fractional_users", head + curves + sweeps + "users = [2.5]\n", "whole numbers of users"},
      {"nan_grid", head + curves + sweeps + "mu = [nan]\n", "reproduce.sweeps.mu"},
      {"empty_grid", head + curves + sweeps + "mu = []\n", "reproduce.sweeps.mu"},
      {"bad_override", head + curves + sweeps + "[system]\nusers = 0\n", "system.users"},
      {"unknown_section", head + curves + sweeps + "[plots]\nx = 1\n", "unknown section or key 'plots'"},
      {"missing_base", "[reproduce]\nbase_config = \"/nonexistent/paper.toml\"\n", "/nonexistent/paper.toml"},
  };
  for (const Case& c : cases) {
    const std::string file = write_profile(c.name, c.text);
    try {
      (void)build_plan(kTable, load_profile(kTable, file));
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos)
          << c.name << ": " << e.what();
    }
  }
  // A sweep value out of the configuration's range is caught when the plan is built.
  const std::string file = write_profile("bad_value", head + curves + sweeps + "mu = [1.5]\n");
  EXPECT_THROW((void)build_plan(kTable, load_profile(kTable, file)), InputError);
  EXPECT_THROW((void)load_profile(kTable, "no-such-profile"), InputError);
}

TEST(Plan, SharedRunsAreRunOnceAndShardsPartitionThePlan) {
  const Plan plan = build_plan(kTable, load_profile(kTable, kTiny));
  // Curves: 6 algorithms x 2 seeds. Sweeps (mu only fper; others fper + avg2k), 2 values
  // each, one of which equals the base setting (shared with the curves).
  // mu: 1 new value x 1 alg x 2 seeds = 2; deadline, users, bandwidth: 1 new value x 2 algs
  // x 2 seeds = 4 each. Total 12 + 2 + 12 = 26.
  EXPECT_EQ(plan.runs.size(), 26u);
  std::set<std::string> ids;
  for (const RunItem& r : plan.runs) EXPECT_TRUE(ids.insert(r.id).second) << r.id;
  EXPECT_EQ(plan.find("fper-cddpg", "mu=0.95", 6, 1).id, plan.find("fper-cddpg", "base", 6, 1).id);
  EXPECT_NE(plan.find("fper-cddpg", "mu=0.9", 6, 1).id, plan.find("fper-cddpg", "base", 6, 1).id);
  EXPECT_EQ(plan.find("avg2k", "users=2", 6, 2).config.system.users, 2);
  EXPECT_DOUBLE_EQ(plan.find("avg2k", "bandwidth_max_hz=8e+06", 6, 2).config.system.bandwidth_max_hz, 8e6);
  for (std::size_t i = 1; i < plan.runs.size(); ++i) {
    EXPECT_GE(plan.runs[i - 1].cost, plan.runs[i].cost);  // most expensive first
  }
  for (int n : {1, 2, 3, 7, 40}) {
    std::multiset<std::string> seen;
    for (int i = 1; i <= n; ++i) {
      for (const RunItem* r : shard_runs(plan, {i, n})) seen.insert(r->id);
      EXPECT_EQ(shard_has_timing(plan, {i, n}), i == 1);
    }
    EXPECT_EQ(seen.size(), plan.runs.size()) << n;
    for (const RunItem& r : plan.runs) EXPECT_EQ(seen.count(r.id), 1u) << n << " " << r.id;
  }
  // Deterministic: the same profile gives the same list.
  const Plan again = build_plan(kTable, load_profile(kTable, kTiny));
  ASSERT_EQ(again.runs.size(), plan.runs.size());
  for (std::size_t i = 0; i < plan.runs.size(); ++i) EXPECT_EQ(again.runs[i].id, plan.runs[i].id);
}

TEST(Plan, UsersSweepPlacesUsersByTheConfigurationsRule) {
  const std::string base = std::string(DTEC_SOURCE_DIR) + "/configs/paper.toml";
  const std::string file = write_profile(
      "users16", "[reproduce]\nbase_config = \"" + base +
                     "\"\ndescription = \"d\"\nagent_profile = \"tuned\"\nseeds = [1]\n"
                     "checkpoint_every = 0\ntiming_repetitions = 0\n[reproduce.curves]\nrounds = 2\n"
                     "tail_rounds = 1\nalgorithms = [\"avg2k\"]\n[reproduce.sweeps]\nrounds = 2\n"
                     "tail_rounds = 1\nalgorithms = [\"avg2k\"]\nusers = [2, 4, 8, 16]\n");
  const Plan plan = build_plan(kTable, load_profile(kTable, file));
  const Config paper = load_config(base);
  // K = 8: the four listed users, then four drawn by extend_uniform.
  const Config& c8 = plan.find("avg2k", "users=8", 2, 1).config;
  ASSERT_EQ(c8.system.users, 8);
  EXPECT_EQ(c8.system.user_placement, UserPlacement::kExtendUniform);
  EXPECT_EQ(c8.system.placement_seed, paper.system.placement_seed);
  const auto p8 = placed_user_positions_m(c8.system);
  ASSERT_EQ(p8.size(), 8u);
  Config rule = paper;
  rule.system.users = 8;
  rule.system.user_placement = UserPlacement::kExtendUniform;
  EXPECT_EQ(p8, placed_user_positions_m(rule.system));
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(p8[k], paper.system.user_positions_m[k]) << k;
  for (std::size_t k = 4; k < 8; ++k) {
    const double d = std::hypot(p8[k][0], p8[k][1]);
    EXPECT_GE(d, std::hypot(10.0, 5.0)) << k;
    EXPECT_LE(d, std::hypot(23.0, 1.0)) << k;
  }
  // K = 16 extends K = 8's users; K = 2 and 4 keep the listed rule.
  const auto p16 = placed_user_positions_m(plan.find("avg2k", "users=16", 2, 1).config.system);
  ASSERT_EQ(p16.size(), 16u);
  EXPECT_TRUE(std::equal(p8.begin(), p8.end(), p16.begin()));
  const Config& c2 = plan.find("avg2k", "users=2", 2, 1).config;
  EXPECT_EQ(c2.system.user_placement, UserPlacement::kListed);
  const auto p2 = placed_user_positions_m(c2.system);
  ASSERT_EQ(p2.size(), 2u);  // the first two listed: 23.0 m and 20.0 m, the two farthest
  EXPECT_EQ(p2[0], paper.system.user_positions_m[0]);
  EXPECT_EQ(p2[1], paper.system.user_positions_m[1]);
  // K = 4 is the base configuration itself, so the run is shared.
  EXPECT_EQ(to_toml(plan.find("avg2k", "users=4", 2, 1).config), to_toml(paper));
}

TEST(Shard, ParsesIOverN) {
  EXPECT_EQ(parse_shard("2/8").index, 2);
  EXPECT_EQ(parse_shard("2/8").count, 8);
  for (const char* bad : {"", "3", "0/2", "3/2", "1/0", "a/b", "1/2/3", "-1/2", "1 /2"}) {
    EXPECT_THROW((void)parse_shard(bad), InputError) << bad;
  }
}

TEST(MetricsCsv, ReadsBackWhatItWritesAndRejectsDamage) {
  std::vector<experiment::RoundMetrics> rows(3);
  for (int i = 0; i < 3; ++i) {
    rows[i].round = i;
    rows[i].reward = 50.0 + i;
    rows[i].latency_ms = 120.5;
    rows[i].delivered_latency_ms = 98.25 + i;
    rows[i].p95_latency_ms = i == 2 ? experiment::kLatencyCap_ms : 140.125;
    rows[i].updates = 100;
  }
  const std::string text = experiment::metrics_csv(rows);
  const auto back = experiment::parse_metrics_csv(text, "m.csv");
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(experiment::metrics_csv(back), text);
  for (int i = 0; i < 3; ++i) {  // the latency measures of docs/model.md
    EXPECT_EQ(back[i].delivered_latency_ms, rows[i].delivered_latency_ms);
    EXPECT_EQ(back[i].p95_latency_ms, rows[i].p95_latency_ms);
  }
  EXPECT_EQ(text.rfind("round,reward,greedy_reward,latency_ms,delivery_rate,delivered_latency_ms,"
                       "p95_latency_ms,qoe,",
                       0),
            0u);
  const std::string header = text.substr(0, text.find('\n') + 1);
  const std::string row1 = text.substr(header.size(), text.find('\n', header.size()) + 1 - header.size());
  struct Case {
    const char* name;
    std::string text;
    const char* message;
  };
  // The row with its `updates` cell (a count, found by the header) replaced.
  auto with_updates = [&](const std::string& value) {
    std::size_t column = 0;
    for (std::size_t at = 0; at < header.find("updates,"); ++at) column += header[at] == ',';
    std::size_t from = 0;
    for (std::size_t c = 0; c < column; ++c) from = row1.find(',', from) + 1;
    return row1.substr(0, from) + value + row1.substr(row1.find(',', from));
  };
  std::string nan_row = row1;
  nan_row.replace(nan_row.find(',') + 1, nan_row.find(',', nan_row.find(',') + 1) - nan_row.find(',') - 1, "nan");
  const std::vector<Case> cases = {
      {"empty", "", "empty file"},
      {"no_newline", header + row1.substr(0, row1.size() - 1), "truncated"},
      {"cut_row", header + row1.substr(0, 20) + "\n", "expected 27 columns"},
      {"other_header", "a,b\n", "expected 27 columns"},
      {"renamed_column", "round,score" + header.substr(12), "not a dtec metrics.csv"},
      {"nan", header + nan_row, "column reward: expected a finite number, got 'nan'"},
      {"word", header + "1,x" + row1.substr(row1.find(',', 2)), "column reward"},
      {"wrong_round", header + "2" + row1.substr(1), "expected round 1"},
      {"extra_column", header + row1.substr(0, row1.size() - 1) + ",7\n", "expected 27 columns"},
      {"negative_updates", header + with_updates("-3"), "column updates"},
  };
  for (const Case& c : cases) {
    try {
      (void)experiment::parse_metrics_csv(c.text, "m.csv");
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.name << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("m.csv"), std::string::npos) << c.name;
    }
  }
}

}  // namespace
}  // namespace dtec::reproduce
