#pragma once
/// A policy saved and loaded on its own: a checkpoint file (the envelope of
/// experiment/checkpoint.hpp) holding one section, `policy`, the same
/// section a run's checkpoint holds. A service saves a trained policy and
/// loads it into one it built with the same configuration; a policy also
/// loads from a run's checkpoint.bin, whose other sections are skipped.
#include <cstdint>
#include <filesystem>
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

/// Writes `policy` (built with `config` and `options`) alone to `path`,
/// atomically.
void write_policy_file(const std::filesystem::path& path, const policy::Policy& policy,
                       const Config& config, const policy::PolicyOptions& options);

/// Loads the policy of a policy file, or of a run's checkpoint, into
/// `policy`, freshly built with `config` and `options`. InputError naming
/// the file for what read_checkpoint refuses, a file without a policy
/// section, a policy of another algorithm, profile or shape, or bytes that
/// do not fit (a replay of another capacity, other hidden layers). After
/// an error `policy` may be partly loaded: build another.
void read_policy_file(const std::filesystem::path& path, policy::Policy& policy,
                      const Config& config, const policy::PolicyOptions& options);

}  // namespace dtec::experiment
