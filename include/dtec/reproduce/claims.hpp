#pragma once
/// The paper's statements about its figures and Table IV, and its headline
/// claims, each checked against our numbers with a verdict (REPORT.md).
/// Comparisons are paired by seed; docs/reproduce.md states every rule.
#include <string>
#include <vector>

#include "dtec/reproduce/aggregate.hpp"
#include "dtec/reproduce/plan.hpp"
#include "dtec/reproduce/verdict.hpp"

namespace dtec::reproduce {

/// One statement of the paper checked against our numbers.
struct Claim {
  std::string figure;     ///< "Fig. 4", "Table IV", "Headline"
  std::string statement;  ///< what the paper says
  std::string ours;       ///< what we measured
  Verdict verdict = Verdict::kInconclusive;
  std::string by;         ///< the test: which interval against which bound
};

/// Rounds a run must last before a statement about "longer rounds of DT
/// updates" (the paper's Fig. 4 runs 5000) is tested: its last rounds then
/// lie past the learners' first phase.
inline constexpr int kLongRunRounds = 1000;

/// The paper's statements, checked. Figures absent from the profile are
/// left out; statements about more rounds than the profile runs are kept,
/// as "not testable at this length".
std::vector<Claim> check_claims(const Aggregates& a, const Plan& plan);

}  // namespace dtec::reproduce
