#pragma once
/// The baselines of Section IV-C, and the Policy interface under its former
/// name. The interface now lives in the policy module (dtec/policy/policy.hpp);
/// this header stays while code (the oracle) still says baseline::Policy.
#include "dtec/baseline/adaptive_average.hpp"
#include "dtec/baseline/average_shares.hpp"
#include "dtec/baseline/two_k_average.hpp"
#include "dtec/policy/policy.hpp"

namespace dtec::baseline {

/// Former name of policy::Policy.
using Policy = policy::Policy;

}  // namespace dtec::baseline
