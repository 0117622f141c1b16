#pragma once
// One slot's data for the oracle (docs/oracle.md, "Code"): SlotProblem
// holds the truth of the slot being solved and, per user, the coefficients
// of its convex problem (oracle::UserProblem), rebuilt by prepare_slot.
#include <array>
#include <vector>

#include "dtec/model/fairness.hpp"
#include "dtec/model/slot_conditions.hpp"
#include "dtec/model/system.hpp"
#include "dtec/oracle/user_problem.hpp"
#include "oracle_setup.hpp"

namespace dtec::oracle::detail {

/// One slot: its truth and horizon, and per user its two problems.
struct SlotProblem {
  const model::SlotConditions* truth = nullptr;       ///< fractions (BiasUnit::kFraction)
  const model::HorizonFairness* fairness = nullptr;  ///< nullptr: no hfQoE term
  std::vector<UserProblem> up;                   ///< resolutions in their ranges
  std::vector<UserProblem> up2k;                 ///< the 2K stream (no free level)
  std::vector<std::array<double, 3>> link_bits;  ///< bits over the link per unit r (÷ ω)
  std::vector<double> efficiency;                ///< (1 − ρ_R)·R_k/B_k (bit/s/Hz)
  std::vector<char> servable, liftable, servable2k;
  /// Admitted by the slot's Admission: must be served (never kOut).
  std::vector<char> required;
  /// Listed as deferred by the slot's Admission (scratch of the admission).
  std::vector<char> deferred;

  /// Sized for `users`.
  explicit SlotProblem(int users);
};

/// Rebuilds `s` for `truth` and `fairness` (kept by pointer until the next call).
void prepare_slot(const OracleSetup& setup, const model::SlotConditions& truth,
                  const model::HorizonFairness* fairness, SlotProblem& s);

/// User k's download coefficients from its spectral efficiency (both problems).
void set_alpha(const OracleSetup& setup, SlotProblem& s, int k);

}  // namespace dtec::oracle::detail
