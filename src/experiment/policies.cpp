#include "dtec/experiment/policies.hpp"

#include <algorithm>

namespace dtec::experiment {

using policy::Training;

long long transitions_stored(const registry::Registry& table, std::string_view name,
                             const Config& config, const std::string& profile, int rounds) {
  const policy::PolicyInfo& row = table.at(name);
  if (row.training == Training::kNone) return 0;
  const long long learning_rounds =
      row.training == Training::kOffline ? config.agent.profile(profile).learner.offline_rounds : rounds;
  return learning_rounds * config.system.slots_per_round;
}

std::size_t policy_bytes(const registry::Registry& table, std::string_view name,
                         const Config& config, const PolicyOptions& options) {
  const policy::PolicyInfo& row = table.at(name);
  return row.bytes ? row.bytes(row, config, options) : 0;  // else per-user scratch only
}

std::unique_ptr<policy::Policy> make_policy(const registry::Registry& table, std::string_view name,
                                            const Config& config, const PolicyOptions& options,
                                            const policy::WorldTruth& truth) {
  const policy::PolicyInfo& row = table.at(name);
  // A deployable row's factory has no parameter for the truth.
  if (row.deployable()) return row.make(row, config, options);
  return row.make_with_truth(row, config, options, truth);
}

int rounds_of_data(const registry::Registry& table, std::string_view name, const Config& config,
                   const std::string& profile, int rounds) {
  if (table.at(name).training == Training::kOffline) {
    return std::max(rounds, config.agent.profile(profile).learner.offline_rounds);
  }
  return rounds;
}

}  // namespace dtec::experiment
