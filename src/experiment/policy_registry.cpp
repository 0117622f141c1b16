#include "dtec/experiment/policy_registry.hpp"

#include <stdexcept>
#include <vector>

#include "dtec/registry/registry.hpp"
#include "dtec/util/error.hpp"

namespace dtec::experiment {
namespace {

using policy::PolicyInfo;

/// The built-in table's rows, then those registered here.
std::deque<PolicyInfo>& registry() {
  static std::deque<PolicyInfo> rows(registry::builtin().rows().begin(),
                                     registry::builtin().rows().end());
  return rows;
}

}  // namespace

const std::deque<PolicyInfo>& policies() { return registry(); }

const PolicyInfo* find_policy(std::string_view name) {
  for (const PolicyInfo& row : registry()) {
    if (row.name == name) return &row;
  }
  return nullptr;
}

const PolicyInfo& policy_info(std::string_view name) {
  check_policy_name(name);
  return *find_policy(name);
}

const PolicyInfo& register_policy(PolicyInfo row) {
  // The table's own checks, on the rows so far and this one.
  (void)registry::Registry(std::vector<PolicyInfo>(registry().begin(), registry().end())).with(row);
  registry().push_back(std::move(row));
  return registry().back();
}

std::string policy_names() {
  std::string out;
  for (const PolicyInfo& row : registry()) out += (out.empty() ? "" : ", ") + row.name;
  return out;
}

void check_policy_name(std::string_view name) {
  if (find_policy(name)) return;
  throw InputError("--algorithm: unknown algorithm '" + std::string(name) +
                   "' (expected one of: " + policy_names() + ")");
}

}  // namespace dtec::experiment
