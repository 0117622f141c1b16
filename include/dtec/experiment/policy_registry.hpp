#pragma once
/// The policy registry: one row (policy::PolicyInfo) per algorithm that a
/// run accepts. Everything that depends on the algorithm (building it, its
/// memory, how long its runs take, its name and look in the plots and the
/// report) reads the row; the built-in rows are one table in
/// src/experiment/policy_registry.cpp (docs/extending.md).
#include <deque>
#include <string>
#include <string_view>

#include "dtec/policy/policy_info.hpp"

namespace dtec::experiment {

/// Every registered policy, in the order of messages and help. The rows
/// stay where they are while others are added (a deque).
const std::deque<policy::PolicyInfo>& policies();

/// The row called `name`, or nullptr.
const policy::PolicyInfo* find_policy(std::string_view name);

/// The row called `name`; InputError naming the accepted names unless there is one.
const policy::PolicyInfo& policy_info(std::string_view name);

/// Adds a row after the built-in ones (a test's or an extension's policy)
/// and returns it. std::logic_error if the name is taken or not of
/// [a-z0-9-], or the row has no factory, display name or round cost, or a
/// learner (training) row has no replay. Not thread-safe: register before
/// runs start.
const policy::PolicyInfo& register_policy(policy::PolicyInfo row);

/// Names accepted by make_policy, comma-separated, for messages and help.
std::string policy_names();

/// Throws InputError naming the accepted names unless `name` is one.
void check_policy_name(std::string_view name);

}  // namespace dtec::experiment
