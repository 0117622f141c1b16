#pragma once
/// What a policy's factory gets besides the configuration.
#include <cstdint>
#include <string>

namespace dtec::policy {

/// The run-level inputs of a policy (learners use them; rules ignore them).
struct PolicyOptions {
  std::string profile = "paper";  ///< agent profile (config [agent.PROFILE])
  std::uint64_t seed = 0;         ///< run seed (the agent draws its own streams from it)
  int state_dim = 0;              ///< env::DtecEnv::state_dim()
  int action_dim = 0;             ///< env::DtecEnv::action_dim()
  /// Transitions the run can ever store (experiment::transitions_stored); a
  /// learner's replay holds min(buffer_size, this) rows, since rows beyond
  /// it would never be written (0: buffer_size as configured).
  long long max_transitions = 0;
};

}  // namespace dtec::policy
