// The environment checker (as Stable-Baselines3's check_env): shapes,
// bounds, finite values, determinism for a seed, safe action mapping,
// truncation at round ends, and no allocation in step().
#include "dtec/env/dtec_env.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <vector>

#include "../support/trace_fixture.hpp"
#include "dtec/util/rng.hpp"
#include "../support/allocation_counter.hpp"

namespace dtec::env {
namespace {

Config small_config(int users = 4) {
  Config c = default_config();
  c.system.users = users;
  while (static_cast<int>(c.system.user_positions_m.size()) < users) {
    c.system.user_positions_m.push_back({5.0 + c.system.user_positions_m.size(), 3.0});
  }
  c.system.slots_per_round = 10;
  return c;
}

std::vector<float> random_action(Rng& rng, int n) {
  std::vector<float> a(static_cast<std::size_t>(n));
  for (float& x : a) x = static_cast<float>(rng.uniform(-1.0, 1.0));
  return a;
}

TEST(Env, ShapesBoundsAndFiniteValues) {
  for (int users : {1, 4, 9}) {
    const Config c = small_config(users);
    DtecEnv env(c, test::table3_trace(users, 200));
    ASSERT_EQ(env.state_dim(), 14 * users + 1);
    ASSERT_EQ(env.action_dim(), 4 * users);
    auto s = env.reset(3);
    ASSERT_EQ(static_cast<int>(s.size()), env.state_dim());
    Rng rng(5);
    for (int t = 0; t < 150; ++t) {
      const auto a = random_action(rng, env.action_dim());
      const StepResult r = env.step(a);
      ASSERT_EQ(static_cast<int>(r.state.size()), env.state_dim());
      for (float x : r.state) {
        ASSERT_TRUE(std::isfinite(x));
        ASSERT_GE(x, -1.0f);
        ASSERT_LE(x, 10.0f);
      }
      ASSERT_TRUE(std::isfinite(r.reward));
      ASSERT_FALSE(r.terminated);
      ASSERT_EQ(r.truncated, (t + 1) % 10 == 0);
      ASSERT_EQ(r.info->slot, t);
      ASSERT_EQ(r.info->round, t / 10);
    }
  }
}

TEST(Env, DeterministicForASeed) {
  const Config c = small_config();
  DtecEnv a(c, test::table3_trace(4, 300)), b(c, test::table3_trace(4, 300)),
      other(c, test::table3_trace(4, 300));
  a.reset(11);
  b.reset(11);
  other.reset(12);
  Rng ra(1), rb(1), ro(1);
  double diff = 0;
  for (int t = 0; t < 250; ++t) {
    const auto x = random_action(ra, a.action_dim());
    const auto y = random_action(rb, b.action_dim());
    const auto z = random_action(ro, other.action_dim());
    const StepResult p = a.step(x);
    const StepResult q = b.step(y);
    const StepResult o = other.step(z);
    ASSERT_EQ(p.reward, q.reward);
    ASSERT_EQ(p.info->physical_reward, q.info->physical_reward);
    for (std::size_t i = 0; i < p.state.size(); ++i) ASSERT_EQ(p.state[i], q.state[i]);
    diff += std::abs(p.info->physical->users[0].t_total_s - o.info->physical->users[0].t_total_s);
  }
  EXPECT_GT(diff, 0.0);  // another seed draws other fading and drift
}

TEST(Env, ActionMappingKeepsBudgetsForAnyOutput) {
  const Config c = small_config(6);
  DtecEnv env(c, test::table3_trace(6, 20));
  model::Allocation out(6);
  Rng rng(9);
  const float inf = std::numeric_limits<float>::infinity();
  const float specials[] = {inf, -inf, 1e30f, -1e30f, 0.0f, 1.0f, -1.0f};
  for (int i = 0; i < 5000; ++i) {
    std::vector<float> a(static_cast<std::size_t>(env.action_dim()));
    for (float& x : a) {
      x = rng.bernoulli(0.2) ? specials[rng.uniform_index(7)]
                             : static_cast<float>(rng.uniform(-3.0, 3.0));
    }
    env.map_action(a, out);
    double b = 0, f = 0;
    for (int k = 0; k < 6; ++k) {
      ASSERT_GT(out.bandwidth_hz[k], 0.0);
      ASSERT_GT(out.cpu_hz[k], 0.0);
      ASSERT_GE(out.resolution[k][0], 0.125);
      ASSERT_LE(out.resolution[k][0], 0.25);
      ASSERT_GE(out.resolution[k][1], 0.25);
      ASSERT_LE(out.resolution[k][1], 0.5);
      ASSERT_EQ(out.resolution[k][2], 1.0);
      b += out.bandwidth_hz[k];
      f += out.cpu_hz[k];
    }
    ASSERT_LE(b, c.system.bandwidth_max_hz);
    ASSERT_LE(f, c.system.cpu_max_hz);
  }
  std::vector<float> a(static_cast<std::size_t>(env.action_dim()), 0.0f);
  a[5] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(env.map_action(a, out), std::invalid_argument);
  std::vector<float> short_action(3, 0.0f);
  EXPECT_THROW(env.map_action(short_action, out), std::invalid_argument);
}

// action_of inverts map_action on its image (the residual learners write
// dt-opt's allocation as actor values through it), and an allocation off
// the image maps back to its resolutions and its shares' proportions.
TEST(Env, ActionOfInvertsTheActionMapping) {
  const Config c = small_config(5);
  DtecEnv env(c, test::table3_trace(5, 20));
  model::Allocation first(5), second(5);
  std::vector<float> back(static_cast<std::size_t>(env.action_dim()));
  Rng rng(4);
  for (int i = 0; i < 2000; ++i) {
    const auto a = random_action(rng, env.action_dim());
    env.map_action(a, first);
    env.action_of(first, back);
    env.map_action(back, second);
    for (int k = 0; k < 5; ++k) {
      for (int l = 0; l < 3; ++l) ASSERT_NEAR(second.resolution[k][l], first.resolution[k][l], 1e-6);
      ASSERT_NEAR(second.bandwidth_hz[k] / first.bandwidth_hz[k], 1.0, 1e-5);
      ASSERT_NEAR(second.cpu_hz[k] / first.cpu_hz[k], 1.0, 1e-5);
    }
  }
  // Half the budget, split 1:2:3:4:0, maps to the whole budget split 1:2:3:4
  // (and the floor's share for the user given nothing).
  model::Allocation half(5);
  for (int k = 0; k < 5; ++k) {
    half.resolution[k] = {0.2, 0.3, 1.0};
    half.bandwidth_hz[k] = k < 4 ? (k + 1) * 0.05 * c.system.bandwidth_max_hz : 0.0;
    half.cpu_hz[k] = k < 4 ? (k + 1) * 0.05 * c.system.cpu_max_hz : 0.0;
  }
  env.action_of(half, back);
  env.map_action(back, second);
  double total = 0;
  for (int k = 0; k < 5; ++k) total += second.bandwidth_hz[k];
  EXPECT_NEAR(total / c.system.bandwidth_max_hz, 1.0, 1e-9);
  for (int k = 1; k < 4; ++k) {
    EXPECT_NEAR(second.bandwidth_hz[k] / second.bandwidth_hz[0], k + 1.0, 1e-5);
    EXPECT_NEAR(second.cpu_hz[k] / second.cpu_hz[0], k + 1.0, 1e-5);
  }
  EXPECT_NEAR(second.bandwidth_hz[4] / second.bandwidth_hz[3], 1e-3 / 1.001, 1e-6);
  EXPECT_NEAR(second.resolution[2][0], 0.2, 1e-6);
  EXPECT_NEAR(second.resolution[2][1], 0.3, 1e-6);
  std::vector<float> short_action(3);
  EXPECT_THROW(env.action_of(half, short_action), std::invalid_argument);
}

TEST(Env, EqualOutputsGiveEqualShares) {
  const Config c = small_config();
  DtecEnv env(c, test::table3_trace(4, 20));
  model::Allocation out(4);
  std::vector<float> a(16, 0.3f);
  env.map_action(a, out);
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(out.bandwidth_hz[k], 2.5e6, 1e-3);
    EXPECT_NEAR(out.cpu_hz[k], 3.75e9, 1e-1);
  }
}

TEST(Env, TwinRewardIsTheLearningSignalAndPhysicalDiffers) {
  const Config c = small_config();
  DtecEnv env(c, test::table3_trace(4, 100));
  env.reset(1);
  std::vector<float> a(16, 0.0f);
  double gap = 0;
  for (int t = 0; t < 50; ++t) {
    const StepResult r = env.step(a);
    ASSERT_EQ(r.reward, r.info->twin_reward);
    gap += std::abs(r.info->twin->users[0].t_total_s - r.info->physical->users[0].t_total_s);
    ASSERT_NEAR(r.info->desync_s * 4,
                std::abs(r.info->twin->users[0].t_total_s - r.info->physical->users[0].t_total_s) +
                    std::abs(r.info->twin->users[1].t_total_s -
                             r.info->physical->users[1].t_total_s) +
                    std::abs(r.info->twin->users[2].t_total_s -
                             r.info->physical->users[2].t_total_s) +
                    std::abs(r.info->twin->users[3].t_total_s -
                             r.info->physical->users[3].t_total_s),
                1e-12);
  }
  EXPECT_GT(gap, 0.0);  // the twin cannot know the fading gain or the true biases
}

TEST(Env, StepBeyondTheTraceThrows) {
  const Config c = small_config();
  DtecEnv env(c, test::table3_trace(4, 5));
  env.reset(1);
  std::vector<float> a(16, 0.0f);
  for (int t = 0; t < 5; ++t) env.step(a);
  EXPECT_THROW(env.step(a), std::out_of_range);
}

TEST(Env, AllocationHookCounts) {
  test::g_allocations = 0;
  test::g_count_allocations = true;
  auto* v = new std::vector<int>(100);
  test::g_count_allocations = false;
  delete v;
  EXPECT_GE(test::g_allocations.load(), 2);
}

TEST(Env, StepDoesNotAllocateAfterWarmUp) {
  const Config c = small_config();
  DtecEnv env(c, test::table3_trace(4, 400));
  env.reset(1);
  Rng rng(2);
  std::vector<std::vector<float>> actions;
  for (int i = 0; i < 300; ++i) actions.push_back(random_action(rng, env.action_dim()));
  for (int i = 0; i < 20; ++i) env.step(actions[i]);  // warm-up
  test::g_allocations = 0;
  test::g_count_allocations = true;
  for (int i = 20; i < 300; ++i) env.step(actions[i]);  // crosses many round boundaries
  test::g_count_allocations = false;
  EXPECT_EQ(test::g_allocations.load(), 0);
}

}  // namespace
}  // namespace dtec::env
