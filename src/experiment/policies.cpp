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

namespace {

/// The agent profile with the replay sized to what the run can fill. Rows
/// that are never written change nothing: sampling and weights use the
/// number of stored rows, and the trees' unused leaves are zeros.
AgentConfig sized_agent(const Config& config, const PolicyOptions& options) {
  AgentConfig a = config.agent.profile(options.profile);
  if (options.max_transitions > 0 && options.max_transitions < a.replay.capacity) {
    a.replay.capacity = static_cast<int>(options.max_transitions);
  }
  return a;
}

}  // namespace

long long transitions_stored(std::string_view name, const Config& config,
                             const std::string& profile, int rounds) {
  const auto kind = learner_kind(name);
  if (!kind) return 0;
  const long long learning_rounds =
      *kind == LearnerKind::kOfflineDdpg ? config.agent.profile(profile).learner.offline_rounds : rounds;
  return learning_rounds * config.system.slots_per_round;
}

std::size_t policy_bytes(std::string_view name, const Config& config,
                         const PolicyOptions& options) {
  const auto kind = learner_kind(name);
  if (!kind) return 0;  // baselines and the oracle keep per-user scratch only
  return agent::DdpgAgent::bytes_for(sized_agent(config, options), replay_of(*kind),
                                     options.state_dim, options.action_dim);
}

std::unique_ptr<baseline::Policy> make_policy(std::string_view name, const Config& config,
                                              const PolicyOptions& options) {
  if (auto p = baseline::make_baseline(name, config)) return p;
  // The full-knowledge per-slot upper bound (docs/oracle.md); not deployable.
  if (name == "oracle") return std::make_unique<oracle::OraclePolicy>(config);
  if (auto kind = learner_kind(name)) {
    return std::make_unique<LearnerPolicy>(*kind, sized_agent(config, options), options.state_dim,
                                           options.action_dim, options.seed);
  }
  check_policy_name(name);
  throw std::logic_error("make_policy: '" + std::string(name) + "' is accepted but not built");
}

int rounds_of_data(std::string_view name, const Config& config, const std::string& profile,
                   int rounds) {
  if (learner_kind(name) == LearnerKind::kOfflineDdpg) {
    return std::max(rounds, config.agent.profile(profile).learner.offline_rounds);
  }
  return rounds;
}

}  // namespace dtec::experiment
