#include "dtec/experiment/policies.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "dtec/experiment/learner.hpp"
#include "dtec/oracle/oracle.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {

std::string_view policy_names() {
  return "fper-cddpg, per-cddpg, cddpg, ddpg, avg, avg2k, oracle";
}

void check_policy_name(std::string_view name) {
  if (baseline::make_baseline(name, default_config()) || learner_kind(name) || name == "oracle") {
    return;
  }
  throw InputError("--algorithm: unknown algorithm '" + std::string(name) +
                   "' (expected one of: " + std::string(policy_names()) + ")");
}

std::unique_ptr<baseline::Policy> make_policy(std::string_view name, const Config& config,
                                              const PolicyOptions& options) {
  if (auto p = baseline::make_baseline(name, config)) return p;
  // The full-knowledge per-slot upper bound (docs/oracle.md); not deployable.
  if (name == "oracle") return std::make_unique<oracle::OraclePolicy>(config);
  if (auto kind = learner_kind(name)) {
    return std::make_unique<LearnerPolicy>(*kind, config.agent.profile(options.profile),
                                           options.state_dim, options.action_dim, options.seed);
  }
  check_policy_name(name);
  throw std::logic_error("make_policy: '" + std::string(name) + "' is accepted but not built");
}

int rounds_of_data(std::string_view name, const Config& config, const std::string& profile,
                   int rounds) {
  if (learner_kind(name) == LearnerKind::kOfflineDdpg) {
    return std::max(rounds, config.agent.profile(profile).offline_rounds);
  }
  return rounds;
}

}  // namespace dtec::experiment
