#include "dtec/experiment/policy_file.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "dtec/experiment/checkpoint.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {

std::string PolicyIdentity::text() const {
  return fmt::format("{} (profile {}, {} users: state {}, action {})", algorithm, profile, users,
                     state_dim, action_dim);
}

PolicyIdentity policy_identity(const policy::Policy& policy, const Config& config,
                               const policy::PolicyOptions& options) {
  return {std::string(policy.name()), options.profile, config.system.users, options.state_dim,
          options.action_dim};
}

void write_policy_section(bin::SectionWriter& out, const PolicyIdentity& identity,
                          const policy::Policy& policy) {
  out.add(kPolicySection, kPolicySectionVersion, [&](bin::ArchiveWriter& a) {
    a.field("algorithm", identity.algorithm);
    a.field("profile", identity.profile);
    a.field("users", identity.users);
    a.field("state_dim", identity.state_dim);
    a.field("action_dim", identity.action_dim);
    policy.save(a.stream());
  });
}

void read_policy_section(bin::SectionReader& in, const PolicyIdentity& identity,
                         policy::Policy& policy) {
  in.read(kPolicySection, kPolicySectionVersion, [&](bin::ArchiveReader& a) {
    PolicyIdentity got;
    a.field("algorithm", got.algorithm);
    a.field("profile", got.profile);
    a.field("users", got.users);
    a.field("state_dim", got.state_dim);
    a.field("action_dim", got.action_dim);
    // Checked before the bytes are read: another policy's bytes would fail
    // somewhere inside with a message about a field, not about the policy.
    if (!(got == identity)) {
      a.fail("a policy of " + got.text() + ", expected one of " + identity.text());
    }
    policy.load(a.stream());
  });
}

void write_policy_file(const std::filesystem::path& path, const policy::Policy& policy,
                       const Config& config, const policy::PolicyOptions& options) {
  bin::SectionWriter out;
  write_policy_section(out, policy_identity(policy, config, options), policy);
  write_checkpoint(path, out.payload());
}

void read_policy_file(const std::filesystem::path& path, policy::Policy& policy,
                      const Config& config, const policy::PolicyOptions& options) {
  const std::string payload = read_checkpoint(path);
  try {
    bin::SectionReader in(payload);
    read_policy_section(in, policy_identity(policy, config, options), policy);
  } catch (const std::runtime_error& e) {
    throw InputError(path.string() + ": " + e.what());
  }
}

}  // namespace dtec::experiment
