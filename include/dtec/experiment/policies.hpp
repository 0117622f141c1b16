#pragma once
/// What a run asks of its algorithm's row in the table it is handed: the
/// policy itself, its memory, how many transitions it stores and how much
/// attention data it needs (the `--algorithm` / `--policy` values are the
/// table's names). An unknown name is an InputError naming the accepted ones.
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "dtec/config/config.hpp"
#include "dtec/policy/policy.hpp"
#include "dtec/policy/policy_options.hpp"
#include "dtec/registry/registry.hpp"

namespace dtec::experiment {

using policy::PolicyOptions;

/// Transitions a run of `name` stores in its replay: one per learning slot
/// (rounds x slots for continual learners, offline_rounds x slots for
/// offline DDPG); 0 for policies that do not learn.
long long transitions_stored(const registry::Registry& table, std::string_view name,
                             const Config& config, const std::string& profile, int rounds);

/// Bytes the policy make_policy(table, name, config, options) allocates,
/// estimated without building it (the memory pre-flight of a run).
std::size_t policy_bytes(const registry::Registry& table, std::string_view name,
                         const Config& config, const PolicyOptions& options);

/// The policy called `name`, for a run in the environment whose truth is
/// `truth` (handed only to the rows that are not deployable; it must
/// outlive the policy).
std::unique_ptr<policy::Policy> make_policy(const registry::Registry& table, std::string_view name,
                                            const Config& config, const PolicyOptions& options,
                                            const policy::WorldTruth& truth);

/// Rounds of attention data a run of `name` needs (offline DDPG trains on
/// the first agent.offline_rounds rounds, so it may need more than `rounds`).
int rounds_of_data(const registry::Registry& table, std::string_view name, const Config& config,
                   const std::string& profile, int rounds);

}  // namespace dtec::experiment
