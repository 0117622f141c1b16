// The divergence watch: training stops with DivergenceError on the first
// non-finite value, naming where it began; a state holding one is refused
// on load.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "dtec/agent/ddpg.hpp"

namespace dtec::agent {
namespace {

AgentConfig tiny_config() {
  AgentConfig c;
  c.ddpg.gamma = 0.9;
  c.ddpg.hidden_layers = 1;
  c.ddpg.hidden_units = 8;
  c.ddpg.batch_size = 8;
  c.replay.capacity = 100;
  c.ddpg.learning_starts = 16;
  return c;
}

/// Feeds `steps` transitions of reward `reward` and updates after each.
void train(DdpgAgent& agent, int steps, double reward) {
  std::vector<float> s(2, 0.5f), a(1), s2(2, -0.5f);
  for (int t = 0; t < steps; ++t) {
    agent.explore(s, a);
    agent.store(s, a, reward, s2, false);
    agent.update();
  }
}

TEST(Divergence, FiniteTrainingPassesTheCheck) {
  DdpgAgent agent(tiny_config(), replay::ReplayKind::kFreshness, 2, 1, 3);
  train(agent, 40, 1.0);
  EXPECT_GT(agent.updates(), 0u);
  EXPECT_NO_THROW(agent.check_finite());
}

TEST(Divergence, OverflowingRewardsStopTrainingAndNameTheOrigin) {
  // Rewards of 1e30 are finite in float, but their squares are not: the
  // critic's Adam second moment overflows in the first update and its
  // weights turn NaN, which the actor objective shows in the same update.
  AgentConfig c = tiny_config();
  c.ddpg.reward_scale = 1e30;
  for (const auto kind : {replay::ReplayKind::kUniform, replay::ReplayKind::kPrioritized,
                          replay::ReplayKind::kFreshness}) {
    DdpgAgent agent(c, kind, 2, 1, 3);
    try {
      train(agent, 40, 1.0);
      FAIL() << "training on 1e30 rewards did not stop";
    } catch (const DivergenceError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("is not finite"), std::string::npos) << what;
      EXPECT_NE(what.find("at update 1"), std::string::npos) << what;
      EXPECT_NE(what.find("critic"), std::string::npos) << what;
    }
    EXPECT_EQ(agent.updates(), 0u);  // the update that diverged did not count
    EXPECT_THROW(agent.check_finite(), DivergenceError);
  }
}

TEST(Divergence, ARewardThatOverflowsFloatIsRefusedWhenStored) {
  AgentConfig c = tiny_config();
  c.ddpg.reward_scale = 1e38;
  DdpgAgent agent(c, replay::ReplayKind::kUniform, 2, 1, 3);
  std::vector<float> s(2, 0.5f), a(1, 0.0f);
  try {
    agent.store(s, a, 50.0, s, false);
    FAIL() << "a reward of 5e39 was stored as a float";
  } catch (const DivergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("scaled reward"), std::string::npos) << e.what();
  }
  EXPECT_EQ(agent.replay().size(), 0u);
}

TEST(Divergence, LoadRefusesANonFiniteWeight) {
  DdpgAgent agent(tiny_config(), replay::ReplayKind::kUniform, 2, 1, 3);
  std::ostringstream out;
  agent.save(out);
  std::string bytes = out.str();
  // The actor's first weight: after the agent header (magic, version, state
  // and action dimensions: 4 x 4 bytes) and the MLP header (magic 8, version
  // 4, scalar size 4, activation 4, layer count 4, then 3 layer sizes x 8).
  const std::size_t first_weight = 16 + 8 + 4 + 4 + 4 + 4 + 3 * 8;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&bytes[first_weight], &nan, sizeof nan);
  DdpgAgent other(tiny_config(), replay::ReplayKind::kUniform, 2, 1, 4);
  std::istringstream in(bytes);
  try {
    other.load(in);
    FAIL() << "a NaN weight was loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
  }
  // The unmodified state loads.
  std::istringstream good(out.str());
  EXPECT_NO_THROW(other.load(good));
}

}  // namespace
}  // namespace dtec::agent
