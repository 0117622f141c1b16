// The episode builder: what it builds (the data a run needs, the policy of
// the table's row) and that its complaints name the caller's arguments.
#include "../support/message_of.hpp"
#include "dtec/experiment/episode.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "dtec/experiment/attention_trace.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {
namespace {

const registry::Registry& kTable = registry::builtin();

Config small_config() {
  Config c = default_config();
  c.system.slots_per_round = 5;
  c.agent.paper.learner.offline_rounds = 4;
  return c;
}

using test::message_of;

TEST(Episode, BuildsTheDataTheAlgorithmNeeds) {
  const Config c = small_config();
  const Episode env_only = build_episode(kTable, c, {"", "", 2, 7}, kPythonArguments);
  EXPECT_EQ(env_only.policy, nullptr);
  EXPECT_EQ(env_only.env->total_slots(), 2 * 5);
  EXPECT_EQ(env_only.trace->counts, make_attention_trace(c, 2 * 5, 7)->counts);
  const Episode avg = build_episode(kTable, c, {"avg2k", "paper", 2, 7}, kCliArguments);
  ASSERT_NE(avg.policy, nullptr);
  EXPECT_EQ(avg.policy->name(), "avg2k");
  EXPECT_EQ(avg.env->total_slots(), 2 * 5);
  // Offline DDPG trains on agent.offline_rounds rounds first.
  const Episode ddpg = build_episode(kTable, c, {"ddpg", "paper", 2, 7}, kCliArguments);
  EXPECT_EQ(ddpg.env->total_slots(), 4 * 5);
  EXPECT_EQ(check_episode(kTable, c, {"ddpg", "paper", 2, 7}, kCliArguments), 4 * 5);
  EXPECT_EQ(episode_policy_options(kTable, c, {"ddpg", "paper", 2, 7}).max_transitions, 4 * 5);
}

TEST(Episode, ComplaintsNameTheCallersArguments) {
  const Config c = small_config();
  auto check = [&](const EpisodeSpec& spec, const ArgumentNames& names) {
    return message_of([&] { check_episode(kTable, c, spec, names); });
  };
  EXPECT_EQ(check({"avg", "paper", 0, 1}, kCliArguments),
            "--rounds is required: a positive number of rounds");
  EXPECT_EQ(check({"avg", "paper", -3, 1}, kPythonArguments),
            "rounds=-3: expected a positive number of rounds");
  EXPECT_EQ(check({"avg", "paper", 500'000'000, 1}, kCliArguments),
            "--rounds 500000000: 2500000000 slots of 5 per round are too many for one run (at "
            "most 2e9 slots)");
  EXPECT_EQ(message_of([&] {
              build_episode(kTable, c, {"", "", 500'000'000, 1}, kPythonArguments);
            }).substr(0, 26),
            "rounds=500000000: 25000000");
  EXPECT_EQ(check({"fper", "paper", 1, 1}, kCliArguments).substr(0, 37),
            "--algorithm: unknown algorithm 'fper'");
  EXPECT_EQ(check({"fper", "paper", 1, 1}, kPythonArguments).substr(0, 32),
            "policy: unknown algorithm 'fper'");
  const Episode existing = build_episode(kTable, c, {"", "", 1, 1}, kPythonArguments);
  EXPECT_EQ(message_of([&] {
              build_episode_policy(kTable, c, {"fper", "", 1, 1}, kPythonPolicyArguments,
                                   *existing.env);
            }).substr(0, 30),
            "name: unknown algorithm 'fper'");
  EXPECT_EQ(check({"avg", "fast", 1, 1}, kPythonArguments),
            "profile: unknown agent profile 'fast' (expected paper, tuned, feedback or gated)");
  // The configuration-free checks come first, in the CLI's order.
  EXPECT_EQ(message_of([&] { check_episode_arguments(kTable, {"fper", "", 0, 1}, kCliArguments); }),
            "--rounds is required: a positive number of rounds");
  EXPECT_NO_THROW(check_episode_arguments(kTable, {"", "", 1, 1}, kPythonArguments));
  // The table is the caller's: a name it lacks is unknown, whatever other tables hold.
  const registry::Registry empty;
  EXPECT_EQ(message_of([&] { check_episode(empty, c, {"avg", "paper", 1, 1}, kCliArguments); }),
            "--algorithm: unknown algorithm 'avg' (expected one of: )");
}

}  // namespace
}  // namespace dtec::experiment
