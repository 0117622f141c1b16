#include "dtec/experiment/policies.hpp"

#include <string>

#include "dtec/util/error.hpp"

namespace dtec::experiment {

std::string_view policy_names() { return "avg2k, avg"; }

std::unique_ptr<baseline::Policy> make_policy(std::string_view name, const Config& config) {
  if (auto p = baseline::make_baseline(name, config)) return p;
  throw InputError("--algorithm: unknown algorithm '" + std::string(name) +
                   "' (expected one of: " + std::string(policy_names()) + ")");
}

}  // namespace dtec::experiment
