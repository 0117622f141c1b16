#pragma once
/// Every policy a run accepts, by name (the `--algorithm` / `--policy` values).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "dtec/baseline/policy.hpp"
#include "dtec/config/config.hpp"

namespace dtec::experiment {

/// What a learner needs besides the configuration.
struct PolicyOptions {
  std::string profile = "paper";  ///< agent profile (config [agent.PROFILE])
  std::uint64_t seed = 0;         ///< run seed (the agent draws its own streams from it)
  int state_dim = 0;              ///< env::DtecEnv::state_dim()
  int action_dim = 0;             ///< env::DtecEnv::action_dim()
  /// Transitions the run can ever store (transitions_stored); a learner's
  /// replay holds min(buffer_size, this) rows, since rows beyond it would
  /// never be written (0: buffer_size as configured).
  long long max_transitions = 0;
};

/// Transitions a run of `name` stores in its replay: one per learning slot
/// (rounds x slots for continual learners, offline_rounds x slots for
/// offline DDPG); 0 for policies that do not learn.
long long transitions_stored(std::string_view name, const Config& config,
                             const std::string& profile, int rounds);

/// Bytes the policy make_policy(name, config, options) allocates, estimated
/// without building it (the memory pre-flight of a run).
std::size_t policy_bytes(std::string_view name, const Config& config,
                         const PolicyOptions& options);

/// Names accepted by make_policy, for messages and help.
std::string_view policy_names();

/// Throws InputError naming the accepted names unless `name` is one.
void check_policy_name(std::string_view name);

/// The policy called `name`; throws InputError naming the accepted ones.
std::unique_ptr<baseline::Policy> make_policy(std::string_view name, const Config& config,
                                              const PolicyOptions& options);

/// Rounds of attention data a run of `name` needs (offline DDPG trains on
/// the first agent.offline_rounds rounds, so it may need more than `rounds`).
int rounds_of_data(std::string_view name, const Config& config, const std::string& profile,
                   int rounds);

}  // namespace dtec::experiment
