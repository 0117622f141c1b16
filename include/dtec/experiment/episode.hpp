#pragma once
/// One episode, built the same way for every front end (`dtec run`,
/// `dtec reproduce` through start_run, the Python package): the attention
/// data for the run seed, the environment on them and the policy of a row of
/// the table the front end hands it, after the checks that every front end
/// needs, each naming the argument as that front end spells it.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "dtec/config/config.hpp"
#include "dtec/env/dtec_env.hpp"
#include "dtec/gaze/gaze.hpp"
#include "dtec/policy/policy.hpp"
#include "dtec/policy/policy_options.hpp"
#include "dtec/registry/registry.hpp"

namespace dtec::experiment {

/// How a front end spells the arguments an episode is built from, so that a
/// complaint names what the user typed.
struct ArgumentNames {
  std::string_view rounds;
  std::string_view algorithm;
  std::string_view profile;
  std::string_view assign;  ///< between a name and its value: "--rounds 5", "rounds=5"

  /// The argument with its value, as the user would have written it.
  std::string given(std::string_view name, std::string_view value) const;
};

inline constexpr ArgumentNames kCliArguments{"--rounds", "--algorithm", "--profile", " "};
/// dtec.Env and dtec.run (python/dtec/__init__.py).
inline constexpr ArgumentNames kPythonArguments{"rounds", "policy", "profile", "="};
/// dtec.policy(name, env, profile): the algorithm is `name` there.
inline constexpr ArgumentNames kPythonPolicyArguments{"rounds", "name", "profile", "="};

/// What an episode is, besides its configuration.
struct EpisodeSpec {
  std::string algorithm;   ///< a name of the table; empty: the environment alone (dtec.Env)
  std::string profile;     ///< the policy's agent profile (with an algorithm only)
  int rounds = 0;          ///< DT-update rounds; 0 is how both front ends say "not given"
  std::uint64_t seed = 1;  ///< the run seed: it picks the attention data and seeds every stream
};

/// The most slots of one episode: slot numbers are ints.
inline constexpr long long kMaxEpisodeSlots = 2'000'000'000LL;

/// The checks that need no configuration, in the order a front end meets
/// them before it reads a file: rounds given and positive, the algorithm
/// (when there is one) a name of `table`. InputError naming `names`.
void check_episode_arguments(const registry::Registry& table, const EpisodeSpec& spec,
                             const ArgumentNames& names);

/// Every check of build_episode, allocating nothing: those above, the agent
/// profile and the slot limit. Returns the slots of attention data the
/// episode needs: rounds × system.slots_per_round, or more for an algorithm
/// that trains offline first (rounds_of_data).
long long check_episode(const registry::Registry& table, const Config& config,
                        const EpisodeSpec& spec, const ArgumentNames& names);

/// The options the policy of `spec` is built with: its profile and seed, the
/// dimensions for system.users, the transitions its replay can ever store.
policy::PolicyOptions episode_policy_options(const registry::Registry& table, const Config& config,
                                             const EpisodeSpec& spec);

/// An episode in memory. The environment is at no particular slot and the
/// policy unprepared: a run restores both from a checkpoint or resets the
/// environment to the run seed and prepares the policy (offline DDPG trains
/// there).
struct Episode {
  std::shared_ptr<const gaze::AttentionTrace> trace;
  std::unique_ptr<env::DtecEnv> env;
  std::unique_ptr<policy::Policy> policy;  ///< null without an algorithm
};

/// check_episode, then the attention data of that many slots for
/// spec.seed, the environment on them and the policy of spec.algorithm's
/// row in `table`. `config` must outlive the policy.
Episode build_episode(const registry::Registry& table, const Config& config,
                      const EpisodeSpec& spec, const ArgumentNames& names);

/// The policy of spec.algorithm for an episode whose data exist already (a
/// Python policy on an Env, built for its rounds and current seed): checks
/// the algorithm and the profile, not the data's length (the policy's
/// prepare says if they are too short for it). `env` is the environment it
/// will run in (its truth goes only to the rows that are not deployable).
std::unique_ptr<policy::Policy> build_episode_policy(const registry::Registry& table,
                                                     const Config& config, const EpisodeSpec& spec,
                                                     const ArgumentNames& names,
                                                     const env::DtecEnv& env);

}  // namespace dtec::experiment
