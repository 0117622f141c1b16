#include "dtec/config/config.hpp"

#include <gtest/gtest.h>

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
        BadCase{"[system]\nresolution_sd_range = [0.3, 0.2]\n", "lo <= hi"},
        BadCase{"[system]\nusers = \n", "invalid TOML"},
        BadCase{"system = 3\n", "[system] must be a table"},
        BadCase{"[gaze]\nsource = \"cache\"\n", "gaze.cache_file: required"},
        BadCase{"[world]\nbias_max = 1.0\n", "world.bias_max"},
        BadCase{"[system]\nuser_positions_m = [[1, 2], [3]]\n", "[x, y] pairs"},
        BadCase{"[agent.paper]\nstratified = 1\n", "agent.paper.stratified: expected true or false"},
        BadCase{"[agent.tuned]\nlearnig_rate = 1\n", "unknown key 'agent.tuned.learnig_rate'"},
        BadCase{"[agent]\ndefault_profile = \"fast\"\n", "agent.default_profile"},
        BadCase{"[agent.paper]\ngamma = 1.0\n", "agent.paper.gamma: expected a number in [0, 1)"},
        BadCase{"[agent.other]\ngamma = 0.5\n", "unknown key 'agent.other'"},
        BadCase{"[agent.paper]\ntrain_freq = 2\n",
                "bad.toml:2: agent.paper.train_freq was renamed: write agent.paper.gradient_steps"},
        BadCase{"[agent.tuned]\nreward_source = \"both\"\n",
                "agent.tuned.reward_source: expected one of \"twin\", \"physical\", \"twin_expected\", got \"both\""},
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

TEST(Config, MissingFileIsInputError) {
  EXPECT_THROW(load_config("/nonexistent/dtec.toml"), InputError);
  EXPECT_THROW(load_config("/tmp"), InputError);
}

}  // namespace
}  // namespace dtec
