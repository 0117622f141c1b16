#pragma once
/// A policy's checkpoint section, `policy`: its identity, then its bytes.
#include <cstdint>
#include <string>
#include <string_view>

#include "dtec/config/config.hpp"
#include "dtec/policy/policy.hpp"
#include "dtec/policy/policy_options.hpp"
#include "dtec/util/sections.hpp"

namespace dtec::experiment {

/// What a policy's bytes fit, written in front of them: its registry row
/// and what its networks' shapes depend on.
struct PolicyIdentity {
  std::string algorithm;  ///< policy::Policy::name()
  std::string profile;    ///< the agent profile it was built with
  std::int32_t users = 0;
  std::int32_t state_dim = 0;
  std::int32_t action_dim = 0;

  bool operator==(const PolicyIdentity&) const = default;
  /// "fper-cddpg (profile paper, 4 users: state 57, action 16)".
  std::string text() const;
};

/// The identity of `policy` as make_policy(name, config, options) built it.
PolicyIdentity policy_identity(const policy::Policy& policy, const Config& config,
                               const policy::PolicyOptions& options);

inline constexpr std::string_view kPolicySection = "policy";
/// The policy section's version: its identity's fields. The bytes behind
/// them are what Policy::save writes, which checks its own (the agent's
/// magic, version and dimensions).
inline constexpr std::uint32_t kPolicySectionVersion = 1;

/// Appends the policy section: `identity`, then policy.save's bytes.
void write_policy_section(bin::SectionWriter& out, const PolicyIdentity& identity,
                          const policy::Policy& policy);

/// Loads the policy section into `policy`, whose identity is `identity`:
/// std::runtime_error "section policy: ..." for another identity or bytes
/// that do not fit it.
void read_policy_section(bin::SectionReader& in, const PolicyIdentity& identity,
                         policy::Policy& policy);

}  // namespace dtec::experiment
