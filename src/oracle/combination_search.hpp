#pragma once
// The oracle's search over combinations (docs/oracle.md, "Method" 4–5): a
// greedy start and a swap search when not every servable user fits, then
// a branch and bound over the users' modes with the Lagrangian bound.
#include <array>
#include <vector>

#include "decomposition.hpp"
#include "dtec/oracle/oracle.hpp"
#include "incumbent.hpp"
#include "slot_problem.hpp"

namespace dtec::oracle::detail {

/// The search's own state; sized for K and the options' budget.
struct SearchState {
  std::vector<std::array<double, 4>> option_value;  ///< per user and Mode: its bound value
  std::vector<double> rest_max;   ///< Σ of the best option values from depth i on
  std::vector<char> seen;         ///< remembered combinations, K chars each
  int seen_count = 0, seen_cap = 0;
  int solves_left = 0, infeasible_left = 0;
  bool exhausted = false;         ///< the branch and bound ran out of budget
  bool hfqoe_pass = false;        ///< second pass: prune at the reward with hfQoE
  std::vector<int> order;         ///< greedy order of the users
  std::vector<int> dfs_order;     ///< the branch and bound's order of the users
  std::vector<double> ratio;      ///< per user: greedy ratio, move value, or decisiveness
  double upper_bound = 0;         ///< OracleStats::upper_bound of this slot
  bool proven = false;            ///< OracleStats::proven of this slot

  SearchState(int users, const OracleOptions& options);
  /// Start of a slot: nothing remembered, no bound.
  void reset();
};

/// Remembers the current combination; false if it was seen before.
bool remember(const OracleSetup& setup, const Combination& c, SearchState& ss);

/// When not all servable users fit: add them greedily by QoE gained per
/// unit of least cost at the price ratio of their bottoms (sets c.mode).
void greedy_start(const OracleSetup& setup, const SlotProblem& s, Combination& c,
                  SearchState& ss);

/// When not every servable user fits (many users): local search over the
/// served set, adding a user or swapping one in for one out, in the order
/// the best solution's prices rate the moves, first improvement taken.
/// Each move is checked for fit, then solved exactly.
void swap_search(const OracleSetup& setup, SlotProblem& s, Combination& c, Incumbent& inc,
                 SearchState& ss);

/// Branch and bound over the users' modes with the Lagrangian bound at
/// prices (λ, θλ): for any combination, its reward without the hfQoE term
/// is at most λ(1 + θ) + Σ_k v_k(mode), v_k the user's best value of
/// QoE − penalty − λ(B + θf) in that mode (weak duality). Sets
/// ss.upper_bound and ss.proven; a second pass when the best pays the
/// hfQoE penalty.
void branch_and_bound(const OracleSetup& setup, SlotProblem& s, Combination& c, Incumbent& inc,
                      SearchState& ss, double lam, double th, bool sat);

}  // namespace dtec::oracle::detail
