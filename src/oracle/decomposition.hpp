#pragma once
// The dual decomposition of one combination (docs/oracle.md, "Method" 1–3).
//
// Units inside: bandwidth in units of B_max, CPU in units of f_max, so both
// budgets are 1 and the prices are O(1). For a fixed combination (which
// users are served, which are held at QoE ≥ QoE_th) the problem is convex;
// its KKT point is found by nesting two monotone 1-D root finds:
//   outer, on ln θ (θ = CPU price / bandwidth price): ln ΣB − ln Σf = 0;
//   inner, on ln λ: Σ_k E_k(λ; θ) = 1 + θ (the budget B + θ·f),
// where E_k = B_k + θ·f_k is user k's least cost at its optimum. At the
// root ΣB = Σf = 1: both budgets bind with positive prices, which with the
// per-user optimality is the KKT system of the convex problem.
#include <vector>

#include "slot_problem.hpp"

namespace dtec::oracle::detail {

/// The combination being solved (a Mode per user) and its solution. It
/// persists across slots: the points' u are the warm starts of the next
/// per-user solves, and the results depend on them to the last bit.
struct Combination {
  std::vector<char> mode;          ///< a Mode per user
  std::vector<UserPoint> pt;       ///< the solution's per-user points
  std::vector<UserPoint> tmp;      ///< scratch points (also read by the combination search)
  std::vector<UserPoint> tmp2;     ///< second scratch (branch and bound)
  std::vector<double> share_b;     ///< B_k/B_max of the solution
  std::vector<double> share_f;     ///< f_k/f_max of the solution
  double lambda = 0;               ///< bandwidth price λ
  double theta = 1;                ///< price ratio θ (CPU price = θλ)
  bool saturated = false;          ///< every served user at the top: prices 0
  int convex_solves = 0;           ///< this slot's count (OracleStats::convex_solves)

  /// Sized for `users`, every user out.
  explicit Combination(int users);
  /// Whether user k gets resources.
  bool served(int k) const { return mode[k] != kOut; }
};

/// User k's problem in its mode (the 2K stream or the ranges).
inline const UserProblem& problem_of(const SlotProblem& s, const Combination& c, int k) {
  return c.mode[k] == kTwoK ? s.up2k[k] : s.up[k];
}

/// User k's QoE floor in its mode.
inline double floor_of(const OracleSetup& setup, const Combination& c, int k) {
  return c.mode[k] == kFloor ? setup.floor_qoe : kNoFloor;
}

/// The θ at which the served users' least-cost (or top) points use equal
/// shares of both budgets, and that share: the combination fits iff it is
/// ≤ 1 (a supporting-hyperplane argument). Uses c.tmp as scratch.
bool crossing(const OracleSetup& setup, const SlotProblem& s, Combination& c, bool top,
              double& th_out, double& v_out);

/// Whether the current combination fits the budgets (with kFeasibleGuard).
bool fits(const OracleSetup& setup, const SlotProblem& s, Combination& c);

/// Solves the convex problem of the current combination into c.pt, c.share_b,
/// c.share_f, c.lambda, c.theta, c.saturated (psd: refines s.efficiency).
/// False if it does not fit the budgets.
bool solve_combo(const OracleSetup& setup, SlotProblem& s, Combination& c);

}  // namespace dtec::oracle::detail
