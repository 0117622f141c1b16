#pragma once
/// Every policy a run accepts, by name (the `--algorithm` / `--policy` values).
#include <memory>
#include <string_view>

#include "dtec/baseline/policy.hpp"
#include "dtec/config/config.hpp"

namespace dtec::experiment {

/// Names accepted by make_policy, for messages and help.
std::string_view policy_names();

/// The policy called `name`; throws InputError naming the accepted ones.
std::unique_ptr<baseline::Policy> make_policy(std::string_view name, const Config& config);

}  // namespace dtec::experiment
