#include "dtec/config/config.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dtec/util/error.hpp"

namespace dtec {
namespace {

TEST(Config, DefaultsAreThePapers) {
  const Config c = default_config();
  EXPECT_EQ(c.system.users, 4);
  EXPECT_EQ(c.system.frames_per_gop, 16);
  EXPECT_EQ(c.system.tiles(), 16);
  EXPECT_DOUBLE_EQ(c.system.deadline_s, 0.150);
  EXPECT_DOUBLE_EQ(c.system.bandwidth_max_hz, 10e6);
  EXPECT_DOUBLE_EQ(c.system.cpu_max_hz, 15e9);
  EXPECT_DOUBLE_EQ(c.system.tile_bits_max, 12441600);
  EXPECT_DOUBLE_EQ(c.system.tile_bits_th, 460800);
  EXPECT_DOUBLE_EQ(c.system.compression_ratio, 300);
}

TEST(Config, ResolvedTomlRoundTrips) {
  Config c = default_config();
  c.system.users = 2;
  c.system.deadline_s = 0.123456789;
  c.gaze.source = GazeSource::kCache;
  c.gaze.cache_file = "a \"quoted\" path";
  c.system.hfqoe_horizon = FairnessHorizon::kWindow;
  const std::string text = to_toml(c);
  const Config back = parse_config(text, "roundtrip.toml");
  EXPECT_EQ(to_toml(back), text);
  EXPECT_EQ(back.system.users, 2);
  EXPECT_EQ(back.gaze.cache_file, "a \"quoted\" path");
  EXPECT_EQ(back.system.hfqoe_horizon, FairnessHorizon::kWindow);
}

TEST(Config, ControlCharactersInStringsRoundTrip) {
  // Fuzzer finding (config target): a path given with TOML escapes such as
  // "\n" was written back raw into config.toml, which then did not read.
  const Config c = parse_config("[gaze]\ncache_file = \"a\\nb\\u0001c\\td\\u007Fe\\\\f\"\n", "esc.toml");
  EXPECT_EQ(c.gaze.cache_file, std::string("a\nb\x01" "c\td\x7F" "e\\f"));
  const std::string text = to_toml(c);
  EXPECT_NE(text.find("cache_file = \"a\\u000Ab\\u0001c\td\\u007Fe\\\\f\""), std::string::npos)
      << text;
  const Config back = parse_config(text, "resolved.toml");
  EXPECT_EQ(back.gaze.cache_file, c.gaze.cache_file);
  EXPECT_EQ(to_toml(back), text);
}

TEST(Config, PaperFileLoads) {
  const Config c = load_config(std::string(DTEC_SOURCE_DIR) + "/configs/paper.toml");
  EXPECT_EQ(to_toml(c), to_toml(default_config()));
}

struct BadCase {
  const char* text;
  const char* message_part;
};

class ConfigBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(ConfigBad, IsRejectedWithFileLineAndKey) {
  try {
    parse_config(GetParam().text, "bad.toml");
    FAIL() << "accepted: " << GetParam().text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().message_part), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.toml"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ConfigBad,
    ::testing::Values(
        BadCase{"[system]\nusers = 0\n", "bad.toml:2: system.users: expected an integer in [1"},
        BadCase{"[system]\nusers = 2.5\n", "system.users: expected an integer"},
        BadCase{"[system]\nuserz = 4\n", "bad.toml:2: unknown key 'system.userz'"},
        BadCase{"[sytem]\nusers = 4\n", "unknown section or key 'sytem'"},
        BadCase{"[system]\ndeadline_s = -1\n", "system.deadline_s: expected a number in (0, inf]"},
        BadCase{"[system]\ndeadline_s = nan\n", "system.deadline_s"},
        BadCase{"[system]\ndeadline_s = inf\n", "system.deadline_s"},
        BadCase{"[system]\ndeadline_s = \"fast\"\n", "system.deadline_s: expected a number"},
        BadCase{"[system]\ncycles_per_bit = [800, 900]\n", "expected an array of 3 numbers"},
        BadCase{"[system]\nhfqoe_horizon = \"forever\"\n", "one of \"run\", \"window\", \"round\""},
        BadCase{"[system]\nusers = 5\n", "user_positions_m has 4 entries but system.users = 5"},
        BadCase{"[system]\nusers = 5\n", "or set system.user_placement = \"extend_uniform\""},
        BadCase{"[system]\nuser_placement = \"random\"\n",
                "bad.toml:2: system.user_placement: expected one of \"listed\", \"extend_uniform\", "
                "got \"random\""},
        BadCase{"[system]\nplacement_seed = -1\n", "bad.toml:2: system.placement_seed"},
        BadCase{"[system]\nplacement_seed = 1.5\n", "system.placement_seed: expected an integer"},
        BadCase{"[system]\nusers = 6\nuser_placement = \"extend_uniform\"\n"
                "user_positions_m = [[1, 2], [0, 0]]\n",
                "system.user_positions_m[1] is at the BS position"},
        BadCase{"[system]\nresolution_sd_range = [0.3, 0.2]\n", "lo <= hi"},
        BadCase{"[system]\nusers = \n", "invalid TOML"},
        BadCase{"system = 3\n", "[system] must be a table"},
        BadCase{"[gaze]\nsource = \"cache\"\n", "gaze.cache_file: required"},
        BadCase{"[world]\nbias_max = 1.0\n", "world.bias_max"},
        BadCase{"[world]\nrician_k_factor_db = [4.0, 7.0, 10.0]\n",
                "world.rician_k_factor_db has 3 values but system.users = 4"},
        BadCase{"[world]\nshadowing_std_db = [3.0, -1.0]\n", "world.shadowing_std_db"},
        BadCase{"[system]\nuser_positions_m = [[1, 2], [3]]\n", "[x, y] pairs"},
        BadCase{"[agent.paper]\nstratified = 1\n", "agent.paper.stratified: expected true or false"},
        BadCase{"[agent.tuned]\nlearnig_rate = 1\n", "unknown key 'agent.tuned.learnig_rate'"},
        BadCase{"[agent]\ndefault_profile = \"fast\"\n", "agent.default_profile"},
        BadCase{"[agent.paper]\ngamma = 1.0\n", "agent.paper.gamma: expected a number in [0, 1)"},
        BadCase{"[agent.other]\ngamma = 0.5\n", "unknown key 'agent.other'"},
        BadCase{"[agent.paper]\ntrain_freq = 2\n",
                "bad.toml:2: agent.paper.train_freq was renamed: write agent.paper.gradient_steps"},
        BadCase{"[agent.tuned]\nreward_source = \"both\"\n",
                "agent.tuned.reward_source: expected one of \"twin\", \"physical\", \"twin_expected\", "
                "\"twin_hindsight\", got \"both\""},
        BadCase{"[agent.tuned]\nreward_baseline = \"mean\"\n",
                "agent.tuned.reward_baseline: expected one of \"none\", \"dt_opt\", \"dt_opt_measured\", got \"mean\""},
        BadCase{"[agent.paper]\nreward_baseline = \"dt_opt\"\n",
                "agent.paper.reward_baseline = \"dt_opt\" needs agent.paper.gamma = 0"},
        BadCase{"[agent.tuned]\naction_space = \"joint\"\n",
                "agent.tuned.action_space: expected one of \"direct\", \"guided\", \"residual\", got \"joint\""},
        BadCase{"[agent.paper]\nguided_miss_risk_range = [0.1, 0.01]\n",
                "agent.paper.guided_miss_risk_range: expected lo <= hi"},
        BadCase{"[agent.paper]\nguided_miss_risk_range = [0.0, 0.01]\n",
                "agent.paper.guided_miss_risk_range"},
        BadCase{"[gaze]\nneighbourhood = \"hexagonal\"\n",
                "gaze.neighbourhood: expected one of \"chebyshev\", \"manhattan\""},
        BadCase{"[twin]\nattention_prediction = \"psychic\"\n", "twin.attention_prediction"},
        BadCase{"[twin]\nbias_estimator = \"oracle\"\n", "twin.bias_estimator"},
        BadCase{"[gaze]\nsource = \"camera\"\n",
                "gaze.source: expected one of \"synthetic\", \"dataset\", \"cache\""},
        BadCase{"", "bad.toml: empty configuration"},
        BadCase{"# nothing but a comment\n\n", "bad.toml: empty configuration"}));

// Every action space with every reward source is legal; the dt_opt and
// dt_opt_measured baselines only with gamma = 0. The refusal names the
// profile's four keys.
TEST(Config, LearnerCombinationsAreTheTablesRows) {
  int refused = 0;
  for (const char* space : {"direct", "guided", "residual"}) {
    for (const char* source : {"twin", "physical", "twin_expected", "twin_hindsight"}) {
      for (const char* baseline : {"none", "dt_opt", "dt_opt_measured"}) {
        for (const char* gamma : {"0.0", "0.5"}) {
          const std::string text = std::string("[agent.paper]\naction_space = \"") + space +
                                   "\"\nreward_source = \"" + source +
                                   "\"\nreward_baseline = \"" + baseline + "\"\ngamma = " +
                                   gamma + "\n";
          const bool legal = std::string(baseline) == "none" || std::string(gamma) == "0.0";
          try {
            (void)parse_config(text, "combo.toml");
            EXPECT_TRUE(legal) << text;
          } catch (const InputError& e) {
            ++refused;
            EXPECT_FALSE(legal) << text;
            const std::string m = e.what();
            for (const std::string& key :
                 {std::string("agent.paper.gamma = 0"), "action_space = \"" + std::string(space),
                  "reward_source = \"" + std::string(source), std::string("gamma = 0.5")}) {
              EXPECT_NE(m.find(key), std::string::npos) << m;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(refused, 24);
}

// Profile `feedback` is tuned taught by the world: the physical reward, the
// measured baseline, the feedback state features and less noise; it can be
// the default profile, and its keys are read like the others'.
TEST(Config, FeedbackProfileIsTunedTaughtByTheWorld) {
  const Config d = default_config();
  const AgentConfig& f = d.agent.feedback;
  EXPECT_EQ(f.learner.reward_source, RewardSource::kPhysical);
  EXPECT_EQ(f.learner.reward_baseline, RewardBaseline::kDtOptMeasured);
  EXPECT_EQ(f.learner.state_features, StateFeatures::kFeedback);
  EXPECT_EQ(d.agent.tuned.learner.state_features, StateFeatures::kTwin);
  EXPECT_LT(f.ddpg.noise_std_start, d.agent.tuned.ddpg.noise_std_start);
  EXPECT_EQ(f.learner.action_space, d.agent.tuned.learner.action_space);
  EXPECT_EQ(f.ddpg.gamma, 0.0);
  const Config c = parse_config(
      "[agent]\ndefault_profile = \"feedback\"\n[agent.feedback]\nstate_features = \"twin\"\n",
      "feedback.toml");
  EXPECT_EQ(c.agent.default_profile, "feedback");
  EXPECT_EQ(&c.agent.profile("feedback"), &c.agent.feedback);
  EXPECT_EQ(c.agent.feedback.learner.state_features, StateFeatures::kTwin);
  EXPECT_EQ(c.agent.feedback.learner.reward_source, RewardSource::kPhysical);
}

// Profile `gated` is feedback behind the deployment gate; the gate needs the
// measured baseline, and a profile that asks for it with another is refused
// naming both keys.
TEST(Config, GatedProfileIsFeedbackBehindTheGate) {
  const Config d = default_config();
  const AgentConfig& g = d.agent.gated;
  EXPECT_EQ(g.learner.deployment, Deployment::kGated);
  EXPECT_EQ(d.agent.feedback.learner.deployment, Deployment::kLearner);
  EXPECT_EQ(d.agent.tuned.learner.deployment, Deployment::kLearner);
  EXPECT_EQ(d.agent.paper.learner.deployment, Deployment::kLearner);
  EXPECT_EQ(g.learner.reward_baseline, d.agent.feedback.learner.reward_baseline);
  EXPECT_EQ(g.ddpg.noise_std_start, d.agent.feedback.ddpg.noise_std_start);
  EXPECT_EQ(g.learner.gate_probe_share, 0.1);
  EXPECT_EQ(g.learner.gate_window_rounds, 20);
  const Config c = parse_config(
      "[agent]\ndefault_profile = \"gated\"\n[agent.gated]\ngate_probe_share = 0.2\n"
      "gate_window_rounds = 8\n",
      "gated.toml");
  EXPECT_EQ(&c.agent.profile("gated"), &c.agent.gated);
  EXPECT_EQ(c.agent.gated.learner.gate_probe_share, 0.2);
  EXPECT_EQ(c.agent.gated.learner.gate_window_rounds, 8);
  try {
    parse_config("[agent.tuned]\ndeployment = \"gated\"\n", "t.toml");
    FAIL() << "a gate over the dt_opt baseline was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("agent.tuned.deployment"), std::string::npos) << m;
    EXPECT_NE(m.find("agent.tuned.reward_baseline = \"dt_opt_measured\""), std::string::npos) << m;
  }
  EXPECT_EQ(g.learner.channel_belief, ChannelBelief::kTwin);
  EXPECT_EQ(parse_config("[agent.gated]\nchannel_belief = \"fitted\"\n", "s.toml")
                .agent.gated.learner.channel_belief,
            ChannelBelief::kFitted);
  try {
    // The paper's profile reads no view: a belief of its own would change nothing.
    parse_config("[agent.paper]\nchannel_belief = \"fitted\"\n", "p.toml");
    FAIL() << "a belief that nothing reads was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("agent.paper.channel_belief = \"fitted\""), std::string::npos) << m;
  }
  for (const char* bad : {"gate_probe_share = 0.0", "gate_probe_share = 0.5", "gate_window_rounds = 1",
                          "deployment = \"sometimes\"", "channel_belief = \"mean\""}) {
    EXPECT_THROW(parse_config(std::string("[agent.gated]\n") + bad + "\n", "b.toml"), InputError)
        << bad;
  }
}

TEST(Config, ProfileKeysReachTheirOwners) {
  const Config c = parse_config(
      "[agent.tuned]\nalpha = 0.5\nbeta = 0.25\nepsilon = 0.01\nfreshness_epsilon = 0.02\n"
      "mu = 0.5\nbuffer_size = 77\nstratified = false\ngradient_steps = 3\n"
      "reward_source = \"twin\"\noffline_rounds = 9\nlearning_starts = 5\nbatch_size = 7\n"
      "action_space = \"guided\"\nguided_miss_risk_range = [0.001, 0.02]\n",
      "keys.toml");
  const AgentConfig& a = c.agent.tuned;
  EXPECT_EQ(a.replay.priority_exponent, 0.5);
  EXPECT_EQ(a.replay.importance_exponent, 0.25);
  EXPECT_EQ(a.replay.priority_epsilon, 0.01);
  EXPECT_EQ(a.replay.freshness_epsilon, 0.02);
  EXPECT_EQ(a.replay.mu, 0.5);
  EXPECT_EQ(a.replay.capacity, 77);
  EXPECT_FALSE(a.replay.stratified);
  EXPECT_EQ(a.learner.gradient_steps, 3);
  EXPECT_EQ(a.learner.reward_source, RewardSource::kTwin);
  EXPECT_EQ(a.learner.offline_rounds, 9);
  EXPECT_EQ(a.ddpg.learning_starts, 5);
  EXPECT_EQ(a.ddpg.batch_size, 7);
  EXPECT_EQ(a.learner.action_space, ActionSpace::kGuided);
  EXPECT_EQ(a.learner.guided_miss_risk_range[0], 0.001);
  EXPECT_EQ(a.learner.guided_miss_risk_range[1], 0.02);
  // The resolved file keeps the SB3 / PER key names.
  const std::string text = to_toml(c);
  for (const char* line : {"alpha = 0.5", "beta = 0.25", "epsilon = 0.01", "buffer_size = 77",
                           "gradient_steps = 3", "reward_source = \"twin\"",
                           "action_space = \"guided\""}) {
    EXPECT_NE(text.find(line), std::string::npos) << line;
  }
  EXPECT_EQ(text.find("train_freq"), std::string::npos);
  EXPECT_EQ(default_config().agent.tuned.learner.reward_source, RewardSource::kTwinExpected);
  EXPECT_EQ(default_config().agent.paper.learner.reward_source, RewardSource::kTwin);
  EXPECT_EQ(default_config().agent.tuned.learner.action_space, ActionSpace::kGuided);
  EXPECT_EQ(default_config().agent.paper.learner.action_space, ActionSpace::kDirect);
}

TEST(Config, RenamedKeyInAnOverrideNamesTheNewKey) {
  try {
    apply_overrides(default_config(), {"agent.tuned.train_freq=2"});
    FAIL() << "train_freq accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--set agent.tuned.train_freq=2: agent.tuned.train_freq "
                                         "was renamed: write agent.tuned.gradient_steps"),
              std::string::npos)
        << e.what();
  }
}

// The placement rule of users beyond the listed positions (docs/model.md, "Scenario").
double distance_m(const std::array<double, 2>& p) { return std::hypot(p[0], p[1]); }
double angle_rad(const std::array<double, 2>& p) { return std::atan2(p[1], p[0]); }

Config extended(int users, std::uint64_t seed = 1) {
  Config c = default_config();
  c.system.users = users;
  c.system.user_placement = UserPlacement::kExtendUniform;
  c.system.placement_seed = seed;
  validate(c);
  return c;
}

TEST(Placement, ListedUsesTheFirstKPositions) {
  Config c = default_config();
  c.system.users = 2;
  const auto p = placed_user_positions_m(c.system);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0], (std::array<double, 2>{23, 1}));  // the two farthest of Table II
  EXPECT_EQ(p[1], (std::array<double, 2>{20, 0}));
  c.system.user_placement = UserPlacement::kExtendUniform;  // the same while K ≤ P
  EXPECT_EQ(placed_user_positions_m(c.system), p);
  c.system.users = 4;
  EXPECT_EQ(placed_user_positions_m(c.system), c.system.user_positions_m);
}

TEST(Placement, ExtendUniformKeepsTheListedAndDrawsWithinTheirRanges) {
  const Config c = extended(64);
  const auto p = placed_user_positions_m(c.system);
  ASSERT_EQ(p.size(), 64u);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(p[k], c.system.user_positions_m[k]) << k;
  // Table II's users: 11.18 m (P_3) to 23.02 m (P_1), angles 0 (P_2) to atan(1/2) (P_3).
  const double d_min = std::hypot(10.0, 5.0), d_max = std::hypot(23.0, 1.0);
  const double a_max = std::atan2(5.0, 10.0);
  double lo = d_max, hi = d_min;
  for (std::size_t k = 4; k < p.size(); ++k) {
    EXPECT_GE(distance_m(p[k]), d_min - 1e-12) << k;
    EXPECT_LE(distance_m(p[k]), d_max + 1e-12) << k;
    EXPECT_GE(angle_rad(p[k]), -1e-12) << k;
    EXPECT_LE(angle_rad(p[k]), a_max + 1e-12) << k;
    lo = std::min(lo, distance_m(p[k]));
    hi = std::max(hi, distance_m(p[k]));
  }
  EXPECT_LT(lo, d_min + 3.0);  // spread over the range, not stuck at one point
  EXPECT_GT(hi, d_max - 3.0);
}

TEST(Placement, SixtyFourUsersStandAtDistinctPositionsOffTheBs) {
  for (const std::uint64_t seed : {1u, 2u, 7u}) {
    const auto p = placed_user_positions_m(extended(64, seed).system);
    ASSERT_EQ(p.size(), 64u);
    auto sorted = p;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "seed " << seed;
    for (std::size_t k = 0; k < p.size(); ++k) {
      EXPECT_GT(distance_m(p[k]), 1.0) << "user " << k << ", seed " << seed;  // BS at (0, 0)
    }
  }
}

TEST(Placement, DeterministicForItsSeedAndNested) {
  const auto a = placed_user_positions_m(extended(16).system);
  EXPECT_EQ(placed_user_positions_m(extended(16).system), a);
  const auto eight = placed_user_positions_m(extended(8).system);
  EXPECT_TRUE(std::equal(eight.begin(), eight.end(), a.begin()));  // K = 8 ⊂ K = 16
  const auto other = placed_user_positions_m(extended(16, 2).system);
  EXPECT_TRUE(std::equal(other.begin(), other.begin() + 4, a.begin()));
  EXPECT_NE(other, a);
  // The resolved file gives the same positions.
  EXPECT_EQ(placed_user_positions_m(parse_config(to_toml(extended(16)), "r.toml").system), a);
  // The distances docs/model.md ("Scenario") quotes for Table II and seed 1.
  const double documented_m[] = {14.39, 19.73, 15.68, 11.68, 17.92, 21.69,
                                 15.31, 19.77, 16.54, 19.44, 21.01, 14.64};
  for (std::size_t k = 4; k < 16; ++k) EXPECT_NEAR(distance_m(a[k]), documented_m[k - 4], 0.005) << k;
}

TEST(Placement, SectorAcrossAngleZeroAndASingleListedUser) {
  Config c = default_config();
  c.system.bs_position_m = {1, 1};
  c.system.user_positions_m = {{1 + 10 * std::cos(0.2), 1 + 10 * std::sin(0.2)},
                               {1 + 20 * std::cos(-0.3), 1 + 20 * std::sin(-0.3)}};
  c.system.users = 40;
  c.system.user_placement = UserPlacement::kExtendUniform;
  validate(c);
  const auto p = placed_user_positions_m(c.system);
  for (std::size_t k = 2; k < p.size(); ++k) {
    const std::array<double, 2> rel{p[k][0] - 1, p[k][1] - 1};
    EXPECT_GE(angle_rad(rel), -0.3 - 1e-12) << k;  // the 0.5 rad arc, not the 5.8 rad one
    EXPECT_LE(angle_rad(rel), 0.2 + 1e-12) << k;
    EXPECT_GE(distance_m(rel), 10 - 1e-12) << k;
    EXPECT_LE(distance_m(rel), 20 + 1e-12) << k;
  }
  c.system.user_positions_m = {{3, 4}};
  c.system.users = 3;
  for (const auto& q : placed_user_positions_m(c.system)) {
    EXPECT_NEAR(q[0], 3, 1e-12);
    EXPECT_NEAR(q[1], 4, 1e-12);
  }
}

TEST(Placement, ExtendUniformNeedsAListedPosition) {
  // The reader refuses an empty list; a configuration built in code meets validate().
  Config c = default_config();
  c.system.users = 2;
  c.system.user_placement = UserPlacement::kExtendUniform;
  c.system.user_positions_m.clear();
  try {
    validate(c);
    FAIL() << "no listed position accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("system.user_positions_m: system.user_placement = "
                                         "\"extend_uniform\" draws from"),
              std::string::npos)
        << e.what();
  }
}

TEST(Placement, KeysParseRoundTripAndOverride) {
  const Config c = parse_config(
      "[system]\nusers = 8\nuser_placement = \"extend_uniform\"\nplacement_seed = 7\n", "p.toml");
  EXPECT_EQ(c.system.user_placement, UserPlacement::kExtendUniform);
  EXPECT_EQ(c.system.placement_seed, 7u);
  EXPECT_EQ(placed_user_positions_m(c.system).size(), 8u);
  const std::string text = to_toml(c);
  EXPECT_NE(text.find("user_placement = \"extend_uniform\""), std::string::npos) << text;
  EXPECT_EQ(to_toml(parse_config(text, "resolved.toml")), text);
  EXPECT_EQ(default_config().system.user_placement, UserPlacement::kListed);
  // `dtec run --set system.users=8` needs the rule named explicitly.
  EXPECT_THROW(apply_overrides(default_config(), {"system.users=8"}), InputError);
  const Config o = apply_overrides(default_config(),
                                   {"system.users=8", "system.user_placement=extend_uniform"});
  EXPECT_EQ(placed_user_positions_m(o.system), placed_user_positions_m(extended(8).system));
}

TEST(Config, MissingFileIsInputError) {
  EXPECT_THROW(load_config("/nonexistent/dtec.toml"), InputError);
  EXPECT_THROW(load_config("/tmp"), InputError);
}

}  // namespace
}  // namespace dtec
