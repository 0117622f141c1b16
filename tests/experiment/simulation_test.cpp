#include "dtec/experiment/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../support/learner_fixture.hpp"
#include "../support/trace_fixture.hpp"
#include "dtec/experiment/attention_trace.hpp"
#include "dtec/learner/learner_policy.hpp"
#include "dtec/experiment/output_dir.hpp"
#include "dtec/experiment/policies.hpp"
#include "dtec/experiment/summary.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("dtec-test-" + name + "-" +
                                                  std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

RunResult run_policy(const Config& c, const std::string& name, int rounds, std::uint64_t seed) {
  auto trace = make_attention_trace(c, rounds * c.system.slots_per_round, seed);
  env::DtecEnv env(c, trace);
  auto policy = make_policy(registry::builtin(), name, c, {}, env);
  RunOptions o;
  o.algorithm = name;
  o.rounds = rounds;
  o.seed = seed;
  return simulate(c, o, *policy, env);
}

TEST(Simulation, DeterministicForASeed) {
  const Config c = default_config();
  const auto a = run_policy(c, "avg", 5, 3);
  const auto b = run_policy(c, "avg", 5, 3);
  const auto other = run_policy(c, "avg", 5, 4);
  EXPECT_EQ(metrics_csv(a.rounds), metrics_csv(b.rounds));
  EXPECT_NE(metrics_csv(a.rounds), metrics_csv(other.rounds));
  ASSERT_EQ(a.rounds.size(), 5u);
}

TEST(Simulation, TwoKBaselineDeliversAndMatchesThePapersLevel) {
  // The paper's Fig. 4 text: the 2K baseline's reward "fluctuates around
  // 53"; our calibration target: delivery ≥ 0.99 (docs/model.md).
  const Config c = default_config();
  const auto r = run_policy(c, "avg2k", 20, 1);
  double reward = 0, delivery = 0;
  for (const auto& m : r.rounds) {
    reward += m.reward / 20;
    delivery += m.delivery_rate / 20;
    EXPECT_LE(m.hfqoe, 1.0);
  }
  EXPECT_GT(reward, 50.0);
  EXPECT_LT(reward, 56.0);
  EXPECT_GE(delivery, 0.99);
}

TEST(Simulation, MetricsCsvHasTheDocumentedColumns) {
  const Config c = default_config();
  const auto r = run_policy(c, "avg2k", 2, 1);
  const std::string csv = metrics_csv(r.rounds);
  EXPECT_EQ(csv.rfind("round,reward,greedy_reward,latency_ms,delivery_rate,delivered_latency_ms,"
                      "p95_latency_ms,qoe,hfqoe,twin_reward,desync_ms,",
                      0),
            0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
}

/// A learner of profile `tuned` with small networks, for `rounds` rounds of 50 slots.
RunResult run_learner(Config c, int rounds, bool noise_free,
                      RewardSource source = RewardSource::kPhysical,
                      ActionSpace space = ActionSpace::kDirect) {
  c.agent.tuned.learner.reward_source = source;
  c.agent.tuned.learner.action_space = space;
  c.system.slots_per_round = 50;
  c.agent.tuned.ddpg.hidden_units = 16;
  c.agent.tuned.ddpg.batch_size = 16;
  c.agent.tuned.ddpg.learning_starts = noise_free ? 0 : 40;
  if (noise_free) c.agent.tuned.ddpg.noise_std_start = c.agent.tuned.ddpg.noise_std_end = 0;
  auto trace = make_attention_trace(c, rounds * c.system.slots_per_round, 1);
  env::DtecEnv env(c, trace);
  auto policy = test::make_tuned_fper(c, env, 1);
  const RunOptions o = test::tuned_fper_run(rounds, 1);
  return simulate(c, o, *policy, env);
}

// The greedy reward is the noise-free action's reward on the very slot the
// learner explored: equal to the executed reward when there is no noise (to
// rounding: the world and the evaluator sum in different orders, if at all),
// different while it explores, and the executed reward for a rule.
TEST(Simulation, GreedyRewardIsTheNoiseFreeActionsOnTheSameSlots) {
  const Config c = default_config();
  for (const RoundMetrics& m : run_policy(c, "avg2k", 3, 1).rounds) {
    EXPECT_EQ(m.greedy_reward, m.reward);
  }
  const RunResult quiet = run_learner(c, 3, true);
  for (const RoundMetrics& m : quiet.rounds) EXPECT_NEAR(m.greedy_reward, m.reward, 1e-9);
  const RunResult noisy = run_learner(c, 3, false);
  int differ = 0;
  for (const RoundMetrics& m : noisy.rounds) differ += std::abs(m.greedy_reward - m.reward) > 1e-6;
  EXPECT_EQ(differ, 3) << "the exploring learner's greedy and executed rewards coincide";
}

// Under render contention the greedy allocation is priced with the slowdown
// its own load causes, as the world executes it: a noise-free learner's
// greedy and executed rewards agree there too (priced without the slowdown,
// the greedy reward came out above the executed one on every round).
TEST(Simulation, GreedyRewardCarriesTheRenderSlowdownOfItsOwnLoad) {
  Config c = default_config();
  c.world.render_contention = RenderContention::kKnee;
  c.world.render_contention_knee = 0.0;  // every load slows the server
  c.world.render_contention_slope = 1.0;
  for (const RoundMetrics& m : run_learner(c, 3, true).rounds) {
    EXPECT_NEAR(m.greedy_reward, m.reward, 1e-9) << "round " << m.round;
  }
}

// The three reward sources teach different critics: same seed, same
// exploration draws, different learning signals, so the runs part once
// updates begin; the expected one is finite (it sums over the fading).
TEST(Simulation, RewardSourcesTeachDifferentCritics) {
  const Config c = default_config();
  const RunResult twin = run_learner(c, 3, false, RewardSource::kTwin);
  const RunResult physical = run_learner(c, 3, false, RewardSource::kPhysical);
  const RunResult expected = run_learner(c, 3, false, RewardSource::kTwinExpected);
  for (const RoundMetrics& m : expected.rounds) {
    EXPECT_TRUE(std::isfinite(m.critic_loss) && std::isfinite(m.reward));
    EXPECT_GT(m.updates, 0u);
  }
  EXPECT_NE(expected.rounds.back().critic_loss, twin.rounds.back().critic_loss);
  EXPECT_NE(expected.rounds.back().critic_loss, physical.rounds.back().critic_loss);
  EXPECT_NE(twin.rounds.back().critic_loss, physical.rounds.back().critic_loss);
}

// The action spaces on one seed: all learn (updates, finite losses); the
// guided and residual learners act through dt-opt's solver, so even while
// they warm up they stay near the deadline's safe side, where the direct
// learner's uniform 4K actions miss often.
TEST(Simulation, GuidedAndResidualLearnersActThroughTheSolver) {
  const Config c = default_config();
  const RunResult direct = run_learner(c, 3, false, RewardSource::kPhysical, ActionSpace::kDirect);
  for (const ActionSpace space : {ActionSpace::kGuided, ActionSpace::kResidual}) {
    const RunResult r = run_learner(c, 3, false, RewardSource::kTwinExpected, space);
    for (const RoundMetrics& m : r.rounds) {
      EXPECT_TRUE(std::isfinite(m.critic_loss) && std::isfinite(m.reward));
      EXPECT_GT(m.updates, 0u);
    }
    // Round 2: the twin has the first round's bias estimates (round 1 plans
    // without them and misses as every twin-based policy does).
    EXPECT_GT(r.rounds[1].reward, direct.rounds[1].reward + 5.0) << "action space " << to_string(space);
    EXPECT_GT(r.rounds[1].delivery_rate, 0.9) << "action space " << to_string(space);
  }
}

/// The rewards a guided FPER-CDDPG learner stored over 3 rounds of 20
/// slots, with an actor that outputs 0 (dt-opt's planned risk) and never
/// updates, so that runs of one seed take the same actions.
std::vector<float> stored_rewards(Config c, RewardBaseline baseline, double noise_std,
                                  RewardSource source = RewardSource::kTwinExpected) {
  AgentConfig& a = c.agent.tuned;
  a.learner.reward_source = source;
  a.learner.action_space = ActionSpace::kGuided;
  a.learner.reward_baseline = baseline;
  a.ddpg.gamma = 0;
  a.ddpg.reward_offset = 0;
  a.ddpg.reward_scale = 1;
  a.ddpg.hidden_units = 16;
  a.ddpg.learning_starts = 1000000;    // never updates
  a.ddpg.noise_std_start = a.ddpg.noise_std_end = noise_std;
  c.system.slots_per_round = 20;
  const int rounds = 3;
  auto trace = make_attention_trace(c, rounds * c.system.slots_per_round, 1);
  env::DtecEnv env(c, trace);
  // μ(s) = 0, and exploration around it from the first slot.
  learner::LearnerPolicy policy(registry::builtin().at(policy::kFperCddpg), c, a, env.state_dim(), 1,
                                agent::ActorStart{0.0, false});
  const RunOptions o = test::tuned_fper_run(rounds, 1);
  simulate(c, o, policy, env);
  const auto& store = policy.agent().replay().store();
  std::vector<float> rewards;
  for (std::size_t i = 0; i < store.size(); ++i) rewards.push_back(store.reward(i));
  return rewards;
}

// reward_baseline = dt_opt subtracts dt-opt's expected reward on the slot's
// twin view: an actor that plays dt-opt's risk stores 0 (to the rounding of
// the risk's log scale), and on one seed's exploring actions the baseline
// is the same per slot whatever the actions earn.
TEST(Simulation, DtOptBaselineIsTheExpectedRewardOfDtOptsPlan) {
  const Config c = default_config();
  for (const float r : stored_rewards(c, RewardBaseline::kDtOpt, 0.0)) EXPECT_NEAR(r, 0.0, 1e-4);
  const std::vector<float> raw = stored_rewards(c, RewardBaseline::kNone, 0.3);
  const std::vector<float> relative = stored_rewards(c, RewardBaseline::kDtOpt, 0.3);
  ASSERT_EQ(raw.size(), 60u);
  ASSERT_EQ(relative.size(), raw.size());
  int moved = 0;
  for (std::size_t t = 0; t < raw.size(); ++t) {
    const double baseline = raw[t] - relative[t];
    EXPECT_GT(baseline, 20.0) << "slot " << t;  // a reward's size, not a correction's
    EXPECT_LT(baseline, 80.0) << "slot " << t;
    moved += std::abs(relative[t]) > 1e-3;
  }
  EXPECT_GT(moved, 30) << "exploring actions should earn other than dt-opt's plan";
}

// twin_hindsight labels each round's slots at the round's end, on the bias
// estimates of that round's feedback: every slot is stored (3 rounds of 20),
// dt-opt's plan still scores 0 against itself, and the labels differ from
// twin_expected's, which priced the slots on the estimates before the round.
// (The run's last round has no later feedback: its labels are the same.)
TEST(Simulation, HindsightLabelsUseTheRoundsOwnFeedback) {
  const Config c = default_config();
  const std::vector<float> own =
      stored_rewards(c, RewardBaseline::kDtOpt, 0.0, RewardSource::kTwinHindsight);
  ASSERT_EQ(own.size(), 60u);
  for (const float r : own) EXPECT_NEAR(r, 0.0, 1e-4);
  const std::vector<float> before =
      stored_rewards(c, RewardBaseline::kNone, 0.3, RewardSource::kTwinExpected);
  const std::vector<float> after =
      stored_rewards(c, RewardBaseline::kNone, 0.3, RewardSource::kTwinHindsight);
  ASSERT_EQ(after.size(), before.size());
  int differ = 0;
  for (std::size_t t = 0; t < 40; ++t) differ += std::abs(after[t] - before[t]) > 1e-3;
  EXPECT_GT(differ, 30) << "hindsight labels should move with the round's feedback";
  for (std::size_t t = 40; t < 60; ++t) EXPECT_NEAR(after[t], before[t], 1e-4) << "slot " << t;
}

// reward_baseline = dt_opt_measured: minus dt-opt's plan priced at the
// slot's measured gains and rate biases. Against the physical reward it is a
// control variate: with the actor at dt-opt's risk, the stored rewards
// spread far less than the physical ones (a deep fade lowers both terms),
// and what it subtracts is a reward's size.
TEST(Simulation, MeasuredBaselineCancelsMostOfAPhysicalRewardsSpread) {
  const Config c = default_config();
  const std::vector<float> raw =
      stored_rewards(c, RewardBaseline::kNone, 0.0, RewardSource::kPhysical);
  const std::vector<float> relative =
      stored_rewards(c, RewardBaseline::kDtOptMeasured, 0.0, RewardSource::kPhysical);
  ASSERT_EQ(raw.size(), 60u);
  ASSERT_EQ(relative.size(), raw.size());
  auto spread = [](const std::vector<float>& v, std::size_t from) {
    double mean = 0, square = 0;
    for (std::size_t i = from; i < v.size(); ++i) mean += v[i] / double(v.size() - from);
    for (std::size_t i = from; i < v.size(); ++i) square += (v[i] - mean) * (v[i] - mean);
    return std::sqrt(square / double(v.size() - from));
  };
  for (std::size_t t = 0; t < raw.size(); ++t) {
    const double baseline = raw[t] - relative[t];
    EXPECT_GT(baseline, 20.0) << "slot " << t;
    EXPECT_LT(baseline, 80.0) << "slot " << t;
  }
  // From round 2, once the twin has bias estimates (round 1 plans without).
  EXPECT_LT(spread(relative, 20), 0.25 * spread(raw, 20));
}

TEST(Simulation, OutputsAreWrittenAndAFinishedRunIsNotOverwritten) {
  const Config c = default_config();
  const fs::path dir = temp_dir("outputs");
  prepare_output_dir(dir, false);
  RunOptions o;
  o.algorithm = "avg2k";
  o.rounds = 2;
  o.seed = 1;
  o.out_dir = dir;
  write_outputs(c, o, run_policy(c, "avg2k", 2, 1));
  EXPECT_TRUE(fs::exists(dir / "metrics.csv"));
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  const Config back = load_config((dir / "config.toml").string());
  EXPECT_EQ(to_toml(back), to_toml(c));
  EXPECT_THROW(prepare_output_dir(dir, false), InputError);
  EXPECT_NO_THROW(prepare_output_dir(dir, true));
  std::ofstream(dir / "file") << "x";
  EXPECT_THROW(prepare_output_dir(dir / "file", false), InputError);
  fs::remove_all(dir);
}

TEST(Simulation, CacheMustMatchTheConfiguration) {
  Config c = default_config();
  const fs::path dir = temp_dir("cache");
  fs::create_directories(dir);
  auto trace = make_attention_trace(c, 300, 1);
  gaze::save_trace(dir / "t.bin", *trace);
  c.gaze.source = GazeSource::kCache;
  c.gaze.cache_file = (dir / "t.bin").string();
  EXPECT_EQ(make_attention_trace(c, 300, 1)->counts, trace->counts);
  EXPECT_THROW(make_attention_trace(c, 301, 1), InputError);  // too short
  Config other = c;
  other.system.frames_per_gop = 8;  // tiled differently
  EXPECT_THROW(make_attention_trace(other, 300, 1), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dtec::experiment
