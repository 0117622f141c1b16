#pragma once
/// The paper's statements about its figures and Table IV, each checked
/// against our numbers with a one-line verdict (REPORT.md).
#include <string>
#include <vector>

#include "dtec/reproduce/aggregate.hpp"
#include "dtec/reproduce/plan.hpp"

namespace dtec::reproduce {

/// One statement of the paper checked against our numbers.
struct Claim {
  std::string figure;     ///< "Fig. 4", "Table IV"
  std::string statement;  ///< what the paper says
  std::string ours;       ///< what we measured
  std::string verdict;    ///< "agrees", "differs" or "no claim to check"
  std::string by;         ///< how far, where it differs
};

/// The paper's statements, checked. Figures absent from the profile are left out.
std::vector<Claim> check_claims(const Aggregates& a, const Plan& plan);

}  // namespace dtec::reproduce
