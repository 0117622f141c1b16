// K = 64 users (four times the paper's largest K): the controllers that
// solve per user (oracle, causal, dt-opt) and the tuned learner (guided
// action space) run slots within the cell's budgets under both
// resource_scaling rules, and the memory pre-flight's estimate grows with K.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>

#include "dtec/config/config.hpp"
#include "dtec/experiment/episode.hpp"
#include "dtec/experiment/policies.hpp"
#include "dtec/model/system.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/registry/registry.hpp"

namespace dtec::experiment {
namespace {

const registry::Registry& kTable = registry::builtin();

Config at_users(int users, ResourceScaling scaling) {
  Config c = default_config();
  c.system.users = users;
  c.system.user_placement = UserPlacement::kExtendUniform;
  c.system.resource_scaling = scaling;
  c.system.slots_per_round = 3;
  // Updates from the second slot on, so that a few slots reach the learner's
  // training path at K = 64's dimensions.
  c.agent.tuned.ddpg.learning_starts = 2;
  c.agent.tuned.ddpg.batch_size = 2;
  validate(c);
  return c;
}

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

struct Scale : ::testing::TestWithParam<std::tuple<std::string, ResourceScaling>> {};

TEST_P(Scale, SixtyFourUsersRunSlotsWithinTheCellsBudgets) {
  const auto& [algorithm, scaling] = GetParam();
  const int users = 64;
  const Config c = at_users(users, scaling);
  Episode e = build_episode(kTable, c, {algorithm, "tuned", 1, 1}, kCliArguments);
  ASSERT_NE(e.policy, nullptr);
  e.env->reset(1);
  e.policy->prepare(c, e.trace, 1);
  EXPECT_EQ(e.env->state_dim(), env::DtecEnv::state_dim_for(users));
  const double b_max = c.system.bandwidth_budget_hz(), f_max = c.system.cpu_budget_hz();
  model::Allocation a(users);
  const bool learner = kTable.at(algorithm).training != policy::Training::kNone;
  // The causal bound searches every user's risk (5K + 6 solves, each with an
  // expected reward over the delivery outcomes): seconds a slot at K = 64.
  const int slots = algorithm == policy::kCausal ? 1 : c.system.slots_per_round;
  for (int slot = 0; slot < slots; ++slot) {
    policy::StepResult r;
    if (learner) {
      r = e.policy->step(*e.env);
    } else {
      e.policy->decide(*e.env, a);
      ASSERT_EQ(a.users(), users);
      EXPECT_LE(sum(a.bandwidth_hz), b_max * (1 + 1e-9)) << slot;
      EXPECT_LE(sum(a.cpu_hz), f_max * (1 + 1e-9)) << slot;
      for (int k = 0; k < users; ++k) {
        ASSERT_GE(a.bandwidth_hz[k], 0) << k;
        ASSERT_GE(a.cpu_hz[k], 0) << k;
      }
      r = e.env->execute(a);
    }
    ASSERT_EQ(r.state.size(), static_cast<std::size_t>(env::DtecEnv::state_dim_for(users)));
    EXPECT_TRUE(std::isfinite(r.reward)) << slot;
    ASSERT_NE(r.info, nullptr);
    EXPECT_EQ(r.info->physical->users.size(), static_cast<std::size_t>(users));
  }
  const policy::RoundStats stats = e.policy->on_round_end();
  if (learner) {
    EXPECT_GT(stats.updates, 0u);  // the update ran at K = 64
  }
}

INSTANTIATE_TEST_SUITE_P(
    Controllers, Scale,
    ::testing::Combine(::testing::Values(std::string(policy::kDtOpt), std::string(policy::kCausal),
                                         std::string(policy::kOracle),
                                         std::string(policy::kFperCddpg)),
                       ::testing::Values(ResourceScaling::kFixed, ResourceScaling::kPerUser)),
    [](const auto& info) {
      std::string name = std::get<0>(info.param) +
                         (std::get<1>(info.param) == ResourceScaling::kFixed ? "_fixed" : "_per_user");
      for (char& ch : name) ch = ch == '-' ? '_' : ch;
      return name;
    });

TEST(Scale, MemoryEstimateGrowsWithTheUsers) {
  // The learners' replay rows (2·(14K + 1) + dim + 2 floats) and first and
  // last layers grow with K; the estimate must see that at the run's K.
  for (const auto& name : {policy::kFperCddpg, policy::kPerCddpg, policy::kCddpg, policy::kOfflineDdpg}) {
    std::size_t previous = 0;
    for (const int users : {4, 16, 32, 64}) {
      const Config c = at_users(users, ResourceScaling::kPerUser);
      const EpisodeSpec spec{std::string(name), "tuned", 200, 1};
      const std::size_t bytes = policy_bytes(kTable, name, c, episode_policy_options(kTable, c, spec));
      EXPECT_GT(bytes, previous) << name << " K = " << users;
      // At least the replay's states: capacity × 2 × (14K + 1) floats.
      const auto capacity = static_cast<std::size_t>(std::min<long long>(
          c.agent.tuned.replay.capacity, transitions_stored(kTable, name, c, "tuned", 200)));
      EXPECT_GE(bytes, capacity * 2 * static_cast<std::size_t>(env::DtecEnv::state_dim_for(users)) *
                           sizeof(float))
          << name << " K = " << users;
      previous = bytes;
    }
  }
}

}  // namespace
}  // namespace dtec::experiment
