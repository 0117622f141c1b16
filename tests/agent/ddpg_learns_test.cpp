// Does DDPG learn? A 1-D target-tracking task with a known optimum: the
// state is a target x ~ U[−1, 1], the action a ∈ [−1, 1], the reward
// −(a − x)²; the optimal policy is a = x with reward 0. Each replay variant
// must get within the stated tolerance of the optimum in a bounded number
// of updates.
#include <gtest/gtest.h>

#include <atomic>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <sstream>
#include <vector>

#include "dtec/agent/ddpg.hpp"
#include "../support/allocation_counter.hpp"

namespace dtec::agent {
namespace {

AgentConfig small_config() {
  AgentConfig c;
  c.ddpg.gamma = 0.0;  // one-step task: Q is the reward
  c.ddpg.tau = 0.05;
  c.ddpg.actor_learning_rate = 1e-3;
  c.ddpg.critic_learning_rate = 2e-3;
  c.ddpg.hidden_layers = 2;
  c.ddpg.hidden_units = 64;
  c.ddpg.batch_size = 32;
  c.replay.capacity = 2000;
  c.ddpg.learning_starts = 200;
  c.ddpg.noise_std_start = 0.3;
  c.ddpg.noise_std_end = 0.05;
  c.ddpg.noise_decay_slots = 1500;
  return c;
}

/// Trains for `steps` steps and returns the greedy policy's mean reward on
/// 200 fresh targets.
double train_tracking_impl(replay::ReplayKind kind, int steps, std::uint64_t seed,
                           const AgentConfig& config = small_config()) {
  DdpgAgent agent(config, kind, 1, 1, seed);
  Rng env(seed + 100);
  std::vector<float> s(1), a(1), s2(1);
  s[0] = static_cast<float>(env.uniform(-1, 1));
  for (int t = 0; t < steps; ++t) {
    agent.explore(s, a);
    const double r = -(a[0] - s[0]) * (a[0] - s[0]);
    s2[0] = static_cast<float>(env.uniform(-1, 1));
    agent.store(s, a, r, s2, false);
    agent.update();
    s = s2;
  }
  double total = 0;
  for (int i = 0; i < 200; ++i) {
    s[0] = static_cast<float>(-1.0 + 2.0 * (i + 0.5) / 200);
    agent.act(s, a);
    total += -(a[0] - s[0]) * (a[0] - s[0]);
  }
  return total / 200;
}

double train_tracking(replay::ReplayKind kind, int steps, std::uint64_t seed) {
  const double r = train_tracking_impl(kind, steps, seed);
  ::testing::Test::RecordProperty("greedy_mean_reward", std::to_string(r));
  std::printf("greedy mean reward after %d steps: %.5f\n", steps, r);
  return r;
}

// A random policy scores −2/3 on average and a = 0 scores −1/3; we ask for
// an RMS error below 0.1 (mean reward ≥ −0.01) after 3000 updates.
TEST(DdpgLearns, UniformReplay) {
  EXPECT_GT(train_tracking(replay::ReplayKind::kUniform, 3200, 1), -0.01);
}
TEST(DdpgLearns, PrioritizedReplay) {
  EXPECT_GT(train_tracking(replay::ReplayKind::kPrioritized, 3200, 1), -0.01);
}
TEST(DdpgLearns, FreshnessPrioritizedReplay) {
  EXPECT_GT(train_tracking(replay::ReplayKind::kFreshness, 3200, 1), -0.01);
}
// TD3 on the same task, with γ > 0 so that its two target critics and the
// smoothed target action are in play (the next state is independent of the
// action, so the optimum is still a = x). Its actor steps half as often.
TEST(DdpgLearns, Td3WithFreshnessPrioritizedReplay) {
  AgentConfig c = small_config();
  c.ddpg.td3 = true;
  c.ddpg.gamma = 0.5;
  const double r = train_tracking_impl(replay::ReplayKind::kFreshness, 4000, 1, c);
  std::printf("TD3 greedy mean reward after 4000 steps: %.5f\n", r);
  EXPECT_GT(r, -0.01);
}

// TD3's delayed actor: with policy_delay = 3 the actor changes on every
// third update only, while the critics change on every one; a state saved
// with TD3 continues exactly and does not load into a DDPG agent.
TEST(Ddpg, Td3DelaysTheActorAndSavesBothCritics) {
  AgentConfig c = small_config();
  c.ddpg.td3 = true;
  c.ddpg.gamma = 0.9;
  c.ddpg.policy_delay = 3;
  c.ddpg.learning_starts = 40;
  DdpgAgent agent(c, replay::ReplayKind::kFreshness, 1, 1, 2);
  Rng env(5);
  std::vector<float> s(1), a(1), s2(1);
  auto step = [&](DdpgAgent& who, Rng& e) {
    s[0] = static_cast<float>(e.uniform(-1, 1));
    who.explore(s, a);
    s2[0] = static_cast<float>(e.uniform(-1, 1));
    who.store(s, a, -(a[0] - s[0]) * (a[0] - s[0]), s2, false);
    return who.update();
  };
  while (agent.updates() == 0) step(agent, env);
  for (int u = 1; u < 10; ++u) {
    const nn::Mlp actor = agent.actor(), critic = agent.critic();
    const UpdateStats st = step(agent, env);
    ASSERT_TRUE(st.updated);
    const bool actor_moved = agent.actor().layers()[0].weight != actor.layers()[0].weight;
    EXPECT_EQ(actor_moved, (agent.updates() % 3) == 0) << "update " << agent.updates();
    EXPECT_TRUE(agent.critic().layers()[0].weight != critic.layers()[0].weight);
  }
  std::stringstream state;
  agent.save(state);
  DdpgAgent copy(c, replay::ReplayKind::kFreshness, 1, 1, 77);
  copy.load(state);
  Rng env_copy = env;
  for (int t = 0; t < 20; ++t) {
    const UpdateStats x = step(agent, env), y = step(copy, env_copy);
    ASSERT_EQ(x.critic_loss, y.critic_loss) << "step " << t;
  }
  std::stringstream again;
  agent.save(again);
  AgentConfig plain = c;
  plain.ddpg.td3 = false;
  DdpgAgent ddpg(plain, replay::ReplayKind::kFreshness, 1, 1, 2);
  try {
    ddpg.load(again);
    FAIL() << "a TD3 state loaded into a DDPG agent";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("td3"), std::string::npos) << e.what();
  }
}

TEST(Ddpg, DeterministicForASeedAndSaveLoadContinuesExactly) {
  auto run = [](DdpgAgent& agent, Rng& env, int steps) {
    std::vector<float> s(1), a(1), s2(1);
    s[0] = static_cast<float>(env.uniform(-1, 1));
    double sum = 0;
    for (int t = 0; t < steps; ++t) {
      agent.explore(s, a);
      const double r = -(a[0] - s[0]) * (a[0] - s[0]);
      s2[0] = static_cast<float>(env.uniform(-1, 1));
      agent.store(s, a, r, s2, false);
      sum += agent.update().critic_loss + a[0];
      s = s2;
    }
    return sum;
  };
  AgentConfig c = small_config();
  c.ddpg.learning_starts = 50;
  DdpgAgent a(c, replay::ReplayKind::kFreshness, 1, 1, 7), b(c, replay::ReplayKind::kFreshness, 1, 1, 7);
  Rng ea(3), eb(3);
  EXPECT_EQ(run(a, ea, 300), run(b, eb, 300));
  // Save a, load into a fresh agent with another seed: both continue identically.
  std::stringstream state;
  a.save(state);
  DdpgAgent c2(c, replay::ReplayKind::kFreshness, 1, 1, 99);
  c2.load(state);
  Rng ec = ea;
  EXPECT_EQ(run(a, ea, 200), run(c2, ec, 200));
}

TEST(Ddpg, ExplorationNoiseSchedule) {
  AgentConfig c = small_config();
  c.ddpg.learning_starts = 1;
  c.ddpg.noise_std_start = 0.4;
  c.ddpg.noise_std_end = 0.1;
  c.ddpg.noise_decay_slots = 100;
  DdpgAgent agent(c, replay::ReplayKind::kUniform, 1, 1, 1);
  std::vector<float> s{0.0f}, a(1);
  EXPECT_DOUBLE_EQ(agent.noise_std(), 0.4);
  for (int i = 0; i < 50; ++i) agent.explore(s, a);
  EXPECT_NEAR(agent.noise_std(), 0.25, 1e-12);
  for (int i = 0; i < 100; ++i) agent.explore(s, a);
  EXPECT_DOUBLE_EQ(agent.noise_std(), 0.1);  // capped at the end value
  for (int i = 0; i < 100; ++i) {
    agent.explore(s, a);
    ASSERT_GE(a[0], -1.0f);
    ASSERT_LE(a[0], 1.0f);
  }
}

// Exploration and replay sampling draw from separate streams: training (and
// so sampling, which draws a replay-dependent number of numbers) must not
// move the exploration noise. The noise of a step is explore − act on the
// same state, so one agent that trains and one that never does see the
// same noise sequence even though their actors differ.
TEST(Ddpg, ExplorationNoiseDoesNotDependOnReplaySampling) {
  AgentConfig c = small_config();
  c.ddpg.learning_starts = 20;
  c.ddpg.noise_std_start = c.ddpg.noise_std_end = 0.05;  // far from the clamp at ±1
  for (const auto kind : {replay::ReplayKind::kUniform, replay::ReplayKind::kFreshness}) {
    DdpgAgent trains(c, kind, 1, 1, 5), frozen(c, kind, 1, 1, 5);
    Rng env(11);
    std::vector<float> s(1), greedy(1), a(1), s2(1);
    int compared = 0;
    for (int t = 0; t < 300; ++t) {
      s[0] = static_cast<float>(env.uniform(-1, 1));
      s2[0] = static_cast<float>(env.uniform(-1, 1));
      trains.act(s, greedy);
      trains.explore(s, a);
      const float noise_trains = a[0] - greedy[0];
      trains.store(s, a, -(a[0] - s[0]) * (a[0] - s[0]), s2, false);
      trains.update();
      frozen.act(s, greedy);
      frozen.explore(s, a);
      const float noise_frozen = a[0] - greedy[0];
      frozen.store(s, a, 0.0, s2, false);  // stored, never sampled
      if (t >= c.ddpg.learning_starts) {  // past the uniform warm-up actions
        ASSERT_NEAR(noise_trains, noise_frozen, 1e-5f) << "step " << t;
        ++compared;
      }
    }
    EXPECT_GT(trains.updates(), 200u);
    EXPECT_EQ(compared, 280);
  }
}

}  // namespace
}  // namespace dtec::agent

namespace dtec::agent {
namespace {

// A whole update (replay sampling, critic and actor passes, Adam, Polyak,
// priority update) and the acting path allocate nothing after warm-up, at
// the paper's network size (3 × 256, batch 64) with FPER replay.
// The residual learners' settings: an actor whose last layer starts at
// zero outputs exactly 0 (the base action) until it trains, and a warm-up
// without uniform actions explores as μ(s) + noise from the first step.
TEST(Ddpg, ZeroActorAndWarmUpAroundThePolicy) {
  AgentConfig c = small_config();
  c.ddpg.learning_starts = 50;
  c.ddpg.noise_std_start = c.ddpg.noise_std_end = 0.05;
  DdpgAgent agent(c, replay::ReplayKind::kUniform, 3, 2, 8, ActorStart{0.0, false});
  std::vector<float> s{0.3f, -0.2f, 0.9f}, a(2);
  agent.act(s, a);
  EXPECT_EQ(a[0], 0.0f);
  EXPECT_EQ(a[1], 0.0f);
  double largest = 0;
  for (int t = 0; t < 40; ++t) {  // all within the warm-up
    agent.explore(s, a);
    for (float x : a) largest = std::max(largest, std::abs(static_cast<double>(x)));
  }
  EXPECT_GT(largest, 0.0);
  EXPECT_LT(largest, 0.05 * 6);  // noise around 0, not U(-1, 1)
  DdpgAgent uniform(c, replay::ReplayKind::kUniform, 3, 2, 8, ActorStart{0.0, true});
  largest = 0;
  for (int t = 0; t < 40; ++t) {
    uniform.explore(s, a);
    for (float x : a) largest = std::max(largest, std::abs(static_cast<double>(x)));
  }
  EXPECT_GT(largest, 0.5);
}

TEST(Ddpg, UpdateDoesNotAllocateAfterWarmUp) {
  for (const bool td3 : {false, true}) {
    AgentConfig c;  // Table II sizes
    c.ddpg.learning_starts = 64;
    c.ddpg.td3 = td3;
    DdpgAgent agent(c, replay::ReplayKind::kFreshness, 57, 16, 3);
    Rng env(4);
    std::vector<float> s(57), a(16), s2(57);
    auto fill = [&](std::vector<float>& v) {
      for (float& x : v) x = static_cast<float>(env.uniform(-1, 1));
    };
    fill(s);
    for (int t = 0; t < 80; ++t) {  // warm-up: past learning_starts, a few updates
      agent.explore(s, a);
      fill(s2);
      agent.store(s, a, env.uniform(40, 56), s2, false);
      agent.update();
      s = s2;
    }
    test::g_allocations = 0;
    test::g_count_allocations = true;
    for (int t = 0; t < 20; ++t) {
      agent.explore(s, a);
      agent.store(s, a, 50.0, s2, false);
      agent.update();
    }
    test::g_count_allocations = false;
    EXPECT_EQ(test::g_allocations.load(), 0) << "td3 = " << td3;
  }
  // The counter works: it sees an Eigen allocation.
  test::g_allocations = 0;
  test::g_count_allocations = true;
  Eigen::MatrixXf m(64, 64);
  test::g_count_allocations = false;
  m.setZero();
  EXPECT_GE(test::g_allocations.load(), 1);
}

}  // namespace
}  // namespace dtec::agent
