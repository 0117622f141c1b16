// The scenarios profile: its plan (runs, ids, settings, dt-opt's estimator
// variants, shards), its bad inputs, the causal controller's note, the
// channel statistics, and a tiny reproduction end to end (report section,
// figure data, shards merged).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "../support/temp_dir.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/reproduce/plan.hpp"
#include "dtec/reproduce/profile.hpp"
#include "dtec/reproduce/reproduce.hpp"
#include "dtec/reproduce/scenarios.hpp"
#include "dtec/util/atomic_file.hpp"
#include "dtec/util/error.hpp"

namespace dtec::reproduce {
namespace {

namespace fs = std::filesystem;
const registry::Registry& kTable = registry::builtin();
const fs::path kSource = DTEC_SOURCE_DIR;

/// The shipped profile; a world another branch adds (the trace world) is
/// stood in for where its file is not here yet.
Profile shipped_scenarios() {
  const fs::path path = kSource / "configs/reproduce/scenarios.toml";
  StoredFiles stand_ins;
  const fs::path trace = (kSource / "configs/scenarios/indoor-3gpp.toml").lexically_normal();
  if (!fs::exists(trace)) {
    stand_ins[(kSource / "configs/reproduce/../scenarios/indoor-3gpp.toml").lexically_normal().string()] =
        "[world]\nchannel = \"trace\"\nchannel_trace = \"build/traces/indoor-3gpp-seed{seed}.dtct\"\n";
  }
  return parse_profile(kTable, "scenarios", path.string(), read_file(path),
                       (kSource / "configs/paper.toml").string(),
                       read_file(kSource / "configs/paper.toml"), {}, stand_ins);
}

TEST(ScenarioConfigs, EachIsACompleteConfigurationThatSaysWhatWorldItIs) {
  int worlds = 0;
  for (const auto& e : fs::directory_iterator(kSource / "configs/scenarios")) {
    if (e.path().extension() != ".toml") continue;
    ++worlds;
    const Config c = load_config(e.path().string());
    const std::string text = read_file(e.path());
    EXPECT_TRUE(text.starts_with("# World `" + e.path().stem().string() + "`")) << e.path();
    EXPECT_NE(text.find("docs/model.md, \"The worlds\""), std::string::npos) << e.path();
    // Every world's default learner is the gated one (docs/learning.md).
    EXPECT_EQ(c.agent.default_profile, "gated") << e.path();
    if (e.path().stem() == "paper") {  // the paper's world, with the suite's default learner
      Config paper = default_config();
      paper.agent.default_profile = "gated";
      EXPECT_EQ(to_toml(c), to_toml(paper));
    }
  }
  EXPECT_GE(worlds, 6);
}

TEST(ScenariosProfile, PlansEveryControllerInEveryWorldOnce) {
  const Profile p = shipped_scenarios();
  ASSERT_EQ(p.scenarios.size(), 7u);
  EXPECT_FALSE(p.has_figures());
  EXPECT_GE(p.scenario_seeds.size(), 3u);
  EXPECT_LE(p.scenario_rounds, 250);  // the traces hold 25000 slots
  ASSERT_EQ(p.scenario_estimators.size(), 1u);
  EXPECT_EQ(p.scenario_estimators[0], ChannelEstimator::kFitted);
  ASSERT_EQ(p.scenario_learner_profiles, (std::vector<std::string>{"feedback", "gated"}));
  const Plan plan = build_plan(kTable, p);
  const std::size_t controllers = p.scenario_algorithms.size() + 1;  // + dt-opt (fitted twin)
  EXPECT_EQ(controllers, 10u);
  // + the four learners with profile feedback, and with profile gated.
  EXPECT_EQ(plan.runs.size(), p.scenarios.size() * (controllers + 8) * p.scenario_seeds.size());
  std::set<std::string> ids;
  for (const RunItem& r : plan.runs) {
    EXPECT_TRUE(ids.insert(r.id).second) << r.id;
    EXPECT_EQ(r.id.find_first_of("=;"), std::string::npos) << r.id;
    EXPECT_TRUE(r.setting.starts_with("scenario=")) << r.setting;
    EXPECT_EQ(r.rounds, p.scenario_rounds);
  }
  const RunItem& fitted =
      plan.find("dt-opt", "scenario=rician-blockage;estimator=fitted", p.scenario_rounds, 2);
  EXPECT_EQ(fitted.config.twin.channel_estimator, ChannelEstimator::kFitted);
  EXPECT_EQ(fitted.config.world.channel, ChannelModel::kRician);
  const RunItem& paper_twin = plan.find("dt-opt", "scenario=rician-blockage", p.scenario_rounds, 2);
  EXPECT_EQ(paper_twin.config.twin.channel_estimator, ChannelEstimator::kMean);
  EXPECT_NE(paper_twin.id, fitted.id);
  // Each world's file, with the profile's own sections on top.
  const RunItem& lag = plan.find("ddpg", "scenario=attention-lag", p.scenario_rounds, 1);
  EXPECT_EQ(lag.config.twin.attention_prediction, AttentionPrediction::kLag);
  EXPECT_EQ(lag.config.agent.tuned.learner.offline_rounds, p.scenario_rounds);
  // A learner profile's run: its profile in the run's agent profile section.
  const RunItem& taught = plan.find("ddpg", "scenario=shadowing;learner=feedback", p.scenario_rounds, 1);
  EXPECT_EQ(taught.config.agent.tuned.learner.reward_source, RewardSource::kPhysical);
  EXPECT_EQ(taught.config.agent.tuned.learner.state_features, StateFeatures::kFeedback);
  EXPECT_EQ(taught.config.agent.tuned.learner.offline_rounds, p.scenario_rounds);
  EXPECT_DOUBLE_EQ(taught.config.world.shadowing_std_db.at(0), 8.03);
  const RunItem& gated = plan.find("fper-cddpg", "scenario=attention-lag;learner=gated",
                                   p.scenario_rounds, 2);
  EXPECT_EQ(gated.config.agent.tuned.learner.deployment, Deployment::kGated);
  EXPECT_EQ(plan.find("ddpg", "scenario=indoor-3gpp;learner=gated", p.scenario_rounds, 1)
                .config.agent.tuned.learner.offline_rounds,
            p.scenario_rounds)
      << "the trace worlds hold 250 rounds";
  EXPECT_EQ(plan.find("ddpg", "scenario=shadowing", p.scenario_rounds, 1)
                .config.agent.tuned.learner.reward_source,
            RewardSource::kTwinExpected);
  const RunItem& shadow = plan.find("oracle", "scenario=shadowing", p.scenario_rounds, 3);
  EXPECT_DOUBLE_EQ(shadow.config.world.shadowing_std_db.at(0), 8.03);
  EXPECT_EQ(plan.find("avg", "scenario=render-contention", p.scenario_rounds, 1)
                .config.world.render_contention,
            RenderContention::kKnee);
  const RunItem& real = plan.find("causal", "scenario=indoor-realistic", p.scenario_rounds, 1);
  EXPECT_EQ(real.config.world.channel, ChannelModel::kTrace);
  EXPECT_EQ(plan.find("causal", "scenario=paper", p.scenario_rounds, 1).config.world.channel,
            ChannelModel::kRayleigh);
  for (int n : {1, 2, 5, 16}) {
    std::multiset<std::string> seen;
    for (int i = 1; i <= n; ++i) {
      for (const RunItem* r : shard_runs(plan, {i, n})) seen.insert(r->id);
      EXPECT_FALSE(shard_has_timing(plan, {i, n}));
    }
    EXPECT_EQ(seen.size(), plan.runs.size()) << n;
    for (const RunItem& r : plan.runs) EXPECT_EQ(seen.count(r.id), 1u) << n << " " << r.id;
  }
}

TEST(ScenariosProfile, TheLongOneIsTheDefaultLearnerAgainstTheTwinsAt1000RoundsOn5Seeds) {
  const fs::path path = kSource / "configs/reproduce/scenarios-long.toml";
  const Profile p = parse_profile(kTable, "scenarios-long", path.string(), read_file(path),
                                  (kSource / "configs/paper.toml").string(),
                                  read_file(kSource / "configs/paper.toml"), {}, {});
  ASSERT_EQ(p.scenarios.size(), 7u);  // the same worlds as profile scenarios
  EXPECT_EQ(p.scenarios.size(), shipped_scenarios().scenarios.size());
  EXPECT_EQ(p.scenario_rounds, 1000);
  EXPECT_EQ(p.scenario_tail_rounds, 100);
  EXPECT_EQ(p.scenario_seeds, (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
  EXPECT_EQ(p.agent_profile, "gated");  // the worlds' default learner
  EXPECT_TRUE(p.scenario_learner_profiles.empty());
  const Plan plan = build_plan(kTable, p);
  // oracle, causal, dt-opt on both twins and the default learner.
  EXPECT_EQ(plan.runs.size(), 7u * 5u * 5u);
  const RunItem& learner = plan.find("fper-cddpg", "scenario=indoor-3gpp", 1000, 5);
  EXPECT_EQ(learner.config.world.channel, ChannelModel::kTrace);
  // The 1000-round traces: the 25000-slot ones hold 250 rounds.
  EXPECT_EQ(learner.config.world.channel_trace, "build/traces/indoor-3gpp-long-seed{seed}.dtct");
  EXPECT_EQ(learner.config.agent.gated.learner.deployment, Deployment::kGated);
  EXPECT_EQ(plan.find("dt-opt", "scenario=indoor-realistic;estimator=fitted", 1000, 1)
                .config.world.channel_trace,
            "build/traces/indoor-3gpp-long-seed{seed}.dtct");
  EXPECT_EQ(plan.find("oracle", "scenario=attention-lag", 1000, 3).config.twin.attention_prediction,
            AttentionPrediction::kLag);
}

TEST(ScenariosProfile, TheCausalNoteFollowsTheWorld) {
  Config c = default_config();
  EXPECT_TRUE(causal_note(c).bound);
  EXPECT_EQ(causal_note(c).short_text, "bound");
  c.world.channel = ChannelModel::kRician;
  c.world.fading_correlation = FadingCorrelation::kJakes;
  EXPECT_EQ(causal_note(c).short_text, "bound");
  c.world.blockage = BlockageModel::kMarkov;
  EXPECT_TRUE(causal_note(c).bound);
  EXPECT_NE(causal_note(c).text.find("large-scale state"), std::string::npos);
  Config trace = default_config();
  trace.world.channel = ChannelModel::kTrace;
  EXPECT_FALSE(causal_note(trace).bound);
  EXPECT_NE(causal_note(trace).text.find("empirical marginal"), std::string::npos);
  Config knee = default_config();
  knee.world.render_contention = RenderContention::kKnee;
  EXPECT_FALSE(causal_note(knee).bound);
  EXPECT_FALSE(causal_note(knee).oracle_bound);
  EXPECT_NE(causal_note(knee).text.find("contention-aware plan, not a bound"), std::string::npos);
  EXPECT_TRUE(causal_note(trace).oracle_bound);
}

TEST(ChannelStatistics, RayleighIsExpOneAndUncorrelated) {
  const ChannelStats s = channel_statistics(default_config(), 1, 4000);
  EXPECT_EQ(s.users, 4);
  EXPECT_NEAR(s.mean, 1.0, 0.05);
  EXPECT_NEAR(s.deep_fade, -std::expm1(-0.1), 0.01);
  ASSERT_EQ(s.autocorrelation.size(), static_cast<std::size_t>(kChannelLags + 1));
  EXPECT_NEAR(s.autocorrelation[0], 1.0, 1e-12);
  for (int lag = 1; lag <= kChannelLags; ++lag) EXPECT_LT(std::abs(s.autocorrelation[lag]), 0.05);
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    EXPECT_NEAR(s.ccdf[i], std::exp(-s.x[i]), 0.02) << s.x[i];
    EXPECT_NEAR(s.cdf[i] + s.ccdf[i], 1.0, 1e-12);
  }
}

/// A scenarios profile in `dir`: worlds paper and attention-lag, dt-opt
/// (also on the fitted twin) and CDDPG, seeds 1 and 2, 2 rounds of 20 slots.
fs::path tiny_scenarios(const fs::path& dir, const std::string& extra = "",
                        const std::string& configs = "\"paper.toml\", \"attention-lag.toml\"") {
  for (const char* w : {"paper", "attention-lag"}) {
    write_file_atomic(dir / (std::string(w) + ".toml"),
                      read_file(kSource / "configs/scenarios" / (std::string(w) + ".toml")));
  }
  const fs::path file = dir / "tiny-scenarios.toml";
  write_file_atomic(
      file, "[reproduce]\nbase_config = \"" + (kSource / "configs/paper.toml").string() +
                "\"\ndescription = \"Test: two worlds.\"\nagent_profile = \"tuned\"\n"
                "seeds = [1, 2]\ncheckpoint_every = 1\ntiming_repetitions = 0\n"
                "[reproduce.scenarios]\nconfigs = [" + configs + "]\n"
                "algorithms = [\"dt-opt\", \"cddpg\"]\nestimators = [\"fitted\"]\n"
                "rounds = 2\ntail_rounds = 1\n" + extra +
                "[system]\nslots_per_round = 20\n"
                "[agent.tuned]\nhidden_units = 16\nbatch_size = 16\nlearning_starts = 20\n");
  return file;
}

TEST(ScenariosProfile, BadScenarioProfilesNameFileAndKey) {
  const test::TempDir dir("dtec-scenarios-bad");
  struct Case {
    const char* name;
    std::string extra, configs, message;
  };
  const std::vector<Case> cases = {
      {"missing_world", "", "\"paper.toml\", \"no-such-world.toml\"", "no-such-world.toml"},
      {"unknown_key", "colour = 3\n", "\"paper.toml\"", "unknown key 'reproduce.scenarios.colour'"},
      {"twice", "", "\"paper.toml\", \"./paper.toml\"", "paper twice"},
      {"unknown_learner_profile", "learner_profiles = [\"fast\"]\n", "\"paper.toml\"",
       "learner_profiles: expected agent profiles other than agent_profile"},
      {"own_learner_profile", "learner_profiles = [\"tuned\"]\n", "\"paper.toml\"",
       "not 'tuned'"},
      {"learner_profile_twice", "learner_profiles = [\"feedback\", \"feedback\"]\n",
       "\"paper.toml\"", "feedback twice"},
  };
  for (const Case& c : cases) {
    const fs::path file = tiny_scenarios(dir.path(), c.extra, c.configs);
    try {
      (void)build_plan(kTable, load_profile(kTable, file.string()));
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.name << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find("tiny-scenarios.toml:"), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find(".toml:0:"), std::string::npos) << e.what();  // a line
    }
  }
  // A world's own bad key is named in its file.
  write_file_atomic(dir / "broken.toml", "[world]\nchannel = \"rayleigh\"\nfading = 3\n");
  const fs::path file = tiny_scenarios(dir.path(), "", "\"broken.toml\"");
  try {
    (void)load_profile(kTable, file.string());
    ADD_FAILURE() << "a world with an unknown key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.toml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fading"), std::string::npos) << e.what();
  }
  // An estimator that is none, and estimators without dt-opt.
  std::string text = read_file(tiny_scenarios(dir.path()));
  const std::string fitted = "estimators = [\"fitted\"]";
  std::string bad = text;
  bad.replace(bad.find(fitted), fitted.size(), "estimators = [\"kalman\"]");
  write_file_atomic(dir / "bad-estimator.toml", bad);
  EXPECT_THROW((void)load_profile(kTable, (dir / "bad-estimator.toml").string()), InputError);
  std::string no_dt_opt = text;
  no_dt_opt.replace(no_dt_opt.find("\"dt-opt\", "), 10, "");
  write_file_atomic(dir / "no-dt-opt.toml", no_dt_opt);
  try {
    (void)load_profile(kTable, (dir / "no-dt-opt.toml").string());
    ADD_FAILURE() << "estimators without dt-opt were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reproduce.scenarios.estimators"), std::string::npos);
  }
  // Without scenarios, the figures' tables are still required.
  std::string none = text.substr(0, text.find("[reproduce.scenarios]")) + "[system]\nusers = 4\n";
  write_file_atomic(dir / "none.toml", none);
  EXPECT_THROW((void)load_profile(kTable, (dir / "none.toml").string()), InputError);
}

TEST(ScenariosProfile, AProfileWithFiguresMayAlsoHaveWorlds) {
  const test::TempDir dir("dtec-scenarios-both");
  (void)tiny_scenarios(dir.path());  // the worlds' files
  std::string tiny = read_file(kSource / "tests/data/reproduce/tiny.toml");
  tiny.replace(tiny.find("../../../configs/paper.toml"), 27, (kSource / "configs/paper.toml").string());
  tiny.replace(tiny.find("[system]"), 8,
               "[reproduce.scenarios]\nconfigs = [\"attention-lag.toml\"]\nalgorithms = "
               "[\"avg2k\", \"dt-opt\"]\nestimators = [\"fitted\"]\nrounds = 6\ntail_rounds = 3\n"
               "[system]");
  write_file_atomic(dir / "both.toml", tiny);
  const Profile p = load_profile(kTable, (dir / "both.toml").string());
  EXPECT_TRUE(p.has_figures());
  const Plan plan = build_plan(kTable, p);
  // tiny.toml's 26 runs, and 3 controllers x 2 seeds in the world.
  EXPECT_EQ(plan.runs.size(), 26u + 6u);
  EXPECT_EQ(plan.find("avg2k", "scenario=attention-lag", 6, 1).config.system.slots_per_round, 50);
  EXPECT_NE(plan.find("avg2k", "scenario=attention-lag", 6, 1).id,
            plan.find("avg2k", "base", 6, 1).id);
}

TEST(ScenariosProfile, ATinyReproductionWritesTheSectionsAndTheChannelData) {
  const test::TempDir dir("dtec-scenarios-e2e");
  const fs::path profile = tiny_scenarios(dir.path(), "learner_profiles = [\"feedback\"]\n");
  ReproduceOptions o;
  o.profile = profile.string();
  o.out = dir / "out";
  o.jobs = 2;
  const fs::path report = reproduce(kTable, o);
  const std::string md = read_file(report);
  for (const char* s : {"## World `paper`", "## World `attention-lag`",
                        "dt-opt (paper twin) − dt-opt (fitted twin)**, paired by seed",
                        "(fitted twin)", "greedy reward", "desync (ms)",
                        "![channel of paper](scenarios/paper/channel.png)",
                        "The causal controller here", "## CDDPG with profile `feedback` against the twins",
                        "| CDDPG (profile feedback) | yes |"}) {
    EXPECT_NE(md.find(s), std::string::npos) << s << "\n" << md;
  }
  EXPECT_EQ(md.find("## Fig. 4"), std::string::npos);  // no figures in this profile
  for (const char* w : {"paper", "attention-lag"}) {
    const fs::path d = o.out / "scenarios" / w;
    EXPECT_TRUE(fs::exists(d / "channel.png")) << w;
    EXPECT_TRUE(fs::exists(d / "channel.gp")) << w;
    const std::string acf = read_file(d / "channel_autocorrelation.dat");
    EXPECT_NE(acf.find("\n0 1 1\n"), std::string::npos) << acf;
    const std::string dist = read_file(d / "channel_distribution.dat");
    EXPECT_GT(std::count(dist.begin(), dist.end(), '\n'), 50) << dist;
  }
  const std::string agg = read_file(o.out / "scenarios" / "aggregate.csv");
  // 2 worlds x (2 algorithms + dt-opt on the fitted twin + CDDPG with profile
  // feedback), and the header.
  EXPECT_EQ(std::count(agg.begin(), agg.end(), '\n'), 9) << agg;
  EXPECT_NE(agg.find("paper,cddpg,scenario=paper;learner=feedback,"), std::string::npos) << agg;
  EXPECT_NE(agg.find("attention-lag,dt-opt,scenario=attention-lag;estimator=fitted,"),
            std::string::npos)
      << agg;
  // Two shards merged give the same sections.
  for (int i = 1; i <= 2; ++i) {
    ReproduceOptions s = o;
    s.out = dir / ("shard" + std::to_string(i));
    s.shard = {i, 2};
    EXPECT_TRUE(reproduce(kTable, s).empty());
  }
  const fs::path merged = merge(kTable, dir / "merged", {dir / "shard1", dir / "shard2"}, false);
  const std::string mmd = read_file(merged);
  EXPECT_EQ(mmd.substr(mmd.find("## The twin")), md.substr(md.find("## The twin")));
  EXPECT_EQ(read_file(dir / "merged" / "scenarios" / "aggregate.csv"), agg);
}

TEST(ScenariosProfile, WithoutLearnerProfilesItsOwnLearnerIsJudgedAgainstTheTwinsAndTheBound) {
  const test::TempDir dir("dtec-scenarios-own");
  const fs::path profile = tiny_scenarios(dir.path());
  std::string text = read_file(profile);
  const std::string algorithms = "algorithms = [\"dt-opt\", \"cddpg\"]";
  text.replace(text.find(algorithms), algorithms.size(),
               "algorithms = [\"causal\", \"dt-opt\", \"cddpg\"]");
  write_file_atomic(profile, text);
  ReproduceOptions o;
  o.profile = profile.string();
  o.out = dir / "out";
  o.jobs = 2;
  const std::string md = read_file(reproduce(kTable, o));
  const std::size_t at = md.find("## CDDPG with profile `tuned` against the twins");
  ASSERT_NE(at, std::string::npos) << md;
  const std::string section = md.substr(at, md.find("\n## ", at + 1) - at);
  // Both worlds; in the paper's, causal is the bound, and its gap is also
  // given as a share of the bound's reward.
  EXPECT_NE(section.find("| attention-lag |"), std::string::npos) << section;
  const std::size_t row = section.find("| paper |");
  ASSERT_NE(row, std::string::npos) << section;
  const std::string paper = section.substr(row, section.find('\n', row) - row);
  EXPECT_NE(paper.find("(causal, "), std::string::npos) << paper;
  EXPECT_NE(paper.find("%) |"), std::string::npos) << paper;
  EXPECT_EQ(md.find("learner=feedback"), std::string::npos);
}

}  // namespace
}  // namespace dtec::reproduce
