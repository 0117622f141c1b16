#pragma once
// A profile-`tuned` FPER-CDDPG learner on an environment, and the run
// options that go with it: the set-up the experiment tests share.
#include <cstdint>
#include <memory>

#include "dtec/env/dtec_env.hpp"
#include "dtec/experiment/policies.hpp"
#include "dtec/experiment/simulation.hpp"

namespace dtec::test {

/// make_policy("fper-cddpg") with profile `tuned`, sized for `env`.
inline std::unique_ptr<policy::Policy> make_tuned_fper(const Config& c, const env::DtecEnv& env,
                                                       std::uint64_t seed) {
  policy::PolicyOptions po;
  po.profile = "tuned";
  po.seed = seed;
  po.state_dim = env.state_dim();
  po.action_dim = env.action_dim();
  return experiment::make_policy(registry::builtin(), "fper-cddpg", c, po, env);
}

/// The RunOptions of that learner for `rounds` rounds.
inline experiment::RunOptions tuned_fper_run(int rounds, std::uint64_t seed) {
  experiment::RunOptions o;
  o.algorithm = "fper-cddpg";
  o.profile = "tuned";
  o.rounds = rounds;
  o.seed = seed;
  return o;
}

}  // namespace dtec::test
