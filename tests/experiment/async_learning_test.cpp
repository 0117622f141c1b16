// Learning on a thread of its own (learner::AsyncLearning through
// LearnerPolicy::learn_asynchronously): the updates the stored transitions
// make due run beside the acting thread (once publications are reported,
// only between a decision's publication and the next transition), their
// statistics reach on_round_end, and a checkpoint taken while the thread trains holds every
// transition stored.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>

#include "dtec/config/config.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/attention_trace.hpp"
#include "dtec/learner/learner_policy.hpp"
#include "dtec/policy/names.hpp"
#include "dtec/registry/registry.hpp"

namespace dtec {
namespace {

using namespace std::chrono_literals;

constexpr int kSlotsPerRound = 20;
constexpr int kLearningStarts = 10;

Config small_config() {
  Config c = default_config();
  c.system.slots_per_round = kSlotsPerRound;
  AgentConfig& a = c.agent.tuned;
  a.ddpg.hidden_units = 16;
  a.ddpg.batch_size = 8;
  a.ddpg.learning_starts = kLearningStarts;
  a.learner.gradient_steps = 1;
  return c;
}

struct Rig {
  explicit Rig(const Config& config, int rounds)
      : c(config),
        env(c, experiment::make_attention_trace(c, rounds * kSlotsPerRound, 1)),
        policy(registry::builtin().at(policy::kFperCddpg), c, c.agent.tuned, env.state_dim(), 1) {
    env.reset(1);
  }
  /// One round of step()s; then, if `settle`, until the thread is done.
  void round(bool settle) {
    for (int t = 0; t < kSlotsPerRound; ++t) policy.step(env);
    const auto until = std::chrono::steady_clock::now() + 60s;
    while (settle && policy.learner_lag_slots() > 0 && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(1ms);
    }
  }
  Config c;
  env::DtecEnv env;
  learner::LearnerPolicy policy;
};

TEST(AsyncLearning, UpdatesRunOnTheTrainingThreadAndReachTheRoundsStatistics) {
  Rig rig(small_config(), 3);
  ASSERT_TRUE(rig.policy.learn_asynchronously());
  std::uint64_t updates = 0;
  for (int r = 0; r < 3; ++r) {
    rig.round(true);
    EXPECT_EQ(rig.policy.learner_lag_slots(), 0.0) << "round " << r;
    const policy::RoundStats s = rig.policy.on_round_end();
    EXPECT_TRUE(std::isfinite(s.critic_loss));
    updates += s.updates;
  }
  // One update due per transition; those run before learning_starts
  // transitions were in the replay do not train (fewer of them, if the
  // thread took several transitions at once before updating).
  const std::uint64_t stored = 3 * kSlotsPerRound;
  EXPECT_GE(updates, stored - kLearningStarts + 1);
  EXPECT_LE(updates, stored);
  EXPECT_GT(updates, 0u);
  EXPECT_EQ(rig.policy.agent().replay().size(), stored);
}

TEST(AsyncLearning, ACheckpointWhileItTrainsHoldsEveryTransitionStored) {
  Rig rig(small_config(), 2);
  ASSERT_TRUE(rig.policy.learn_asynchronously());
  rig.round(false);
  rig.round(false);  // the thread may still be updating: save() holds it between two
  rig.policy.on_round_end();
  std::stringstream saved;
  rig.policy.save(saved);
  const std::string bytes = saved.str();

  Rig restored(small_config(), 2);
  std::istringstream in(bytes);
  restored.policy.load(in);
  EXPECT_EQ(restored.policy.agent().replay().size(), 2u * kSlotsPerRound);
  std::stringstream again;
  restored.policy.save(again);
  EXPECT_EQ(again.str(), bytes);
}

TEST(AsyncLearning, OnceDecisionsAreReportedPublishedUpdatesWaitForThem) {
  // A served session reports each decision's publication: from then on an
  // update made due by a stored transition runs only after the next
  // decision went out, never while it is computed.
  Rig rig(small_config(), 2);
  ASSERT_TRUE(rig.policy.learn_asynchronously());
  rig.round(true);  // past learning_starts, every update run
  rig.policy.on_round_end();
  rig.policy.decision_published();
  rig.policy.step(rig.env);  // stores a transition: one update due, held
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(rig.policy.learner_lag_slots(), 1.0);
  rig.policy.decision_published();
  const auto until = std::chrono::steady_clock::now() + 60s;
  while (rig.policy.learner_lag_slots() > 0 && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(1ms);
  }
  EXPECT_EQ(rig.policy.learner_lag_slots(), 0.0);
}

TEST(AsyncLearning, AFrozenLearnerHasNothingToTrain) {
  Config c = small_config();
  c.agent.tuned.learner.offline_rounds = 1;
  const auto trace = experiment::make_attention_trace(c, 2 * kSlotsPerRound, 1);
  env::DtecEnv env(c, trace);
  learner::LearnerPolicy ddpg(registry::builtin().at("ddpg"), c, c.agent.tuned,
                              env.state_dim(), 1);
  ddpg.prepare(c, trace, 1);
  EXPECT_FALSE(ddpg.learn_asynchronously());
  EXPECT_EQ(ddpg.learner_lag_slots(), 0.0);
}

}  // namespace
}  // namespace dtec
