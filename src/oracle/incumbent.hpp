#pragma once
// The oracle's candidates (docs/oracle.md, "Method" 3 and 6): an allocation
// built from a solved combination, evaluated under the truth with the hfQoE
// term, and the best one so far.
#include <algorithm>
#include <vector>

#include "decomposition.hpp"
#include "dtec/model/system.hpp"
#include "dtec/oracle/oracle.hpp"
#include "slot_problem.hpp"

namespace dtec::oracle::detail {

/// Slope of the hfQoE searches' surrogate on the hfQoE deficit: a deficit
/// of 0.001 outweighs one unit of QoE.
inline constexpr double kHfqoeSlope = 1000.0;

/// The candidate being judged and the best one of this slot.
struct Incumbent {
  SlotEvaluator evaluator;        ///< the truth's reward (eq. 13), as the world measures it
  model::Allocation cand;         ///< the candidate being built
  model::Allocation best;         ///< the best so far
  bool have_best = false;
  double best_reward = 0;         ///< eq. 13 of best
  double best_free = 0;           ///< best reward without the hfQoE term over all candidates
  double best_lambda = 0;         ///< the prices of best's combination
  double best_theta = 1;
  bool best_saturated = false;
  int best_hf_penalty = 0;        ///< q^hfQoE of best
  double best_hfqoe = 1;          ///< hfQoE after best (OracleStats::hfqoe)
  std::vector<char> best_mode;    ///< best's combination
  std::vector<double> best_qoe;   ///< best's QoE per user
  int candidates = 0;             ///< this slot's count (OracleStats::candidates)

  /// Sized for params.users().
  explicit Incumbent(const model::SystemParams& params);
  /// Start of a slot: no best, no candidates.
  void reset();
};

/// What the hfQoE searches climb: the reward, plus a steep slope on the
/// hfQoE deficit so that a step towards the threshold counts even while
/// the penalty is still paid (the reward alone is flat there).
inline double hfqoe_surrogate(const OracleSetup& setup, double reward, double hf) {
  return reward + kHfqoeSlope * std::min(0.0, hf - setup.hf_th);
}

/// The allocation of the current solution: its shares, and per user the
/// QoE-maximising resolutions for exactly those shares under the truth
/// (model::max_qoe_resolutions), which makes delivery exact.
void make_candidate(const OracleSetup& setup, const SlotProblem& s, const Combination& c,
                    model::Allocation& a);

/// Evaluates inc.cand under the truth and keeps it if it is the best so far
/// (with c's combination and prices). Returns its hfqoe_surrogate.
double judge(const OracleSetup& setup, const SlotProblem& s, const Combination& c,
             Incumbent& inc);

/// The current solution as a candidate: make_candidate, then judge.
double consider(const OracleSetup& setup, const SlotProblem& s, const Combination& c,
                Incumbent& inc);

}  // namespace dtec::oracle::detail
