// A policy saved and loaded on its own (experiment/policy_file.hpp): a
// trained learner loaded into a fresh policy decides as the original does;
// a policy of another algorithm or shape is refused, naming the file; and
// a run's checkpoint holds its sections in the documented order, with a
// policy that loads the same way.
#include "../support/message_of.hpp"
#include "dtec/experiment/policy_file.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "../support/temp_dir.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/checkpoint.hpp"
#include "dtec/experiment/episode.hpp"
#include "dtec/experiment/run.hpp"
#include "dtec/twin/digital_twin.hpp"
#include "dtec/registry/registry.hpp"
#include "dtec/util/error.hpp"
#include "dtec/world/physical_world.hpp"

namespace dtec::experiment {
namespace {

/// Small networks, learning from round 2 on, an actor that moves.
Config small_config(int users = 4) {
  Config c = default_config();
  c.system.users = users;
  c.system.slots_per_round = 5;
  AgentConfig& a = c.agent.paper;
  a.ddpg.hidden_layers = 1;
  a.ddpg.hidden_units = 16;
  a.ddpg.batch_size = 8;
  a.ddpg.learning_starts = 10;
  a.ddpg.actor_learning_rate = 1e-3;
  a.replay.capacity = 100;
  return c;
}

using test::message_of;

bool same(const model::Allocation& a, const model::Allocation& b) {
  return a.resolution == b.resolution && a.bandwidth_hz == b.bandwidth_hz && a.cpu_hz == b.cpu_hz;
}

/// An episode whose policy has run `rounds` rounds from slot 0.
Episode trained(const Config& c, const EpisodeSpec& spec, int rounds) {
  Episode e = build_episode(registry::builtin(), c, spec, kCliArguments);
  e.env->reset(spec.seed);
  e.policy->prepare(c, e.trace, spec.seed);
  RunOptions options;
  options.algorithm = spec.algorithm;
  options.profile = spec.profile;
  options.rounds = rounds;
  options.seed = spec.seed;
  RunResult result;
  run_rounds(c, options, *e.policy, *e.env, result);
  return e;
}

TEST(PolicyFile, ATrainedLearnerLoadedAloneDecidesAsTheOriginal) {
  const Config c = small_config();
  const EpisodeSpec spec{"fper-cddpg", "paper", 8, 3};
  Episode e = trained(c, spec, 4);  // 20 slots: 10 updates
  const test::TempDir dir("dtec-policy-file");
  const auto file = dir / "policy.bin";
  const policy::PolicyOptions options = episode_policy_options(registry::builtin(), c, spec);
  write_policy_file(file, *e.policy, c, options);

  // Only the policy section behind the envelope.
  const std::vector<bin::Section> sections = bin::list_sections(read_checkpoint(file));
  ASSERT_EQ(sections.size(), 1u);
  EXPECT_EQ(sections[0].tag, kPolicySection);
  EXPECT_EQ(sections[0].version, kPolicySectionVersion);

  auto fresh = build_episode_policy(registry::builtin(), c, spec, kCliArguments, *e.env);
  auto loaded = build_episode_policy(registry::builtin(), c, spec, kCliArguments, *e.env);
  read_policy_file(file, *loaded, c, options);
  model::Allocation want(c.system.users), got(c.system.users), untrained(c.system.users);
  int differs_from_fresh = 0;
  for (int slot = 0; slot < 10; ++slot) {  // the rest of the episode, on the original's decisions
    SCOPED_TRACE(slot);
    e.policy->decide(*e.env, want);
    loaded->decide(*e.env, got);
    fresh->decide(*e.env, untrained);
    EXPECT_TRUE(same(want, got));
    differs_from_fresh += same(want, untrained) ? 0 : 1;
    e.env->step_allocation(want);
  }
  // Else the test would pass without loading anything.
  EXPECT_GT(differs_from_fresh, 0) << "training did not move the actor";
}

TEST(PolicyFile, APolicyOfAnotherAlgorithmOrShapeIsRefusedNamingTheFile) {
  const Config c = small_config();
  const test::TempDir dir("dtec-policy-file");
  const EpisodeSpec cddpg{"cddpg", "paper", 2, 3};
  const Episode e = build_episode(registry::builtin(), c, cddpg, kCliArguments);
  const auto file = dir / "cddpg.bin";
  write_policy_file(file, *e.policy, c, episode_policy_options(registry::builtin(), c, cddpg));
  const std::string f = file.string();

  const EpisodeSpec fper{"fper-cddpg", "paper", 2, 3};
  auto other = build_episode_policy(registry::builtin(), c, fper, kCliArguments, *e.env);
  EXPECT_EQ(message_of([&] { read_policy_file(file, *other, c, episode_policy_options(registry::builtin(), c, fper)); }),
            f + ": section policy: a policy of cddpg (profile paper, 4 users: state 57, action 16), "
                "expected one of fper-cddpg (profile paper, 4 users: state 57, action 16)");

  const Config two = small_config(2);
  const Episode small = build_episode(registry::builtin(), two, cddpg, kCliArguments);
  EXPECT_EQ(message_of([&] {
              read_policy_file(file, *small.policy, two, episode_policy_options(registry::builtin(), two, cddpg));
            }),
            f + ": section policy: a policy of cddpg (profile paper, 4 users: state 57, action 16), "
                "expected one of cddpg (profile paper, 2 users: state 29, action 8)");

  // A file that is no checkpoint, and one without a policy section.
  write_checkpoint(dir / "empty.bin", "");
  EXPECT_EQ(message_of([&] {
              read_policy_file(dir / "empty.bin", *other, c, episode_policy_options(registry::builtin(), c, fper));
            }),
            (dir / "empty.bin").string() + ": no section policy (the sections are: none)");
  EXPECT_EQ(message_of([&] {
              read_policy_file(dir / "missing.bin", *other, c, episode_policy_options(registry::builtin(), c, fper));
            }).find((dir / "missing.bin").string() + ": "),
            0u);
}

TEST(PolicyFile, ARunsCheckpointHoldsItsSectionsInOrderAndItsPolicyLoads) {
  const Config c = small_config();
  const test::TempDir dir("dtec-policy-file");
  RunSpec run;
  run.algorithm = "fper-cddpg";
  run.profile = "paper";
  run.rounds = 5;
  run.seed = 3;
  run.checkpoint_every = 2;  // the one after round 4 stays
  start_run(registry::builtin(), c, run, dir / "run", false, false);
  const auto checkpoint = dir / "run" / "checkpoint.bin";

  const std::string payload = read_checkpoint(checkpoint);
  std::vector<std::pair<std::string, std::uint32_t>> got;
  for (const bin::Section& s : bin::list_sections(payload)) got.emplace_back(s.tag, s.version);
  const std::vector<std::pair<std::string, std::uint32_t>> want = {
      {std::string(kRunSection), kRunSectionVersion},
      {std::string(kMetricsSection), kMetricsSectionVersion},
      {std::string(env::DtecEnv::kSection), env::DtecEnv::kStateVersion},
      {std::string(env::DtecEnv::kWorldSection), world::PhysicalWorld::kStateVersion},
      {std::string(env::DtecEnv::kTwinSection), twin::DigitalTwin::kStateVersion},
      {std::string(kPolicySection), kPolicySectionVersion}};
  EXPECT_EQ(got, want);

  // The policy alone, the other sections skipped; the same run's policy
  // options, since the replay's capacity follows the run's length.
  const EpisodeSpec spec{run.algorithm, run.profile, run.rounds, run.seed};
  const Episode e = build_episode(registry::builtin(), c, spec, kCliArguments);
  EXPECT_NO_THROW(read_policy_file(checkpoint, *e.policy, c, episode_policy_options(registry::builtin(), c, spec)));
}

}  // namespace
}  // namespace dtec::experiment
