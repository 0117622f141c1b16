#pragma once
// The oracle's hfQoE searches (docs/oracle.md, "Method" 6b–c and 7): from
// the best candidate, the least QoE reduction per user that lifts hfQoE to
// its threshold, and a compass search over shares and lowering fractions.
#include <vector>

#include "decomposition.hpp"
#include "dtec/model/system.hpp"
#include "incumbent.hpp"
#include "slot_problem.hpp"

namespace dtec::oracle::detail {

/// The compass search gives up after this many evaluations (or four sweeps)
/// that leave the hfQoE penalty in place; four sweeps are 192 at K = 4.
inline constexpr int kPenalisedEvaluations = 200;

/// A candidate the hfQoE searches start from.
struct Seed {
  model::Allocation alloc;
  std::vector<char> mode;
  std::vector<double> qoe;  ///< per user, under the truth
  double reward = 0;        ///< eq. 13
  double hfqoe = 1;
  bool saturated = false;
  /// Sized for `users`.
  explicit Seed(int users)
      : alloc(users), mode(static_cast<std::size_t>(users)), qoe(static_cast<std::size_t>(users)) {}
};

/// The searches' state; sized for K.
struct HfqoeSearch {
  Seed start;                ///< the candidate a search runs from
  std::vector<double> qbuf;  ///< per-user QoE with one user lowered
  std::vector<double> xs;    ///< compass coordinates: bandwidth, then CPU weights (2K)
  std::vector<double> ls;    ///< compass coordinates: lowering fractions (K)
  /// Sized for `users`.
  explicit HfqoeSearch(int users);
};

/// Copies the incumbent's best into h.start.
void save_seed_from_best(const Incumbent& inc, HfqoeSearch& h);

/// Giving up QoE: one user at a time, the least QoE reduction (same
/// resources, lower resolutions) that lifts hfQoE to its threshold.
void lowering_search(const OracleSetup& setup, const SlotProblem& s, Combination& c,
                     Incumbent& inc, HfqoeSearch& h);

/// Compass search around h.start over its shares and lowering fractions
/// (3K coordinates), on the surrogate: first towards hfQoE_th, then for
/// reward while keeping it; also pairwise transfers of a resource.
/// At most `budget` evaluations; gives up if four sweeps leave the penalty.
void compass_search(const OracleSetup& setup, const SlotProblem& s, Combination& c,
                    Incumbent& inc, HfqoeSearch& h, int budget);

}  // namespace dtec::oracle::detail
